// The third-order altitude loop: a vertical channel with an accelerometer bias is held at the
// altimeter's height, the loop learns the bias, its poles are where the gains put them, and a
// sample far off is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "hins/nav/altitude_aiding_loop.hpp"

namespace hins::nav {
namespace {

// The vertical of an INS at rest whose vertical accelerometer reads bias_mps2 too much (down):
// v_d grows by bias·dt each 10 ms step, the height falls by v_d·dt.
struct VerticalChannel {
  NavState s;
  double bias_mps2 = 0;
  std::int64_t t_us = 0;
  void step() {
    s.v_ned_mps.z() += bias_mps2 * 0.01;
    s.h_m -= s.v_ned_mps.z() * 0.01;
    t_us += 10000;
  }
};

// Flies n_s seconds with an altimeter at 25 Hz reading true_h_m (valid at the cycle end).
void fly(VerticalChannel& ch, AltitudeAidingLoop& loop, double n_s, double true_h_m) {
  const int cycles = static_cast<int>(std::lround(n_s * 100));
  for (int k = 0; k < cycles; ++k) {
    ch.step();
    if ((ch.t_us / 10000) % 4 == 0) loop.add_sample(ch.s, ch.t_us, {ch.t_us, true_h_m, 0.5});
    loop.correct(ch.s, ch.t_us, 0.01);
  }
}

TEST(AltitudeAidingLoop, HoldsHeightAndLearnsTheVerticalAccelerometerBias) {
  AltitudeAidingLoop loop;
  loop.reset({});  // tau = 20 s
  VerticalChannel ch;
  ch.s.h_m = 1000.0;
  ch.bias_mps2 = 50 * 9.80665e-6;  // 50 ug: 0.25 km of height error in 1000 s unaided
  fly(ch, loop, 300.0, 1000.0);     // 15 time constants
  EXPECT_NEAR(ch.s.h_m, 1000.0, 1e-3);
  EXPECT_NEAR(ch.s.v_ned_mps.z(), 0.0, 1e-4);
  EXPECT_NEAR(loop.accel_correction_down_mps2(), -ch.bias_mps2, 0.01 * ch.bias_mps2);
  EXPECT_TRUE(loop.active(ch.t_us));
  EXPECT_EQ(loop.counters().rejected, 0u);
}

TEST(AltitudeAidingLoop, StepResponseDecaysWithTheConfiguredTimeConstant) {
  // A 10 m initial height error, all three poles at -1/tau. The loop's own feedback sets the
  // initial rate (-k1 e0) and curvature (6 e0/tau^2), so e(t) = e0 (1 - 2x + x^2/2) exp(-x), x = t/tau.
  AltitudeAidingLoop loop;
  AltitudeAidingConfig cfg;
  cfg.time_constant_s = 10.0;
  loop.reset(cfg);
  VerticalChannel ch;
  ch.s.h_m = 1010.0;
  fly(ch, loop, 10.0, 1000.0);  // t = tau
  const double x = 1.0;
  const double expected = 10.0 * (1 - 2 * x + x * x / 2) * std::exp(-x);  // -1.84 m: it overshoots
  EXPECT_NEAR(ch.s.h_m - 1000.0, expected, 0.05 * std::fabs(expected));
}

TEST(AltitudeAidingLoop, RefusesASampleFarFromTheSolution) {
  AltitudeAidingLoop loop;
  loop.reset({});
  VerticalChannel ch;
  ch.s.h_m = 1000.0;
  fly(ch, loop, 10.0, 1000.0);
  const std::uint32_t used = loop.counters().used;
  EXPECT_FALSE(loop.add_sample(ch.s, ch.t_us, {ch.t_us, 1500.0, 0.5}));  // 500 m off: a spike
  EXPECT_FALSE(loop.add_sample(ch.s, ch.t_us, {ch.t_us, std::nan(""), 0.5}));
  EXPECT_FALSE(loop.add_sample(ch.s, ch.t_us, {ch.t_us + 10000, 1000.0, 0.5}));  // from the future
  EXPECT_EQ(loop.counters().rejected, 3u);
  EXPECT_EQ(loop.counters().used, used);
  fly(ch, loop, 1.0, 1000.0);
  EXPECT_NEAR(ch.s.h_m, 1000.0, 1e-6);
}

TEST(AltitudeAidingLoop, AChannelFarOffForLongIsResetToTheAltimeter) {
  // An INS whose height ran away (500 m off): every sample is refused for reacquire_after_s
  // (2 s). For the first stale_after_s the loop still pulls towards the last sample it used,
  // then it coasts; at 2 s the height is reset to the altimeter's and aiding resumes.
  AltitudeAidingLoop loop;
  loop.reset({});
  VerticalChannel ch;
  ch.s.h_m = 1000.0;
  fly(ch, loop, 10.0, 1000.0);
  ch.s.h_m = 1500.0;
  fly(ch, loop, 1.9, 1000.0);
  EXPECT_EQ(loop.counters().reacquisitions, 0u);
  EXPECT_GT(ch.s.h_m, 1300.0);         // not reset yet
  EXPECT_FALSE(loop.active(ch.t_us));  // stale: nothing used for over a second
  fly(ch, loop, 0.2, 1000.0);
  EXPECT_EQ(loop.counters().reacquisitions, 1u);
  EXPECT_NEAR(ch.s.h_m, 1000.0, 1.0);  // the vertical velocity the first second built up remains
  EXPECT_TRUE(loop.active(ch.t_us));
  fly(ch, loop, 200.0, 1000.0);  // 10 time constants (from ~4 m/s of vertical velocity error)
  EXPECT_NEAR(ch.s.h_m, 1000.0, 0.5);
  EXPECT_EQ(loop.counters().reacquisitions, 1u);
}

TEST(AltitudeAidingLoop, DisabledLoopLeavesTheChannelAlone) {
  AltitudeAidingLoop loop;
  AltitudeAidingConfig cfg;
  cfg.enabled = false;
  loop.reset(cfg);
  VerticalChannel ch;
  ch.s.h_m = 1010.0;
  fly(ch, loop, 10.0, 1000.0);
  EXPECT_EQ(ch.s.h_m, 1010.0);
  EXPECT_FALSE(loop.active(ch.t_us));
}

TEST(AltitudeAidingLoop, ConfigCheckNamesTheField) {
  AltitudeAidingConfig cfg;
  cfg.time_constant_s = 0.0;
  EXPECT_STREQ(check_config(cfg).field, "time_constant_s");
  cfg = {};
  cfg.max_residual_m = -1;
  EXPECT_STREQ(check_config(cfg).field, "max_residual_m");
  EXPECT_TRUE(check_config(AltitudeAidingConfig{}).ok);
}

}  // namespace
}  // namespace hins::nav
