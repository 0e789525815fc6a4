// RollCorrector in closed loop on exact synthetic signals: configuration, the inputs from a
// cycle sample, and robustness (no lift, lift tilted, spin rate changing from 100 to
// 1800 deg/s, 10x noise, one lateral channel saturated), both methods.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hins/test/scoped_no_alloc.hpp"
#include "synthetic_spin.hpp"

namespace hins::roll {
namespace {

using test::ClosedLoopOptions;
using test::ClosedLoopStats;
using test::kDeg;
using test::kG;
using test::SpinningBody;

RollCorrectionConfig config(RollCorrectionMethod m) {
  RollCorrectionConfig c;
  c.method = m;
  return c;
}

int count(const ClosedLoopStats& s, RollRejectReason r) { return s.rejected_by_reason[static_cast<int>(r)]; }

TEST(RollCorrector, NamesRoundTrip) {
  for (const RollCorrectionMethod m : {RollCorrectionMethod::off, RollCorrectionMethod::seed, RollCorrectionMethod::refined}) {
    RollCorrectionMethod back = RollCorrectionMethod::off;
    ASSERT_TRUE(from_string(to_string(m), back));
    EXPECT_EQ(back, m);
  }
  EXPECT_STREQ(to_string(RollCorrectionMethod::off), "off");
  EXPECT_STREQ(to_string(RollCorrectionMethod::seed), "seed");
  EXPECT_STREQ(to_string(RollCorrectionMethod::refined), "refined");
  for (const LateralSource s : {LateralSource::redundant_radial, LateralSource::redundant_opposite,
                                LateralSource::redundant_pairs, LateralSource::imu}) {
    LateralSource back = LateralSource::imu;
    ASSERT_TRUE(from_string(to_string(s), back));
    EXPECT_EQ(back, s);
  }
  LateralAxes axes = LateralAxes::both;
  ASSERT_TRUE(from_string("y", axes));
  EXPECT_EQ(axes, LateralAxes::y);
  RollCorrectionMethod m = RollCorrectionMethod::seed;
  EXPECT_FALSE(from_string("Refined", m));
  EXPECT_EQ(m, RollCorrectionMethod::seed);
  EXPECT_STREQ(to_string(RollRejectReason::innovation_gate), "innovation_gate");
  EXPECT_STREQ(to_string(LateralAxis::y), "y");
  EXPECT_STREQ(to_string(ExtremumKind::max), "max");
}

TEST(RollCorrector, ConfigCheckNamesTheField) {
  EXPECT_TRUE(check_config(RollCorrectionConfig{}).ok);
  RollCorrectionConfig c;
  c.min_modulation_mps2 = 0.5;  // below the hysteresis
  EXPECT_STREQ(check_config(c).field, "min_modulation_mps2");
  c = {};
  c.max_half_window = 200;
  EXPECT_STREQ(check_config(c).field, "max_half_window");
  c = {};
  c.group_delay_s = -1e-3;
  EXPECT_STREQ(check_config(c).field, "group_delay_s");
  c = {};
  c.fuser.reacquire_after = 0;
  EXPECT_STREQ(check_config(c).field, "fuser.reacquire_after");
}

TEST(RollCorrector, LateralInputsFromTheCycleSample) {
  sensing::CycleSample s;
  s.t_us = 123450000;
  s.dt_us = 10000;
  for (int i = 0; i < 9; ++i) s.a_mps2[i] = i + 1.0;  // a1..a9 = 1..9
  s.acc_mps2 = {0.1, 0.2, 0.3};
  RollInputs in;
  set_lateral_from_sample(s, LateralSource::redundant_radial, in);
  EXPECT_EQ(in.t_us, s.t_us);
  EXPECT_EQ(in.dt_us, s.dt_us);
  EXPECT_EQ(in.f_y.f_mps2, 2.0);  // a2
  EXPECT_EQ(in.f_z.f_mps2, 3.0);  // a3
  EXPECT_TRUE(in.f_y.valid && !in.f_y.saturated);
  set_lateral_from_sample(s, LateralSource::redundant_opposite, in);
  EXPECT_EQ(in.f_y.f_mps2, -5.0);  // -a5: a5 senses along -y
  EXPECT_EQ(in.f_z.f_mps2, -6.0);
  set_lateral_from_sample(s, LateralSource::redundant_pairs, in);
  EXPECT_EQ(in.f_y.f_mps2, 0.5 * (2.0 - 5.0));
  EXPECT_EQ(in.f_z.f_mps2, 0.5 * (3.0 - 6.0));
  set_lateral_from_sample(s, LateralSource::imu, in);
  EXPECT_EQ(in.f_y.f_mps2, 0.2);
  EXPECT_EQ(in.f_z.f_mps2, 0.3);
  s.health = sensing::kRedundantSaturated;
  s.saturated = sensing::saturated_channel(1);  // a2 clipped
  set_lateral_from_sample(s, LateralSource::imu, in);
  EXPECT_FALSE(in.f_y.saturated || in.f_z.saturated);
  set_lateral_from_sample(s, LateralSource::redundant_radial, in);
  EXPECT_TRUE(in.f_y.saturated && !in.f_z.saturated);
  set_lateral_from_sample(s, LateralSource::redundant_opposite, in);
  EXPECT_FALSE(in.f_y.saturated || in.f_z.saturated);
  set_lateral_from_sample(s, LateralSource::redundant_pairs, in);
  EXPECT_TRUE(in.f_y.saturated && !in.f_z.saturated);
  s.saturated = sensing::saturated_channel(5);  // a6
  set_lateral_from_sample(s, LateralSource::redundant_opposite, in);
  EXPECT_TRUE(!in.f_y.saturated && in.f_z.saturated);
  s.health = sensing::kImuSaturated;
  s.saturated = sensing::saturated_acc(1);
  set_lateral_from_sample(s, LateralSource::imu, in);
  EXPECT_TRUE(in.f_y.saturated && !in.f_z.saturated);
  s.saturated = 0;
  s.health = sensing::kRedundantMissing;
  set_lateral_from_sample(s, LateralSource::redundant_pairs, in);
  EXPECT_FALSE(in.f_y.valid || in.f_z.valid);
}

TEST(RollCorrector, OffNeverCorrects) {
  SpinningBody b;
  test::constant_spin(b, 0.3, 360 * kDeg);
  ClosedLoopOptions o;
  o.duration_s = 5;
  o.stats_from_s = 0;
  o.scale_error = 1e-3;
  const ClosedLoopStats st = test::run_closed_loop(b, config(RollCorrectionMethod::off), o);
  EXPECT_EQ(st.accepted + st.rejected, 0);
  EXPECT_NEAR(st.max_abs_err_rad, 1e-3 * 360 * kDeg * 5, 1e-6);  // the scale error integrates freely
}

// The seed's channel errors in the loop: a 0.1 % roll-rate scale error, 25 ug/rtHz noise.
ClosedLoopOptions seed_like(double duration_s) {
  ClosedLoopOptions o;
  o.duration_s = duration_s;
  o.scale_error = 1e-3;
  o.noise_mps2 = 2.45e-3;
  o.initial_error_rad = 2 * kDeg;
  return o;
}

// Lift fades out over 2 s from t = 7 s, stays zero (free fall) for 3 s, and returns over 2 s.
double lift_profile(double t) {
  if (t < 7 || t > 14) return 1.0;
  if (t < 9) return 0.5 * (1 + std::cos(0.5 * std::numbers::pi * (t - 7)));
  if (t < 12) return 0.0;
  return 0.5 * (1 - std::cos(0.5 * std::numbers::pi * (t - 12)));
}

TEST(RollCorrector, NoLiftNoCorrectionsAndNoWrongRoll) {
  SpinningBody b;
  test::constant_spin(b, 0.3, 360 * kDeg);
  b.f_n_mps2 = [](double t) { return Eigen::Vector3d(0.0, 0.0, -kG * lift_profile(t)); };
  for (const RollCorrectionMethod m : {RollCorrectionMethod::seed, RollCorrectionMethod::refined}) {
    for (const bool nav_knows_lift : {true, false}) {
      ClosedLoopOptions o = seed_like(20);
      o.stats_from_s = 4;
      o.nav_knows_lift = nav_knows_lift;
      double eps_in = 0, eps_out = 0, worst_free_fall = 0, worst_after = 0;
      int gated = 0, free_fall_cycles = 0;
      o.observe = [&](double t, double eps, const RollCorrectionResult& r) {
        if (std::fabs(t - 9.0) < 1e-6) eps_in = eps;
        if (std::fabs(t - 12.0) < 1e-6) eps_out = eps;
        if (t > 9 && t <= 12) {
          ++free_fall_cycles;
          gated += r.gate == RollRejectReason::no_expected_lift;
          worst_free_fall = std::max(worst_free_fall, std::fabs(eps));
        }
        if (t > 15) worst_after = std::max(worst_after, std::fabs(eps));
      };
      const ClosedLoopStats st = test::run_closed_loop(b, config(m), o);
      int corrections_in_free_fall = 0;
      for (const RollCorrectionRecord& r : st.records)
        corrections_in_free_fall += r.accepted && r.t_extremum_us > 9000000 && r.t_extremum_us < 12000000;
      std::printf("%s, nav %s the lift: roll error %.4f deg entering free fall, %.4f leaving, %.4f worst from 15 s; "
                  "rejected: %d no_lift, %d modulation_unsteady, %d lift_unsteady, %d lift_mismatch\n",
                  to_string(m), nav_knows_lift ? "knows" : "ignores", eps_in / kDeg, eps_out / kDeg, worst_after / kDeg,
                  count(st, RollRejectReason::no_lift), count(st, RollRejectReason::modulation_unsteady),
                  count(st, RollRejectReason::lift_unsteady), count(st, RollRejectReason::lift_mismatch));
      EXPECT_EQ(corrections_in_free_fall, 0);
      if (m == RollCorrectionMethod::seed) {
        // Nothing resets the roll without lift: it drifts at the scale error, 1.08 deg in 3 s.
        // (While the lift fades the raw extrema move by (dF/dt)/(F w), 2.3 deg at 25 %/s, so the
        // seed resets to the neighbouring sample each time; it recovers once the lift is back.)
        EXPECT_NEAR(eps_out - eps_in, 1e-3 * 360 * kDeg * 3, 0.002 * kDeg);
        EXPECT_LT(worst_after, 2.5 * kDeg);
      } else {
        // The estimated scale error keeps being removed: the roll barely moves in free fall.
        EXPECT_LT(worst_free_fall, 0.01 * kDeg);
        EXPECT_LT(worst_after, 0.01 * kDeg);
        if (nav_knows_lift) {
          EXPECT_EQ(gated, free_fall_cycles);
        }
      }
    }
  }
}

// A turn: the specific force tilted east by `tilt` about the flight direction, spinning at 360 deg/s.
SpinningBody lift_tilted_by(double tilt) {
  SpinningBody b;
  test::constant_spin(b, -1.0, 360 * kDeg);
  b.f_n_mps2 = [=](double) { return Eigen::Vector3d(0.0, kG * std::sin(tilt), -kG * std::cos(tilt)); };
  return b;
}

// The refined method takes a 20 deg tilt from the solution's expected specific force; the seed
// assumes the lift is up and is off by the tilt.
TEST(RollCorrector, TiltedLift) {
  const double tilt = 20 * kDeg;
  const SpinningBody b = lift_tilted_by(tilt);
  const ClosedLoopOptions o = seed_like(20);
  const ClosedLoopStats refined = test::run_closed_loop(b, config(RollCorrectionMethod::refined), o);
  const ClosedLoopStats seed = test::run_closed_loop(b, config(RollCorrectionMethod::seed), o);
  std::printf("lift tilted 20 deg: refined mean %.5f max %.5f deg, seed mean %.3f deg\n", refined.mean_err_rad / kDeg,
              refined.max_abs_err_rad / kDeg, seed.mean_err_rad / kDeg);
  EXPECT_LT(std::fabs(refined.mean_err_rad), 0.003 * kDeg);
  EXPECT_LT(refined.max_abs_err_rad, 0.01 * kDeg);
  // f_n leans east (body +y at roll 0): β = φ - tilt, and the seed sets the roll to β.
  EXPECT_NEAR(seed.mean_err_rad, -tilt, 0.1 * kDeg);
}

// While the caller flags its expected lift unsettled (a manoeuvre's acceleration still changing
// inside KinematicAccelerationEstimate's window) no fit window touching those cycles is
// measured; outside them the tilted lift is corrected as before.
TEST(RollCorrector, AnUnsettledExpectedLiftIsNotMeasured) {
  const SpinningBody b = lift_tilted_by(20 * kDeg);
  ClosedLoopOptions o = seed_like(20);
  o.lift_settled = [](double t) { return t < 8.0 || t > 12.0; };
  const ClosedLoopStats refined = test::run_closed_loop(b, config(RollCorrectionMethod::refined), o);
  int accepted_inside = 0, accepted_after = 0;
  for (const RollCorrectionRecord& r : refined.records) {
    const double t = 1e-6 * static_cast<double>(r.t_extremum_us);
    if (r.accepted && t > 8.0 && t < 12.0) ++accepted_inside;
    if (r.accepted && t > 13.0) ++accepted_after;
  }
  std::printf("unsettled 8-12 s: %d lift_unsteady, %d accepted inside, %d after; max %.5f deg\n",
              count(refined, RollRejectReason::lift_unsteady), accepted_inside, accepted_after,
              refined.max_abs_err_rad / kDeg);
  EXPECT_EQ(accepted_inside, 0);
  EXPECT_GE(count(refined, RollRejectReason::lift_unsteady), 16);  // 4 per revolution over 4 s
  EXPECT_GT(accepted_after, 20);
  EXPECT_LT(refined.max_abs_err_rad, 0.01 * kDeg);
}

// Spin-up from 100 to 1800 deg/s in 20 s, 5 s at 1800, slow-down to 100 in 20 s, through the
// IMU triad at O (no centripetal load: an ADXL355 at 0.4 m saturates above 800 deg/s) with the
// triad's 700 ug per 10 ms.
TEST(RollCorrector, SpinRateChanging100To1800DegPerSecond) {
  SpinningBody b;
  const double w0 = 100 * kDeg, w1 = 1800 * kDeg, a = (w1 - w0) / 20;
  b.rate_radps = [=](double t) {
    if (t < 20) return w0 + a * t;
    if (t < 25) return w1;
    if (t < 45) return w1 - a * (t - 25);
    return w0;
  };
  b.roll_rad = [=](double t) {
    const double p20 = w0 * 20 + 0.5 * a * 400, p25 = p20 + w1 * 5, p45 = p25 + w1 * 20 - 0.5 * a * 400;
    if (t < 20) return 0.4 + w0 * t + 0.5 * a * t * t;
    if (t < 25) return 0.4 + p20 + w1 * (t - 20);
    if (t < 45) return 0.4 + p25 + w1 * (t - 25) - 0.5 * a * (t - 25) * (t - 25);
    return 0.4 + p45 + w0 * (t - 45);
  };
  ClosedLoopOptions o = seed_like(50);
  o.noise_mps2 = 6.9e-3;
  o.stats_from_s = 5;
  RollCorrectionConfig refined_cfg = config(RollCorrectionMethod::refined);
  refined_cfg.source = LateralSource::imu;
  const ClosedLoopStats refined = test::run_closed_loop(b, refined_cfg, o);
  RollCorrectionConfig seed_cfg = config(RollCorrectionMethod::seed);
  seed_cfg.source = LateralSource::imu;
  const ClosedLoopStats seed = test::run_closed_loop(b, seed_cfg, o);
  std::printf("100-1800-100 deg/s: refined mean %.5f max %.5f deg (%d accepted, %d rejected), seed max %.2f deg\n",
              refined.mean_err_rad / kDeg, refined.max_abs_err_rad / kDeg, refined.accepted, refined.rejected,
              seed.max_abs_err_rad / kDeg);
  EXPECT_LT(std::fabs(refined.mean_err_rad), 0.003 * kDeg);
  EXPECT_LT(refined.max_abs_err_rad, 0.05 * kDeg);
  EXPECT_LT(refined.rejected, 4);
  // The seed's error reaches half a sample of spin: 9 deg at 1800 deg/s.
  EXPECT_GT(seed.max_abs_err_rad, 5 * kDeg);
  EXPECT_LT(seed.max_abs_err_rad, 11 * kDeg);
}

TEST(RollCorrector, TenTimesTheSeedNoise) {
  SpinningBody b;
  test::constant_spin(b, 2.0, 355 * kDeg);
  ClosedLoopOptions o = seed_like(60);
  o.noise_mps2 = 10 * 2.45e-3;
  const ClosedLoopStats refined = test::run_closed_loop(b, config(RollCorrectionMethod::refined), o);
  const ClosedLoopStats seed = test::run_closed_loop(b, config(RollCorrectionMethod::seed), o);
  std::printf("10x noise: refined mean %.5f max %.5f deg; seed mean %.3f max %.3f deg\n", refined.mean_err_rad / kDeg,
              refined.max_abs_err_rad / kDeg, seed.mean_err_rad / kDeg, seed.max_abs_err_rad / kDeg);
  EXPECT_LT(std::fabs(refined.mean_err_rad), 0.003 * kDeg);
  EXPECT_LT(refined.max_abs_err_rad, 0.05 * kDeg);
  EXPECT_EQ(refined.rejected, 2);  // the first extremum of each channel: no window yet
  // 0.0245 m/s^2 of noise against 0.076 m/s^2 between the second and third samples from a
  // peak: the seed now and then resets to a sample two away (7 deg).
  EXPECT_LT(seed.max_abs_err_rad, 8 * kDeg);
}

// The y channel clips at 5 m/s^2 (its interval averages flagged saturated there): its extrema
// are rejected, the z channel keeps the roll.
TEST(RollCorrector, OneLateralChannelSaturated) {
  SpinningBody b;
  test::constant_spin(b, 0.9, 362 * kDeg);
  b.y_limit_mps2 = 5.0;
  ClosedLoopOptions o = seed_like(30);
  for (const RollCorrectionMethod m : {RollCorrectionMethod::seed, RollCorrectionMethod::refined}) {
    const ClosedLoopStats st = test::run_closed_loop(b, config(m), o);
    int y_accepted = 0, z_accepted = 0;
    for (const RollCorrectionRecord& r : st.records) {
      if (!r.accepted) continue;
      (r.channel == LateralAxis::y ? y_accepted : z_accepted)++;
    }
    std::printf("%s, y saturated: %d z corrections, %d saturated rejections, roll error mean %.4f max %.4f deg\n",
                to_string(m), z_accepted, count(st, RollRejectReason::saturated), st.mean_err_rad / kDeg,
                st.max_abs_err_rad / kDeg);
    EXPECT_EQ(y_accepted, 0);
    EXPECT_GT(z_accepted, 55);  // two per revolution, 30 revolutions
    EXPECT_GT(count(st, RollRejectReason::saturated), 55);
    if (m == RollCorrectionMethod::refined) {
      EXPECT_LT(std::fabs(st.mean_err_rad), 0.003 * kDeg);
      EXPECT_LT(st.max_abs_err_rad, 0.02 * kDeg);
    } else {
      EXPECT_LT(st.max_abs_err_rad, 2.5 * kDeg);
    }
  }
}

// HIGH-SPIN-NOTES item 8: at exactly 360 deg/s and 100 Hz every extremum falls at the same
// sample phase, so the seed's error is a constant set by that phase: the extreme sample is the
// one whose midpoint is nearest the extremum, offset x from it in roll, and the seed makes the
// roll there the marked one, an error of -x. Off the lock the offsets sweep the sample and the
// mean error averages out, while the worst stays half a sample (1.8 deg).
TEST(RollCorrector, SeedErrorIsSetByTheSamplePhaseWhenPhaseLocked) {
  for (const double x_deg : {-1.5, -0.5, 0.7, 1.6}) {
    SpinningBody b;
    test::constant_spin(b, (1.8 + x_deg) * kDeg, 360 * kDeg);  // sample midpoints at phase 3.6 (k - 0.5) deg
    ClosedLoopOptions o;
    o.duration_s = 20;
    o.stats_from_s = 5;
    const ClosedLoopStats st = test::run_closed_loop(b, config(RollCorrectionMethod::seed), o);
    EXPECT_NEAR(st.mean_err_rad / kDeg, -x_deg, 1e-6) << x_deg;
    EXPECT_NEAR(st.max_abs_err_rad / kDeg, std::fabs(x_deg), 1e-6) << x_deg;
  }
  SpinningBody b;
  test::constant_spin(b, 0.3, 361.3 * kDeg);
  ClosedLoopOptions o;
  o.duration_s = 60;
  o.stats_from_s = 5;
  const ClosedLoopStats st = test::run_closed_loop(b, config(RollCorrectionMethod::seed), o);
  std::printf("seed at 361.3 deg/s: mean %.4f deg, worst %.3f deg\n", st.mean_err_rad / kDeg, st.max_abs_err_rad / kDeg);
  EXPECT_LT(std::fabs(st.mean_err_rad), 0.05 * kDeg);
  EXPECT_GT(st.max_abs_err_rad, 1.7 * kDeg);
  EXPECT_LT(st.max_abs_err_rad, 1.81 * kDeg);
}

// The estimated scale error taken out of the attitude every cycle, or out of the gyro
// increments by the caller: the same roll, but in increment feedback the corrections are only
// the measurement updates (the attitude feedback adds ŝ·Δφ = 0.0036 deg per cycle).
TEST(RollCorrector, ScaleErrorFedBackThroughTheAttitudeOrTheIncrements) {
  SpinningBody b;
  test::constant_spin(b, 0.6, 358 * kDeg);
  ClosedLoopOptions o = seed_like(60);
  for (const ScaleFeedback f : {ScaleFeedback::attitude, ScaleFeedback::increment}) {
    RollCorrectionConfig c = config(RollCorrectionMethod::refined);
    c.fuser.scale_feedback = f;
    double sum_abs_delta = 0;  // from 10 s, after the initial 2 deg are taken out
    o.observe = [&](double t, double, const RollCorrectionResult& r) {
      if (t > 10) sum_abs_delta += std::fabs(r.delta_roll_rad);
    };
    const ClosedLoopStats st = test::run_closed_loop(b, c, o);
    const double per_cycle_deg = sum_abs_delta / 5000 / kDeg;
    std::printf("%s feedback: roll error mean %.5f max %.5f deg, scale %.6f, mean |correction| %.2e deg per cycle\n",
                to_string(f), st.mean_err_rad / kDeg, st.max_abs_err_rad / kDeg, st.final_scale, per_cycle_deg);
    EXPECT_LT(std::fabs(st.mean_err_rad), 0.003 * kDeg);
    EXPECT_LT(st.max_abs_err_rad, 0.02 * kDeg);
    EXPECT_NEAR(st.final_scale, 1e-3, 1e-5);
    if (f == ScaleFeedback::attitude) {
      EXPECT_NEAR(per_cycle_deg, 1e-3 * 3.58, 0.0005);
    } else {
      EXPECT_LT(per_cycle_deg, 0.0003);
    }
  }
  ScaleFeedback back = ScaleFeedback::attitude;
  ASSERT_TRUE(from_string("increment", back));
  EXPECT_EQ(back, ScaleFeedback::increment);
}

TEST(RollCorrector, UpdateDoesNotTouchTheHeap) {
  SpinningBody b;
  test::constant_spin(b, 0.3, 360 * kDeg);
  RollCorrector corr(config(RollCorrectionMethod::refined));
  std::vector<RollInputs> inputs(300);
  for (int k = 1; k <= 300; ++k) {
    RollInputs& in = inputs[k - 1];
    const Eigen::Vector2d f = b.average((k - 1) * 0.01, k * 0.01);
    in.t_us = k * test::kCycleUs;
    in.dt_us = test::kCycleUs;
    in.f_y = {f.x(), true, false};
    in.f_z = {f.y(), true, false};
    in.spin_rate_radps = b.rate_radps(k * 0.01);
    in.q_nb = b.q_nb(k * 0.01);
    in.f_expected_n_mps2 = b.f_n_mps2(k * 0.01);
  }
  int records = 0;
  {
    hins::test::ScopedNoAlloc no_alloc;
    for (const RollInputs& in : inputs) records += corr.update(in).record_count;
  }
  EXPECT_GT(records, 8);
}

}  // namespace
}  // namespace hins::roll
