// The expected lift's kinematic acceleration from a corrected velocity: exact for a steady
// manoeuvre once the 2 s window has filled, 0 in straight flight however the velocity scatters
// below the deadband, and blind to thrust along the spin axis.
#include <gtest/gtest.h>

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

// Level, heading north, spinning at 360 deg/s about body x (= north).
Eigen::Quaterniond spinning_attitude(std::int64_t t_us) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * M_PI * 1e-6 * static_cast<double>(t_us), Eigen::Vector3d::UnitX()));
}

TEST(KinematicAccelerationEstimate, SteadyLateralManoeuvreIsExactAfterTheWindowAndHalfWayAtHalfOfIt) {
  Estimate est;
  const Eigen::Vector3d a(0, 3.0, 0);  // east: lift tilted by 17 deg
  const std::int64_t onset_us = 5000000;
  auto v_at = [&](std::int64_t t_us) -> Eigen::Vector3d {
    const double in = std::max(0.0, 1e-6 * static_cast<double>(t_us - onset_us));
    return Eigen::Vector3d(400, 0, 0) + in * a;
  };
  Eigen::Vector3d at_half = Eigen::Vector3d::Zero();
  for (std::int64_t t = 0; t <= onset_us + 3000000; t += kCycle_us) {
    est.update(t, v_at(t), true);
    const Eigen::Vector3d got = est.a_n_mps2(spinning_attitude(t));
    if (t < 2000000 || (t > 2100000 && t <= onset_us)) {
      EXPECT_TRUE(got.isZero(0.0)) << "not filled or not moving at " << t;
    }
    if (t == onset_us + 1000000) at_half = got;
    if (t >= onset_us + 2100000) {
      EXPECT_NEAR((got - a).norm(), 0.0, 1e-9) << t;
    }
  }
  // The window's mean acceleration: lag of half the window (1.0-1.09 s of the 2.0-2.09 s span).
  EXPECT_NEAR(at_half.y(), 1.5, 0.1);
  std::printf("1 s after a 3 m/s^2 onset: %.3f m/s^2\n", at_half.y());
}

TEST(KinematicAccelerationEstimate, StraightFlightScatterBelowTheDeadbandGivesExactlyZero) {
  // The corrected channel's velocity moves by its fix updates; 0.01 m/s per cycle, white, gives a
  // 2 s difference of 0.007 m/s^2 rms per axis (the seed flight's: 0.008 east), 1/7 of the deadband.
  Estimate est;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 0.01);
  int nonzero = 0;
  for (std::int64_t t = 0; t <= 120000000; t += kCycle_us) {
    est.update(t, Eigen::Vector3d(400 + n(rng), n(rng), n(rng)), true);
    if (!est.a_n_mps2(spinning_attitude(t)).isZero(0.0)) ++nonzero;
  }
  EXPECT_EQ(nonzero, 0);
}

TEST(KinematicAccelerationEstimate, ThrustAlongTheSpinAxisDoesNotCountButTheSameAcrossItDoes) {
  const std::array<Eigen::Vector3d, 2> accels{Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0, 0.5, 0)};
  for (const Eigen::Vector3d& a : accels) {
    Estimate est;
    Eigen::Vector3d got = Eigen::Vector3d::Constant(NAN);
    for (std::int64_t t = 0; t <= 3000000; t += kCycle_us) {
      est.update(t, Eigen::Vector3d(400, 0, 0) + 1e-6 * static_cast<double>(t) * a, true);
      got = est.a_n_mps2(spinning_attitude(t));
    }
    const Eigen::Vector3d expected = a.x() != 0 ? Eigen::Vector3d::Zero() : a;
    EXPECT_NEAR((got - expected).norm(), 0.0, 1e-9);
  }
}

TEST(KinematicAccelerationEstimate, GnssInvalidOrAGapStartsTheWindowAgain) {
  const Eigen::Vector3d a(0, 2.0, 0);
  auto v_at = [&](std::int64_t t) -> Eigen::Vector3d { return Eigen::Vector3d(400, 0, 0) + 1e-6 * static_cast<double>(t) * a; };
  for (const bool gap : {false, true}) {
    Estimate est;
    std::int64_t t = 0;
    for (; t <= 3000000; t += kCycle_us) est.update(t, v_at(t), true);
    EXPECT_NEAR((est.a_n_mps2(spinning_attitude(t)) - a).norm(), 0.0, 1e-9);
    if (gap) {
      t += 10 * kCycle_us;  // 100 ms without an update
    } else {
      est.update(t, v_at(t), false);
      EXPECT_TRUE(est.a_n_mps2(spinning_attitude(t)).isZero(0.0));
      t += kCycle_us;
    }
    const std::int64_t restart = t;
    for (; t <= restart + 2100000; t += kCycle_us) {
      est.update(t, v_at(t), true);
      const bool filled = t - restart >= 2000000;
      EXPECT_EQ(est.a_n_mps2(spinning_attitude(t)).isZero(0.0), !filled) << gap << " " << t - restart;
    }
  }
}

}  // namespace
}  // namespace hins::roll
