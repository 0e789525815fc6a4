// The expected lift's kinematic acceleration from a corrected velocity: exact for a steady
// manoeuvre once the window has filled, unsettled while a step in acceleration is still inside
// the window, 0 in straight flight however the velocity scatters below the deadband, and blind
// to thrust along the spin axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "hins/roll/kinematic_acceleration_estimate.hpp"

namespace hins::roll {
namespace {

constexpr std::int64_t kCycle_us = 10000;
using Estimate = KinematicAccelerationEstimate;
constexpr auto kWindow_us = static_cast<std::int64_t>(Estimate::kWindow_s * 1e6);

// Level, heading north, spinning at 360 deg/s about body x (= north).
Eigen::Quaterniond spinning_attitude(std::int64_t t_us) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * M_PI * 1e-6 * static_cast<double>(t_us), Eigen::Vector3d::UnitX()));
}

TEST(KinematicAccelerationEstimate, SteadyManoeuvreIsExactAndSettledOnceTheOnsetHasLeftTheWindow) {
  Estimate est;
  const Eigen::Vector3d a(0, 3.0, 0);  // east: lift tilted by 17 deg
  const std::int64_t onset_us = 10000000;
  auto v_at = [&](std::int64_t t_us) -> Eigen::Vector3d {
    const double in = std::max(0.0, 1e-6 * static_cast<double>(t_us - onset_us));
    return Eigen::Vector3d(400, 0, 0) + in * a;
  };
  LiftAcceleration half_way;
  std::int64_t unsettled_us = 0;
  for (std::int64_t t = 0; t <= onset_us + 2 * kWindow_us; t += kCycle_us) {
    est.update(t, v_at(t), true);
    const LiftAcceleration got = est.estimate(spinning_attitude(t));
    if (!got.settled) unsettled_us += kCycle_us;
    if (t <= onset_us) {
      EXPECT_TRUE(got.a_n_mps2.isZero(0.0) && got.settled) << "not filled or not moving at " << t;
    }
    if (t == onset_us + kWindow_us / 2) half_way = got;
    if (t >= onset_us + kWindow_us + Estimate::kPushPeriod_us) {
      EXPECT_NEAR((got.a_n_mps2 - a).norm(), 0.0, 1e-9) << t;
      EXPECT_TRUE(got.settled) << t;
    }
  }
  // Half a window in: the window's mean acceleration (half of a, to within a push period), and
  // unsettled for about a window.
  EXPECT_NEAR(half_way.a_n_mps2.y(), 1.5, 0.1);
  EXPECT_FALSE(half_way.settled);
  EXPECT_GT(unsettled_us, kWindow_us * 9 / 10);
  EXPECT_LE(unsettled_us, kWindow_us + Estimate::kPushPeriod_us);
  std::printf("half a window after a 3 m/s^2 onset: %.3f m/s^2; unsettled for %.2f s\n", half_way.a_n_mps2.y(),
              1e-6 * static_cast<double>(unsettled_us));
}

TEST(KinematicAccelerationEstimate, StraightFlightScatterBelowTheDeadbandGivesExactlyZero) {
  // The corrected channel's velocity moves by its fix updates; 0.01 m/s per cycle, white, gives a
  // 4 s difference of 0.0035 m/s^2 rms per axis (the seed flight's: 0.0056 across), 1/14 of the
  // deadband.
  Estimate est;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 0.01);
  int nonzero = 0, unsettled = 0;
  for (std::int64_t t = 0; t <= 120000000; t += kCycle_us) {
    est.update(t, Eigen::Vector3d(400 + n(rng), n(rng), n(rng)), true);
    const LiftAcceleration got = est.estimate(spinning_attitude(t));
    nonzero += !got.a_n_mps2.isZero(0.0);
    unsettled += !got.settled;
  }
  EXPECT_EQ(nonzero, 0);
  EXPECT_EQ(unsettled, 0);
}

TEST(KinematicAccelerationEstimate, ThrustAlongTheSpinAxisDoesNotCountButTheSameAcrossItDoes) {
  const std::array<Eigen::Vector3d, 2> accels{Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0, 0.5, 0)};
  for (const Eigen::Vector3d& a : accels) {
    Estimate est;
    Eigen::Vector3d got = Eigen::Vector3d::Constant(NAN);
    for (std::int64_t t = 0; t <= kWindow_us + 1000000; t += kCycle_us) {
      est.update(t, Eigen::Vector3d(400, 0, 0) + 1e-6 * static_cast<double>(t) * a, true);
      got = est.estimate(spinning_attitude(t)).a_n_mps2;
    }
    const Eigen::Vector3d expected = a.x() != 0 ? Eigen::Vector3d::Zero() : a;
    EXPECT_NEAR((got - expected).norm(), 0.0, 1e-9);
  }
}

TEST(KinematicAccelerationEstimate, GnssInvalidOrAGapStartsTheWindowAgain) {
  const Eigen::Vector3d a(0, 2.0, 0);
  auto v_at = [&](std::int64_t t) -> Eigen::Vector3d {
    return Eigen::Vector3d(400, 0, 0) + 1e-6 * static_cast<double>(t) * a;
  };
  for (const bool gap : {false, true}) {
    Estimate est;
    std::int64_t t = 0;
    for (; t <= kWindow_us + 1000000; t += kCycle_us) est.update(t, v_at(t), true);
    EXPECT_NEAR((est.estimate(spinning_attitude(t)).a_n_mps2 - a).norm(), 0.0, 1e-9);
    if (gap) {
      t += 10 * kCycle_us;  // 100 ms without an update
    } else {
      est.update(t, v_at(t), false);
      EXPECT_TRUE(est.estimate(spinning_attitude(t)).a_n_mps2.isZero(0.0));
      t += kCycle_us;
    }
    const std::int64_t restart = t;
    for (; t <= restart + kWindow_us + Estimate::kPushPeriod_us; t += kCycle_us) {
      est.update(t, v_at(t), true);
      const bool filled = t - restart >= kWindow_us;
      EXPECT_EQ(est.estimate(spinning_attitude(t)).a_n_mps2.isZero(0.0), !filled) << gap << " " << t - restart;
    }
  }
}

}  // namespace
}  // namespace hins::roll
