// A whole run through the device models: 20 s spinning at 360 deg/s about x with lateral
// wobble, every chip on its own clock (±1 %, drifting), no noise, so that what remains is the
// chips' resolution. Every CycleSample is compared with the exact interval averages of the
// same motion (eq. (1), the seed's layout) and the errors are stated in LSB of each chip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../drivers/board_rig.hpp"
#include "hins/drivers/adxl35x.hpp"
#include "hins/drivers/icm42688_registers.hpp"
#include "hins/sim/analytic_motion.hpp"
#include "hins/sim/exact_cycle_sample.hpp"

namespace {

namespace rb = hins::drivers::reference_board;
namespace sim = hins::sim;
using hins::sensing::CycleSample;

// The chips' resolutions as the drivers scale them (the datasheets' g).
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;
constexpr double kGyroLsb = 1.0 / hins::drivers::icm42688::kGyroLsbPerDps19 * kPi / 180.0;  // 19-bit FIFO gyro, rad/s
constexpr double kImuAccelLsb = kG / hins::drivers::icm42688::kAccelLsbPerG18;             // 18-bit FIFO accel, m/s²
const double kArmAccelLsb = kG / hins::drivers::scale_of(hins::drivers::Adxl35xVariant::adxl355, 3).lsb_per_g;  // ±8 g

struct Errors {
  double max = 0, sum2 = 0;
  long n = 0;
  void add(double e) {
    max = std::max(max, std::abs(e));
    sum2 += e * e;
    ++n;
  }
  double rms() const { return std::sqrt(sum2 / static_cast<double>(n)); }
};

struct RunErrors {
  Errors gyro, acc, a, b;
  int samples = 0, unhealthy = 0;
};

RunErrors spin(double seconds, const rb::Config& cfg, bool noise = false) {
  const sim::SpinningMotion motion(2.0 * kPi);  // 360 deg/s
  sim::SimulatedBoardSpec spec = sim::SimulatedBoardSpec::with_clock_spread(0.01, 2e-5, 21);
  spec.noise = noise;
  hins::test::BoardRig rig(motion, spec, cfg);
  EXPECT_TRUE(rig.start(false).ok());
  rig.cycles(6);
  RunErrors r;
  CycleSample s;
  const auto end_us = rig.tick_us + static_cast<std::int64_t>(seconds * 1e6);
  while (rig.tick_us < end_us) {
    if (!rig.cycle(s) || s.health != 0) {
      ++r.unhealthy;
      continue;
    }
    ++r.samples;
    const CycleSample x = sim::exact_cycle_sample(motion, cfg.arm_length_m, s.t_us, s.dt_us);
    for (int k = 0; k < 3; ++k) {
      r.gyro.add((s.gyro_radps[k] - x.gyro_radps[k]) / kGyroLsb);
      r.acc.add((s.acc_mps2[k] - x.acc_mps2[k]) / kImuAccelLsb);
    }
    for (int i = 0; i < 9; ++i) r.a.add((s.a_mps2[i] - x.a_mps2[i]) / kArmAccelLsb);
    for (int j = 0; j < 18; ++j) r.b.add((s.b_mps2[j] - x.b_mps2[j]) / kArmAccelLsb);
  }
  return r;
}

void report(const char* what, const RunErrors& r) {
  std::printf(
      "[ spin   ] %s: %d samples, %d unhealthy; error max / rms in LSB: gyro %.2f / %.2f, IMU accel %.2f / %.2f, "
      "a1..a9 %.2f / %.2f, b1..b18 %.2f / %.2f\n",
      what, r.samples, r.unhealthy, r.gyro.max, r.gyro.rms(), r.acc.max, r.acc.rms(), r.a.max, r.a.rms(), r.b.max,
      r.b.rms());
}

// The exact interval averages are matched within the chips' resolution: a constant rate is
// quantised into a bias of up to half an LSB (HIGH-SPIN-NOTES item 10), varying channels
// average their rounding down.
TEST(SpinningRun, TwentySecondsAt360DegPerSecondMatchTheExactAveragesWithinResolution) {
  const RunErrors r = spin(20.0, {});
  report("360 deg/s, 20 s, latency one cycle", r);
  EXPECT_EQ(r.unhealthy, 0);
  EXPECT_GE(r.samples, 1999);
  EXPECT_LE(r.gyro.max, 0.6);
  EXPECT_LE(r.acc.max, 0.6);
  EXPECT_LE(r.a.max, 1.0);
  EXPECT_LE(r.b.max, 1.0);
}

// Intervals that end at the tick: the undelivered ≈2.5 ms tail is extrapolated; the curvature
// of gravity turning at 1 Hz costs of the order of an arm-chip LSB.
TEST(SpinningRun, IntervalsEndingAtTheTickStayNearResolution) {
  rb::Config cfg;
  cfg.output_latency_us = 0;
  const RunErrors r = spin(5.0, cfg);
  report("360 deg/s, 5 s, no latency", r);
  EXPECT_EQ(r.unhealthy, 0);
  EXPECT_LE(r.gyro.max, 1.0);
  EXPECT_LE(r.acc.max, 1.0);
  EXPECT_LE(r.a.max, 3.0);
}

// With the datasheet noise densities on (ICM 2.8 mdps/√Hz and 70 µg/√Hz, ADXL355 22.5 µg/√Hz,
// over a 0.39·ODR noise bandwidth) the errors are the noise of a 10-sample average:
// 2.3 LSB gyro, 3.6 LSB IMU accel, 9.0 LSB arm accel, 1σ. The chain adds no error of its own.
TEST(SpinningRun, WithDatasheetNoiseTheErrorIsTheNoiseOfTheCycleAverage) {
  const RunErrors r = spin(5.0, {}, /*noise=*/true);
  report("360 deg/s, 5 s, datasheet noise", r);
  EXPECT_EQ(r.unhealthy, 0);
  const double n = std::sqrt(0.39 * 1000.0 / 10.0);  // √(noise bandwidth / samples per cycle)
  EXPECT_NEAR(r.gyro.rms(), 2.8e-3 * n * 131.072, 0.25 * 2.8e-3 * n * 131.072);
  EXPECT_NEAR(r.acc.rms(), 70e-6 * n * 8192.0, 0.25 * 70e-6 * n * 8192.0);
  EXPECT_NEAR(r.a.rms(), 22.5e-6 * n * 64000.0, 0.25 * 22.5e-6 * n * 64000.0);
}

}  // namespace
