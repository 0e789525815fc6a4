#include "hins/telemetry/command.hpp"

#include <gtest/gtest.h>

#include "hins/telemetry/frame_codec.hpp"
#include "hins/telemetry/telemetry_scheduler.hpp"
#include "decoded_ack.hpp"
#include "test_can_bus.hpp"

namespace hins::telemetry {
namespace {

using testing::FixedCanBus;

// The ACK the scheduler sent last, decoded.
CommandAck last_ack(const FixedCanBus& bus) {
  EXPECT_GT(bus.sent_count, 0u);
  return testing::decoded_ack(bus.sent[bus.sent_count - 1]);
}

constexpr CommandConditions kGround{true, kAllCommands};
constexpr CommandConditions kFlight{false, kAllCommands};

struct Ground {
  FixedCanBus bus;
  TelemetryScheduler scheduler{bus};
  std::optional<Command> send(const hal::CanFrame& f, const CommandConditions& conditions) {
    bus.queue(f);
    return scheduler.service_commands(conditions);
  }
};

TEST(TelemetryCommands, OnTheGroundACommandIsExecutedAndAcknowledged) {
  Ground g;
  const auto run = g.send(encode_command({CommandCode::start_alignment, 7, 0}), kGround);
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->code, CommandCode::start_alignment);
  EXPECT_EQ(run->sequence, 7);
  const CommandAck ack = last_ack(g.bus);
  EXPECT_TRUE(ack.accepted);
  EXPECT_EQ(ack.reason, RefusalReason::none);
  EXPECT_EQ(ack.command, 1);
  EXPECT_EQ(ack.sequence, 7);
  EXPECT_EQ(ack.next_sequence, 8);
  const auto mode = g.send(encode_command({CommandCode::set_mode, 8, 2}), kGround);
  ASSERT_TRUE(mode.has_value());
  EXPECT_EQ(static_cast<ModeRequest>(mode->argument), ModeRequest::abins);
}

TEST(TelemetryCommands, InFlightEveryCommandIsRefusedWithTheReason) {
  Ground g;
  std::uint8_t seq = 0;
  for (const Command c : {Command{CommandCode::start_alignment, 0, 0}, Command{CommandCode::reset, 0, kResetKey},
                          Command{CommandCode::set_mode, 0, 1}}) {
    Command numbered = c;
    numbered.sequence = seq++;
    EXPECT_FALSE(g.send(encode_command(numbered), kFlight).has_value()) << to_string(c.code);
    const CommandAck ack = last_ack(g.bus);
    EXPECT_FALSE(ack.accepted);
    EXPECT_EQ(ack.reason, RefusalReason::in_flight) << to_string(c.code);
    EXPECT_EQ(ack.next_sequence, seq);  // answered, so the number is used up
  }
}

TEST(TelemetryCommands, ACorruptedCommandIsRefusedAndDoesNotUseUpItsNumber) {
  Ground g;
  ASSERT_TRUE(g.send(encode_command({CommandCode::start_alignment, 40, 0}), kGround));
  hal::CanFrame bad = encode_command({CommandCode::reset, 41, kResetKey});
  bad.data[3] ^= 0x10;
  EXPECT_FALSE(g.send(bad, kGround).has_value());
  CommandAck ack = last_ack(g.bus);
  EXPECT_EQ(ack.reason, RefusalReason::bad_checksum);
  EXPECT_EQ(ack.next_sequence, 41);
  EXPECT_TRUE(g.send(encode_command({CommandCode::reset, 41, kResetKey}), kGround).has_value());
}

TEST(TelemetryCommands, AnOutOfSequenceCommandIsRefusedWithTheExpectedNumber) {
  Ground g;
  ASSERT_TRUE(g.send(encode_command({CommandCode::start_alignment, 255, 0}), kGround));
  EXPECT_FALSE(g.send(encode_command({CommandCode::start_alignment, 2, 0}), kGround).has_value());
  const CommandAck ack = last_ack(g.bus);
  EXPECT_EQ(ack.reason, RefusalReason::bad_sequence);
  EXPECT_EQ(ack.sequence, 2);
  EXPECT_EQ(ack.next_sequence, 0);  // 255 + 1 wraps
  EXPECT_TRUE(g.send(encode_command({CommandCode::start_alignment, 0, 0}), kGround).has_value());
}

TEST(TelemetryCommands, ARetransmissionIsAnsweredAgainButNotExecutedTwice) {
  Ground g;
  const hal::CanFrame reset = encode_command({CommandCode::reset, 9, kResetKey});
  ASSERT_TRUE(g.send(reset, kGround).has_value());
  const CommandAck first = last_ack(g.bus);
  EXPECT_FALSE(g.send(reset, kGround).has_value());
  const CommandAck again = last_ack(g.bus);
  EXPECT_TRUE(again.accepted);
  EXPECT_EQ(again.sequence, first.sequence);
  EXPECT_EQ(again.next_sequence, 10);
  // The same number with other content is not a retransmission.
  EXPECT_FALSE(g.send(encode_command({CommandCode::set_mode, 9, 0}), kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::bad_sequence);
}

TEST(TelemetryCommands, UnknownCommandsAndBadArgumentsAreRefused) {
  Ground g;
  hal::CanFrame unknown = encode_command({CommandCode::start_alignment, 1, 0});
  unknown.data[0] = 9;
  unknown.data[7] = frame_checksum(unknown.id, unknown.data);
  EXPECT_FALSE(g.send(unknown, kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::unknown_command);
  EXPECT_FALSE(g.send(encode_command({CommandCode::reset, 2, 0}), kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::bad_argument);
  EXPECT_FALSE(g.send(encode_command({CommandCode::set_mode, 3, 3}), kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::bad_argument);
  EXPECT_FALSE(g.send(encode_command({CommandCode::start_alignment, 4, 1}), kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::bad_argument);
  EXPECT_EQ(last_ack(g.bus).next_sequence, 5);
}

TEST(TelemetryCommands, AShortFrameIsRefusedForItsLength) {
  Ground g;
  hal::CanFrame f = encode_command({CommandCode::start_alignment, 1, 0});
  f.dlc = 6;
  EXPECT_FALSE(g.send(f, kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::bad_length);
  // The scheduler never hands the gate an extended frame; the gate refuses one on its own too.
  hal::CanFrame extended = encode_command({CommandCode::start_alignment, 1, 0});
  extended.extended = true;
  CommandGate gate;
  const CommandVerdict v = gate.judge(extended, kGround);
  EXPECT_FALSE(v.execute.has_value());
  EXPECT_EQ(v.ack.reason, RefusalReason::bad_length);
}

TEST(TelemetryCommands, AReplayedOlderCommandIsRefusedAndNotExecuted) {
  Ground g;
  const hal::CanFrame first = encode_command({CommandCode::start_alignment, 5, 0});
  ASSERT_TRUE(g.send(first, kGround).has_value());
  ASSERT_TRUE(g.send(encode_command({CommandCode::start_alignment, 6, 0}), kGround).has_value());
  // Intact and once valid, but not the last answered one: a replay, not a retransmission.
  EXPECT_FALSE(g.send(first, kGround).has_value());
  const CommandAck ack = last_ack(g.bus);
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.reason, RefusalReason::bad_sequence);
  EXPECT_EQ(ack.sequence, 5);
  EXPECT_EQ(ack.next_sequence, 7);
}

TEST(TelemetryCommands, ACommandTheFirmwareDoesNotCarryOutIsRefusedAsUnsupported) {
  Ground g;
  const CommandConditions no_set_mode{true, command_bit(CommandCode::start_alignment) | command_bit(CommandCode::reset)};
  EXPECT_FALSE(g.send(encode_command({CommandCode::set_mode, 20, 1}), no_set_mode).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::unsupported);
  EXPECT_EQ(last_ack(g.bus).next_sequence, 21);  // answered for what it asked: the number is used up
  // A permanent refusal says so even in flight, and before the argument is looked at.
  const CommandConditions flying{false, no_set_mode.executable};
  EXPECT_FALSE(g.send(encode_command({CommandCode::set_mode, 21, 9}), flying).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::unsupported);
  EXPECT_TRUE(g.send(encode_command({CommandCode::reset, 22, kResetKey}), no_set_mode).has_value());
}

TEST(TelemetryCommands, TheDefaultConditionsRefuseEverything) {
  Ground g;
  EXPECT_FALSE(g.send(encode_command({CommandCode::start_alignment, 0, 0}), CommandConditions{}).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::unsupported);  // nothing is executable by default
  CommandConditions executable_only;
  executable_only.executable = kAllCommands;
  EXPECT_FALSE(g.send(encode_command({CommandCode::start_alignment, 1, 0}), executable_only).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::in_flight);  // and the default is "in flight"
}

TEST(TelemetryCommands, ARetransmittedRefusalStaysRefusedAfterLanding) {
  // Refused in flight, the number is used up: the same frame on the ground is a retransmission
  // and gets the same answer; the ground station must send the next number.
  Ground g;
  const hal::CanFrame align = encode_command({CommandCode::start_alignment, 30, 0});
  EXPECT_FALSE(g.send(align, kFlight).has_value());
  EXPECT_FALSE(g.send(align, kGround).has_value());
  EXPECT_EQ(last_ack(g.bus).reason, RefusalReason::in_flight);
  EXPECT_EQ(last_ack(g.bus).next_sequence, 31);
  EXPECT_TRUE(g.send(encode_command({CommandCode::start_alignment, 31, 0}), kGround).has_value());
}

TEST(TelemetryCommands, OneCommandIsAnsweredPerCycleAndOtherFramesAreSkipped) {
  FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  hal::CanFrame other;
  other.id = 0x300;
  other.dlc = 8;
  bus.queue(other);
  bus.queue(encode_command({CommandCode::start_alignment, 1, 0}));
  bus.queue(encode_command({CommandCode::set_mode, 2, 1}));
  const auto first = scheduler.service_commands(kGround);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->code, CommandCode::start_alignment);
  EXPECT_EQ(bus.sent_count, 1u);
  const auto second = scheduler.service_commands(kGround);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->code, CommandCode::set_mode);
  EXPECT_EQ(bus.sent_count, 2u);
  EXPECT_FALSE(scheduler.service_commands(kGround).has_value());
  EXPECT_EQ(bus.sent_count, 2u);
  EXPECT_NE(unpack_frame(bus.sent[0]).counter, unpack_frame(bus.sent[1]).counter);  // ACKs count too
}

}  // namespace
}  // namespace hins::telemetry
