// The chip models' timing against the truth as the runner provides it. The truth generator
// knows only its latest 10 ms cycle (TruthGenerator::at) and the runner's motion clamps to it,
// so a model must never ask its stimulus about a time before it last caught up: when the models
// evaluated a whole sample interval at its tick, the sample straddling each cycle boundary read
// the truth frozen at the boundary, and the device path was off the exact samples by up to
// 0.006 m/s² (38 LSB) on the arm chips at 360 deg/s, like a 40 µs timing offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../../drivers/board_rig.hpp"
#include "../../drivers/chip_lsb.hpp"
#include "hins/sim/analytic_motion.hpp"
#include "hins/sim/exact_cycle_sample.hpp"

namespace {

namespace rb = hins::drivers::reference_board;
namespace sim = hins::sim;
using hins::sensing::CycleSample;

using hins::test::kArmAccelLsb_mps2;
using hins::test::kGyroLsb_radps;
using hins::test::kImuAccelLsb_mps2;
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = hins::test::kStandardGravity;

// Catches each model up in uneven steps (ticks, drains, odd µs) and checks every stimulus call.
TEST(ChipModelStimulus, IsNeverAskedAboutATimeBeforeTheLastCatchUp) {
  sim::SimulatedClock clock;
  double caught_up_s = -1.0, earliest_ask_s = 1e9;
  int asks_before = 0;
  auto note = [&](double t) {
    earliest_ask_s = std::min(earliest_ask_s, t - caught_up_s);
    if (t < caught_up_s) ++asks_before;
  };
  sim::Adxl35xModelSpec as;
  as.oscillator.offset = 0.013;
  as.oscillator.phase_s = 3.7e-4;
  sim::Adxl35xModel adxl(
      clock, [&](double t) { note(t); return Eigen::Vector3d(0, 0, -kG); }, as);
  sim::Icm42688ModelSpec is;
  is.oscillator.offset = -0.011;
  sim::Icm42688Model icm(
      clock, [&](double t, Eigen::Vector3d& w, Eigen::Vector3d& f) { note(t); w.setZero(); f = {0, 0, -kG}; }, is);
  const std::uint8_t adxl_measure[2] = {0x2D << 1, 0x00}, icm_on[2] = {0x4E, 0x0F};
  std::uint8_t rx[2];
  ASSERT_EQ(adxl.transfer(adxl_measure, rx, 2), hins::hal::Status::ok);
  ASSERT_EQ(icm.transfer(icm_on, rx, 2), hins::hal::Status::ok);
  for (hins::hal::TimeUs t = 0; t < 200000; t += 10000) {
    for (hins::hal::TimeUs step : {0, 3, 1250, 1251, 6013}) {
      clock.advance_to(t + step);
      adxl.run_until_us(clock.peek_us());
      icm.run_until_us(clock.peek_us());
      caught_up_s = static_cast<double>(clock.peek_us()) * 1e-6;
    }
  }
  EXPECT_EQ(asks_before, 0);
  EXPECT_GE(earliest_ask_s, 0.0);
}

// A motion known only over the latest cycle, like the runner's truth: outside it, the value at
// the nearer end.
class CycleLimitedMotion final : public sim::MotionSignal {
 public:
  explicit CycleLimitedMotion(const sim::MotionSignal& m) : m_(m) {}
  void set_cycle(double begin_s, double end_s) { begin_s_ = begin_s; end_s_ = end_s; }
  void at(double t, Eigen::Vector3d& w, Eigen::Vector3d& dw, Eigen::Vector3d& f) const override {
    m_.at(std::clamp(t, begin_s_, end_s_), w, dw, f);
  }

 private:
  const sim::MotionSignal& m_;
  double begin_s_ = 0, end_s_ = 0;
};

// The runner's order each cycle: the truth moves on to (t − 10 ms, t], the board catches up to
// t, the firmware reads. Every sample equals the one from the motion known at all times, within
// a fraction of an LSB: the drains run the clock a few µs past the tick, where the limited
// motion holds its end value, and that can flip the rounding of a chip sample (1 LSB in one of
// the cycle's 10 samples).
TEST(ChipModelStimulus, AMotionKnownOneCycleAtATimeGivesTheSamplesOfTheWholeMotion) {
  const sim::SpinningMotion spin(2.0 * kPi);  // 360 deg/s with wobble
  CycleLimitedMotion limited(spin);
  const sim::SimulatedBoardSpec spec = [] {
    sim::SimulatedBoardSpec s = sim::SimulatedBoardSpec::with_clock_spread(0.01, 5e-5, 11);
    s.noise = false;
    return s;
  }();
  hins::test::BoardRig whole(spin, spec), cyclewise(limited, spec);
  ASSERT_TRUE(whole.start(false).ok());
  limited.set_cycle(0, cyclewise.board.clock().peek_us() * 1e-6);
  ASSERT_TRUE(cyclewise.start(false).ok());
  ASSERT_EQ(whole.tick_us, cyclewise.tick_us);
  double worst_gyro = 0, worst_acc = 0, worst_arm = 0;
  for (int k = 0; k < 300; ++k) {
    CycleSample a, b;
    limited.set_cycle((cyclewise.tick_us - 10000) * 1e-6, cyclewise.tick_us * 1e-6);
    const bool ok_a = whole.cycle(a), ok_b = cyclewise.cycle(b);
    ASSERT_EQ(ok_a, ok_b);
    if (k < 6 || !ok_a) continue;  // the sample clocks lock
    for (int j = 0; j < 3; ++j) {
      worst_gyro = std::max(worst_gyro, std::abs(a.gyro_radps[j] - b.gyro_radps[j]) / kGyroLsb_radps);
      worst_acc = std::max(worst_acc, std::abs(a.acc_mps2[j] - b.acc_mps2[j]) / kImuAccelLsb_mps2);
    }
    for (int i = 0; i < 9; ++i) worst_arm = std::max(worst_arm, std::abs(a.a_mps2[i] - b.a_mps2[i]) / kArmAccelLsb_mps2);
  }
  std::printf("[ cycle  ] one cycle of truth at a time vs all of it, worst in LSB: gyro %.3f, IMU accel %.3f, "
              "a1..a9 %.3f\n", worst_gyro, worst_acc, worst_arm);
  EXPECT_LE(worst_gyro, 0.3);
  EXPECT_LE(worst_acc, 0.3);
  EXPECT_LE(worst_arm, 0.3);
}

// Every accelerometer channel a pure sinusoid (ω ≡ 0): f_O turns at frequency_hz with 20 m/s²
// on each body axis, phases 2 rad apart.
class SinusoidalForce final : public sim::MotionSignal {
 public:
  explicit SinusoidalForce(double frequency_hz) : w_(2.0 * kPi * frequency_hz) {}
  void at(double t, Eigen::Vector3d& w, Eigen::Vector3d& dw, Eigen::Vector3d& f) const override {
    w.setZero();
    dw.setZero();
    f = 20.0 * Eigen::Vector3d(std::sin(w_ * t), std::sin(w_ * t + 2.0), std::sin(w_ * t + 4.0));
  }

 private:
  double w_;
};

// Each accelerometer channel's timing at a pure sinusoid, the delay its filter really has
// against the one the driver compensates: the error of the cycle averages regressed on the
// exact average's rate of change is the channel's time offset. The chains are linear-phase, so
// it is the same at every frequency; amplitude effects (the 1-sample average: 2e-4 at 10 Hz)
// are in quadrature and do not enter. Clocks off by ±1 % and drifting.
struct Delays {
  double worst_abs_us = 0, spread_us = 0;
};

Delays fit_delays(double frequency_hz) {
  const SinusoidalForce motion(frequency_hz);
  sim::SimulatedBoardSpec spec = sim::SimulatedBoardSpec::with_clock_spread(0.01, 5e-5, 13);
  spec.noise = false;
  hins::test::BoardRig rig(motion, spec);
  EXPECT_TRUE(rig.start(false).ok());
  rig.cycles(6);
  constexpr int kChannels = 12;  // a1..a9, IMU x, y, z
  double num[kChannels] = {}, den[kChannels] = {};
  auto values = [](const CycleSample& s, int c) { return c < 9 ? s.a_mps2[c] : s.acc_mps2[c - 9]; };
  CycleSample s;
  for (int k = 0; k < 200; ++k) {  // 2 s: whole periods at 1 Hz and 10 Hz
    EXPECT_TRUE(rig.cycle(s));
    const rb::Config cfg;
    const CycleSample x = sim::exact_cycle_sample(motion, cfg.arm_length_m, s.t_us, s.dt_us);
    const CycleSample xa = sim::exact_cycle_sample(motion, cfg.arm_length_m, s.t_us + 10, s.dt_us);
    const CycleSample xb = sim::exact_cycle_sample(motion, cfg.arm_length_m, s.t_us - 10, s.dt_us);
    for (int c = 0; c < kChannels; ++c) {
      const double rate = (values(xa, c) - values(xb, c)) / 20e-6;
      // A device value that lags the truth by τ reads the exact value of τ earlier.
      num[c] += (values(x, c) - values(s, c)) * rate;
      den[c] += rate * rate;
    }
  }
  Delays d;
  double lo = 1e9, hi = -1e9;
  for (int c = 0; c < kChannels; ++c) {
    const double tau_us = num[c] / den[c] * 1e6;
    d.worst_abs_us = std::max(d.worst_abs_us, std::abs(tau_us));
    lo = std::min(lo, tau_us);
    hi = std::max(hi, tau_us);
  }
  d.spread_us = hi - lo;
  return d;
}

// One LSB of the ADXL355 is 0.12 µs at 10 Hz and 1.2 µs at 1 Hz of this motion (ICM accel 8×
// that); the regression over 200 cycles averages the rounding. A group delay off by 0.02
// samples would show as 20 µs.
TEST(ChipModelDelay, EveryAccelerometerChannelIsOnTimeAtOneAndTenHertz) {
  for (const double hz : {1.0, 10.0}) {
    const Delays d = fit_delays(hz);
    std::printf("[ delay  ] %4.1f Hz sinusoid: worst |time offset| %.3f us, spread %.3f us over a1..a9 and the IMU\n",
                hz, d.worst_abs_us, d.spread_us);
    EXPECT_LT(d.worst_abs_us, 1.0) << hz << " Hz";
    EXPECT_LT(d.spread_us, 1.0) << hz << " Hz";
  }
}

}  // namespace
