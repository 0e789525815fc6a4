// Ground commands through the whole firmware: a FirmwareApp on a test CAN bus, a command frame
// queued for reception, the COMMAND_ACK read back from what the app sent, and the alignment
// watched through the published mode.
#include <gtest/gtest.h>

#include <vector>

#include "hins/app/firmware_app.hpp"
#include "decoded_ack.hpp"
#include "resting_firmware.hpp"
#include "telemetry_stream.hpp"
#include "test_can_bus.hpp"

namespace hins::telemetry {
namespace {

using app::ChannelMode;

// The firmware on a bus; cycle k ends at k * 10 ms.
struct Bench {
  testing::ManualClock clock;
  testing::RestSource source;
  testing::FixedCanBus bus;
  app::FirmwareApp app{testing::resting_config(), {clock, source, nullptr, nullptr, nullptr, &bus}};
  int cycle = 0;
  std::vector<CommandAck> acks;

  Bench() { EXPECT_TRUE(app.init().ok); }
  ChannelMode mode() const { return app.output().autonomous.mode; }
  void run_to(int last_cycle) {
    while (cycle < last_cycle) {
      bus.clear();
      clock.now = ++cycle * 10000;
      app.run_cycle({clock.now, 0});
      for (std::size_t i = 0; i < bus.sent_count; ++i)
        if (bus.sent[i].id == message_spec(MessageId::command_ack).can_id) acks.push_back(testing::decoded_ack(bus.sent[i]));
    }
  }
  // Sends one frame in the next cycle and returns the one ACK it got.
  CommandAck command(const hal::CanFrame& frame) {
    bus.queue(frame);
    const std::size_t before = acks.size();
    run_to(cycle + 1);
    EXPECT_EQ(acks.size(), before + 1);
    return acks.empty() ? CommandAck{} : acks.back();
  }
};

TEST(AppCommands, WithoutACommandTheAlignmentEndsTenSecondsAfterPowerUp) {
  Bench b;
  b.run_to(999);
  EXPECT_EQ(b.mode(), ChannelMode::align);
  b.run_to(1000);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
  EXPECT_TRUE(b.acks.empty());  // no command, no ACK
}

TEST(AppCommands, StartAlignmentOnTheGroundIsAcknowledgedAndRestartsTheAlignment) {
  Bench b;
  b.run_to(499);
  const CommandAck ack = b.command(encode_command({CommandCode::start_alignment, 12, 0}));  // cycle 500, t = 5 s
  EXPECT_TRUE(ack.accepted);
  EXPECT_EQ(ack.reason, RefusalReason::none);
  EXPECT_EQ(ack.command, static_cast<std::uint8_t>(CommandCode::start_alignment));
  EXPECT_EQ(ack.sequence, 12);
  EXPECT_EQ(ack.next_sequence, 13);
  // The rest is timed from the command: 10 s from t = 5 s.
  b.run_to(1499);
  EXPECT_EQ(b.mode(), ChannelMode::align);
  b.run_to(1500);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
}

TEST(AppCommands, ResetOnTheGroundRestartsTheAlignmentToo) {
  Bench b;
  b.run_to(299);
  EXPECT_TRUE(b.command(encode_command({CommandCode::reset, 0, kResetKey})).accepted);  // t = 3 s
  b.run_to(1299);
  EXPECT_EQ(b.mode(), ChannelMode::align);
  b.run_to(1300);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
}

TEST(AppCommands, StartAlignmentWhileNavigatingIsRefusedAsInFlight) {
  Bench b;
  b.run_to(1100);
  ASSERT_EQ(b.mode(), ChannelMode::gyro);
  const CommandAck ack = b.command(encode_command({CommandCode::start_alignment, 1, 0}));
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.reason, RefusalReason::in_flight);
  EXPECT_EQ(ack.next_sequence, 2);
  b.run_to(1110);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
  // A reset is refused in flight just the same.
  EXPECT_EQ(b.command(encode_command({CommandCode::reset, 2, kResetKey})).reason, RefusalReason::in_flight);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
}

TEST(AppCommands, ABadChecksumAndAReplayedSequenceAreRefusedAndNotExecuted) {
  Bench b;
  b.run_to(99);
  const hal::CanFrame first = encode_command({CommandCode::start_alignment, 3, 0});
  ASSERT_TRUE(b.command(first).accepted);  // t = 1 s
  b.run_to(199);
  ASSERT_TRUE(b.command(encode_command({CommandCode::start_alignment, 4, 0})).accepted);  // t = 2 s: ends at 12 s
  b.run_to(299);
  hal::CanFrame corrupted = encode_command({CommandCode::start_alignment, 5, 0});
  corrupted.data[2] ^= 0x01;  // the argument byte: 1, a valid-looking frame apart from its CRC
  const CommandAck bad = b.command(corrupted);
  EXPECT_FALSE(bad.accepted);
  EXPECT_EQ(bad.reason, RefusalReason::bad_checksum);
  EXPECT_EQ(bad.next_sequence, 5);
  b.run_to(399);
  const CommandAck replay = b.command(first);
  EXPECT_FALSE(replay.accepted);
  EXPECT_EQ(replay.reason, RefusalReason::bad_sequence);
  EXPECT_EQ(replay.sequence, 3);
  EXPECT_EQ(replay.next_sequence, 5);
  // Neither restarted the rest: it still ends 10 s after the command of t = 2 s.
  b.run_to(1199);
  EXPECT_EQ(b.mode(), ChannelMode::align);
  b.run_to(1200);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);
}

TEST(AppCommands, SetModeIsRefusedAsUnsupported) {
  Bench b;
  b.run_to(99);
  const CommandAck ack = b.command(encode_command({CommandCode::set_mode, 0, 1}));
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.reason, RefusalReason::unsupported);
  b.run_to(1000);
  EXPECT_EQ(b.mode(), ChannelMode::gyro);  // and the alignment was not touched
}

}  // namespace
}  // namespace hins::telemetry
