// The reference board's device path end to end on the simulated board: bring-up and its
// report, the CycleSample at rest, and each fault turning into the right per-chip flag and
// counter, the right CycleSample health bit, and a recovery.
#include <gtest/gtest.h>

#include <cstring>

#include "board_rig.hpp"
#include "hins/sim/analytic_motion.hpp"
#include "hins/sim/exact_cycle_sample.hpp"

namespace {

using hins::drivers::ChipStatus;
using hins::sensing::CycleSample;
namespace rb = hins::drivers::reference_board;
namespace sim = hins::sim;
using hins::test::BoardRig;

constexpr double kG = 9.80665;

const sim::ConstantMotion kAtRest({0, 0, 0}, {0, 0, -kG});

sim::SimulatedBoardSpec noisy_board() { return sim::SimulatedBoardSpec::with_clock_spread(0.01, 2e-5, 11); }

TEST(ReferenceBoard, StartsEveryChipAndSelfTestsAtRest) {
  BoardRig rig(kAtRest, noisy_board());
  const auto& report = rig.start(true);
  ASSERT_TRUE(report.ok());
  for (int slot = 0; slot < rb::kSlots; ++slot) {
    const auto& c = report.chips[slot];
    EXPECT_STREQ(c.chip, rb::kChips[slot].name);
    EXPECT_TRUE(c.self_tested);
    EXPECT_NEAR(c.rest_norm_g, 1.0, 0.01) << c.chip;
  }
  EXPECT_STREQ(report.chips[0].part, "ICM-42688-P");
  EXPECT_STREQ(report.chips[1].part, "ADXL355");
}

// At rest the sample is gravity on every channel that sees it, within the chips' noise.
TEST(ReferenceBoard, CycleSampleAtRestIsGravityOnTheRightChannels) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  CycleSample s;
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_EQ(s.health, 0u);
  EXPECT_EQ(s.dt_us, 10000);
  EXPECT_EQ(s.t_us, rig.tick_us - 20000);  // one cycle of latency (Config::output_latency_us)
  // Noise of a 10-sample average, 1σ: ICM accel 70 µg/√Hz → 4.3e-3 m/s², gyro 2.8 mdps/√Hz
  // → 3e-4 rad/s; ADXL355 22.5 µg/√Hz → 1.4e-3 m/s². Bounds at ≈4σ.
  const CycleSample exact = sim::exact_cycle_sample(kAtRest, 0.4, s.t_us, s.dt_us);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.acc_mps2[k], exact.acc_mps2[k], 0.018);
    EXPECT_NEAR(s.gyro_radps[k], 0.0, 1.2e-3);
  }
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(s.a_mps2[i], exact.a_mps2[i], 6e-3) << "a" << i + 1;
  for (int j = 0; j < 18; ++j) EXPECT_NEAR(s.b_mps2[j], exact.b_mps2[j], 6e-3) << "b" << j + 1;
  EXPECT_NEAR(s.a_mps2[2], -kG, 6e-3);  // a3 along +z
  EXPECT_NEAR(s.a_mps2[5], kG, 6e-3);   // a6 along −z
  for (int slot = 0; slot < rb::kSlots; ++slot) {
    EXPECT_EQ(rig.source.status(slot).faults, 0u) << rb::kChips[slot].name;
    EXPECT_NEAR(rig.source.status(slot).period_us, 1000.0, 10.5);
  }
}

TEST(ReferenceBoard, AWrongChipIsNamedWithWhatItReadAndLeftOut) {
  BoardRig rig(kAtRest, noisy_board());
  rig.board.accel(2).set_id(2, 0x00);  // the +z arm answers 0x00 for PARTID
  const auto& report = rig.start(false);
  EXPECT_FALSE(report.ok());
  const auto& bad = report.chips[rb::kFirstAccelSlot + 2];
  EXPECT_FALSE(bad.ok);
  EXPECT_STREQ(bad.chip, "accel+z");
  EXPECT_EQ(bad.reg, 0x02);
  EXPECT_EQ(bad.read, 0x00);
  EXPECT_EQ(bad.expected, 0xED);
  EXPECT_TRUE(std::strstr(bad.what, "ID") != nullptr);
  for (int slot = 0; slot < rb::kSlots; ++slot) {
    if (slot != rb::kFirstAccelSlot + 2) {
      EXPECT_TRUE(report.chips[slot].ok);
    }
  }
  rig.cycles(5);
  CycleSample s;
  EXPECT_TRUE(rig.cycle(s));  // the IMU still delivers
  EXPECT_TRUE(s.health & hins::sensing::kRedundantMissing);
  EXPECT_TRUE(rig.source.status(rb::kFirstAccelSlot + 2).faults & hins::drivers::kChipNotStarted);
}

TEST(ReferenceBoard, SpiErrorsAreCountedAndTheChipRecovers) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.board.accel(0).fail_transfers(1);
  CycleSample s;
  rig.cycle(s);
  const ChipStatus& st = rig.source.status(rb::kFirstAccelSlot);
  EXPECT_EQ(st.spi_errors, 1u);
  EXPECT_TRUE(st.faults & hins::drivers::kChipSpiError);
  rig.cycles(4);
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_EQ(s.health, 0u);
  EXPECT_EQ(st.spi_errors, 1u);
}

TEST(ReferenceBoard, StuckOutputIsFlaggedAndItsChannelsMissing) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.board.accel(1).freeze_output(true);
  rig.cycles(6);
  CycleSample s;
  ASSERT_TRUE(rig.cycle(s));
  const ChipStatus& st = rig.source.status(rb::kFirstAccelSlot + 1);
  EXPECT_TRUE(st.faults & hins::drivers::kChipStuck);
  EXPECT_GE(st.stuck_cycles, 1u);
  EXPECT_TRUE(s.health & hins::sensing::kRedundantMissing);
  EXPECT_EQ(rig.source.status(rb::kFirstAccelSlot).faults, 0u);  // the others are fine
  rig.board.accel(1).freeze_output(false);
  rig.cycles(3);
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_EQ(s.health, 0u);
}

// A firmware stall of 60 ms: the arm chips' 32-sample FIFOs overflow, the IMU's 102 do not.
TEST(ReferenceBoard, FifoOverflowRestartsTheStreamAndIsCounted) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.tick_us += 60000;
  CycleSample s;
  rig.cycle(s);
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(rig.source.status(rb::kFirstAccelSlot + c).fifo_overflows, 1u);
    EXPECT_TRUE(rig.source.status(rb::kFirstAccelSlot + c).faults & hins::drivers::kChipFifoOverflow);
  }
  EXPECT_EQ(rig.source.status(rb::kImuSlot).fifo_overflows, 0u);
  rig.cycles(5);
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_EQ(s.health, 0u);
}

TEST(ReferenceBoard, AMissingDataReadyEdgeIsCountedWithoutLosingTheCycle) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.board.irq_of_slot(rb::kFirstAccelSlot + 3).drop_next_rising(1);
  bool all_healthy = true;
  CycleSample s;
  for (int n = 0; n < 4; ++n) all_healthy = rig.cycle(s) && s.health == 0 && all_healthy;
  EXPECT_TRUE(all_healthy);  // the sample clock rides over one lost edge
  const ChipStatus& st = rig.source.status(rb::kFirstAccelSlot + 3);
  EXPECT_EQ(st.missing_edges, 1u);
  EXPECT_EQ(st.timeline_restarts, 0u);
}

TEST(ReferenceBoard, AChipThatResetsItselfIsReinitialisedAndComesBack) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.board.accel(4).power_glitch();
  CycleSample s;
  rig.cycle(s);
  const ChipStatus& st = rig.source.status(rb::kFirstAccelSlot + 4);
  EXPECT_EQ(st.resets, 1u);
  EXPECT_TRUE(st.faults & hins::drivers::kChipReset);
  EXPECT_TRUE(s.health & hins::sensing::kRedundantMissing);
  rig.cycle(s);
  EXPECT_TRUE(st.faults & hins::drivers::kChipWarmingUp);
  rig.cycles(10);  // 60 ms warm-up, then two edges to lock its clock again
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_EQ(s.health, 0u);
  EXPECT_EQ(st.resets, 1u);
  const CycleSample exact = sim::exact_cycle_sample(kAtRest, 0.4, s.t_us, s.dt_us);
  EXPECT_NEAR(s.a_mps2[4], exact.a_mps2[4], 6e-3);
}

TEST(ReferenceBoard, NoImuMeansNoSample) {
  BoardRig rig(kAtRest, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  rig.board.imu().set_bus_broken(true);
  CycleSample s;
  EXPECT_TRUE(rig.cycle(s));  // the interval one cycle back was delivered before the fault
  EXPECT_FALSE(rig.cycle(s));
  EXPECT_TRUE(s.health & hins::sensing::kImuMissing);
  EXPECT_GE(rig.source.status(rb::kImuSlot).spi_errors, 1u);
}

TEST(ReferenceBoard, SaturationReachesTheSampleHealth) {
  const sim::ConstantMotion hard_spin({0, 0, 0}, {0, 0, -8.5 * kG});  // beyond ±8 g on the z axes
  BoardRig rig(hard_spin, noisy_board());
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(5);
  CycleSample s;
  ASSERT_TRUE(rig.cycle(s));
  EXPECT_TRUE(s.health & hins::sensing::kRedundantSaturated);
  EXPECT_FALSE(s.health & hins::sensing::kImuSaturated);  // ±16 g
  // The channels along body z only: a3, a6 (x of accel±z) and a8 (z of accel+y).
  using hins::sensing::saturated_channel;
  EXPECT_EQ(s.saturated, saturated_channel(2) | saturated_channel(5) | saturated_channel(7));
  EXPECT_GT(rig.source.status(rb::kFirstAccelSlot).saturated_samples, 0u);
}

TEST(ReferenceBoard, TemperaturesAreReported) {
  sim::SimulatedBoardSpec spec = noisy_board();
  spec.temperature_c = 47.0;
  BoardRig rig(kAtRest, spec);
  ASSERT_TRUE(rig.start(false).ok());
  rig.cycles(3);
  for (int slot = 0; slot < rb::kSlots; ++slot)
    EXPECT_NEAR(rig.source.status(slot).temperature_c, 47.0, 0.2) << rb::kChips[slot].name;
}

}  // namespace
