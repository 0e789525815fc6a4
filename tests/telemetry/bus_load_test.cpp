#include "hins/telemetry/bus_load.hpp"

#include <gtest/gtest.h>

#include "hins/telemetry/telemetry_scheduler.hpp"
#include "telemetry_test_input.hpp"
#include "test_can_bus.hpp"

namespace hins::telemetry {
namespace {

TEST(TelemetryBusLoad, WorstCaseFrameBitsIncludeEveryPossibleStuffBit) {
  EXPECT_EQ(frame_bits_worst_case(8, false), 135u);  // 111 bits + 24 stuff bits
  EXPECT_EQ(frame_bits_worst_case(8, true), 160u);
  EXPECT_EQ(frame_bits_worst_case(0, false), 55u);
  EXPECT_EQ(frame_bits_worst_case(1, false), 65u);
}

TEST(TelemetryBusLoad, TheDefaultScheduleStaysWithinFortyPercentOfTheBus) {
  const BusLoad load = bus_load(default_schedule());
  // 7 frames every cycle, 16 every 10, 3 every 100, and one ACK per cycle at most.
  EXPECT_DOUBLE_EQ(load.frames_per_s, 700.0 + 160.0 + 3.0 + 100.0);
  EXPECT_DOUBLE_EQ(load.bits_per_s, 963.0 * 135.0);
  EXPECT_NEAR(load.fraction, 0.26001, 1e-12);
  EXPECT_LE(load.fraction, kBusLoadBudget);
  EXPECT_EQ(max_frames_per_cycle(default_schedule()), 10u);
}

TEST(TelemetryBusLoad, AFasterScheduleIsMeasuredAgainstTheSameBudget) {
  TelemetrySchedule s = default_schedule();
  for (MessageId id : {MessageId::att_aut, MessageId::rate_aut, MessageId::vel_aut, MessageId::lat_aut,
                       MessageId::lon_aut, MessageId::alt_aut, MessageId::att_cor, MessageId::rate_cor,
                       MessageId::vel_cor, MessageId::lat_cor, MessageId::lon_cor, MessageId::alt_cor})
    s.slot(id).period_cycles = 1;
  EXPECT_TRUE(check_schedule(s).ok);
  EXPECT_GT(bus_load(s).fraction, kBusLoadBudget);  // both channels at 100 Hz would not fit
}

TEST(TelemetryBusLoad, TheSchedulersTrafficIsWhatTheComputationCounts) {
  testing::FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  double bits = 0;
  for (std::uint32_t k = 0; k < 100; ++k) {  // one second
    bus.clear();
    scheduler.send_due(testing::sample_input(k));
    for (std::size_t i = 0; i < bus.sent_count; ++i)
      bits += frame_bits_worst_case(bus.sent[i].dlc, bus.sent[i].extended);
    EXPECT_LE(bus.sent_count, max_frames_per_cycle(default_schedule()));
  }
  const double ack_budget = 100.0 * frame_bits_worst_case(8, false);
  EXPECT_DOUBLE_EQ(bits + ack_budget, bus_load(default_schedule()).bits_per_s);
}

}  // namespace
}  // namespace hins::telemetry
