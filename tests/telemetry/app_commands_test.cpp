// Ground commands through the whole firmware: a FirmwareApp on a test CAN bus, a command frame
// queued for reception, the COMMAND_ACK read back from what the app sent, and the alignment
// watched through the published mode.
#include <gtest/gtest.h>

#include <vector>

#include "hins/app/firmware_app.hpp"
#include "hins/test/launcher_sample_source.hpp"
#include "hins/test/scoped_no_alloc.hpp"
#include "decoded_ack.hpp"
#include "telemetry_stream.hpp"
#include "test_can_bus.hpp"

namespace hins::telemetry {
namespace {

using app::ChannelMode;
constexpr auto kStartAlignment = static_cast<std::uint8_t>(CommandCode::start_alignment);

// The firmware on a bus; cycle k ends at k * 10 ms.
struct Bench {
  testing::ManualClock clock;
  test::LauncherSampleSource source;
  testing::FixedCanBus bus;
  app::FirmwareApp app;
  int cycle = 0;
  std::vector<CommandAck> acks;

  explicit Bench(const app::FirmwareConfig& cfg = test::launcher_config())
      : app(cfg, {clock, source, nullptr, nullptr, nullptr, &bus}) {
    app.report_built_in_test(modes::all_tests_passed());
    EXPECT_TRUE(app.init().ok);
  }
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
  // The alignment runs up to the cycle before first_cycle and the channel navigates from it on.
  void expect_navigation_from(int first_cycle) {
    run_to(first_cycle - 1);
    EXPECT_EQ(mode(), ChannelMode::align) << "cycle " << cycle;
    run_to(first_cycle);
    EXPECT_EQ(mode(), ChannelMode::gyro) << "cycle " << cycle;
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
  b.expect_navigation_from(1000);
  EXPECT_TRUE(b.acks.empty());  // no command, no ACK
}

TEST(AppCommands, StartAlignmentOnTheGroundIsAcknowledgedAndRestartsTheAlignment) {
  Bench b;
  b.run_to(499);
  // cycle 500, t = 5 s
  testing::expect_ack(b.command(encode_command({CommandCode::start_alignment, 12, 0})),
                      {kStartAlignment, 12, true, RefusalReason::none, 13});
  // The rest is timed from the command: 10 s from t = 5 s.
  b.expect_navigation_from(1500);
}

TEST(AppCommands, ResetOnTheGroundRestartsTheAlignmentToo) {
  Bench b;
  b.run_to(299);
  EXPECT_TRUE(b.command(encode_command({CommandCode::reset, 0, kResetKey})).accepted);  // t = 3 s
  b.expect_navigation_from(1300);
}

TEST(AppCommands, ResetAlsoRestartsTheHybridRateSwitchAndStartAlignmentDoesNot) {
  app::FirmwareConfig cfg = test::launcher_config();
  cfg.abins.enabled = true;
  Bench b(cfg);
  b.source.health = sensing::kImuSaturated;  // the x-gyro out of range: the switch takes ABINS
  b.run_to(10);
  b.source.health = 0;
  b.run_to(200);  // back to the gyro after the dwell, at rest
  ASSERT_EQ(b.app.rate_switch().switch_count(), 2u);
  ASSERT_GT(b.app.rate_switch().time_in_abins_s(), 0.0);
  EXPECT_TRUE(b.command(encode_command({CommandCode::start_alignment, 0, 0})).accepted);
  EXPECT_EQ(b.app.rate_switch().switch_count(), 2u);
  EXPECT_TRUE(b.command(encode_command({CommandCode::reset, 1, kResetKey})).accepted);
  EXPECT_EQ(b.app.rate_switch().switch_count(), 0u);
  EXPECT_EQ(b.app.rate_switch().time_in_abins_s(), 0.0);
  EXPECT_EQ(b.app.rate_switch().source(), abins::RateSource::gyro);
}

TEST(AppCommands, StartAlignmentInFlightIsRefused) {
  Bench b;
  b.source.boost_from_s = 10.5;  // launch detected at 10.7 s
  b.run_to(1100);
  ASSERT_EQ(b.mode(), ChannelMode::gyro);
  testing::expect_ack(b.command(encode_command({CommandCode::start_alignment, 1, 0})),
                      {kStartAlignment, 1, false, RefusalReason::in_flight, 2});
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
  testing::expect_ack(b.command(corrupted), {kStartAlignment, 5, false, RefusalReason::bad_checksum, 5});
  b.run_to(399);
  testing::expect_ack(b.command(first), {kStartAlignment, 3, false, RefusalReason::bad_sequence, 5});
  // Neither restarted the rest: it still ends 10 s after the command of t = 2 s.
  b.expect_navigation_from(1200);
}

TEST(AppCommands, ACycleThatServicesACommandAllocatesNothing) {
  Bench b;
  b.run_to(100);
  b.bus.clear();
  b.bus.queue(encode_command({CommandCode::start_alignment, 0, 0}));
  b.clock.now = 101 * 10000;
  {
    hins::test::ScopedNoAlloc no_alloc;  // fails the test on any allocation in the scope
    b.app.run_cycle({b.clock.now, 0});
  }
  ASSERT_GT(b.bus.sent_count, 0u);
  testing::expect_ack(testing::decoded_ack(b.bus.sent[b.bus.sent_count - 1]),
                      {kStartAlignment, 0, true, RefusalReason::none, 1});
}

TEST(AppCommands, SetModeIsRefusedAsUnsupported) {
  Bench b;
  b.run_to(99);
  testing::expect_ack(b.command(encode_command({CommandCode::set_mode, 0, 1})),
                      {static_cast<std::uint8_t>(CommandCode::set_mode), 0, false, RefusalReason::unsupported, 1});
  b.expect_navigation_from(1000);  // the alignment was not touched
}

// A channel that clipped in one sample shows in HINS_SATURATION for the frame's 10 cycles, and is
// counted once.
TEST(AppTelemetry, SaturatedChannelsReachHinsSaturation) {
  Bench b;
  std::vector<UnpackedFrame> frames;
  auto collect = [&](int last_cycle) {
    while (b.cycle < last_cycle) {
      b.run_to(b.cycle + 1);
      for (std::size_t i = 0; i < b.bus.sent_count; ++i)
        if (b.bus.sent[i].id == message_spec(MessageId::saturation).can_id) frames.push_back(unpack_frame(b.bus.sent[i]));
    }
  };
  collect(100);
  b.source.saturated = sensing::saturated_channel(2);  // a3, in cycle 101 only
  b.source.health = sensing::kRedundantSaturated;
  collect(101);
  b.source.saturated = 0;
  b.source.health = 0;
  collect(140);
  ASSERT_EQ(frames.size(), 14u);  // every 10 cycles
  int showing = 0;
  for (const UnpackedFrame& f : frames) {
    if (f.values[0] != 0) {
      EXPECT_EQ(f.values[0], 1u << 2);
      ++showing;
    }
  }
  EXPECT_EQ(showing, 1);  // the one frame whose 10 cycles hold cycle 101
  EXPECT_EQ(frames.back().values[1], 1);
  EXPECT_EQ(b.app.inputs().saturated_samples, 1u);
}

}  // namespace
}  // namespace hins::telemetry
