#include "hins/abins/calibration_intake.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "abins_rig.hpp"
#include "hins/abins/hybrid_rate_switch.hpp"

namespace hins::abins {
namespace {

using test::kRadPerDeg;

// A module whose channels sit up to 1.3 mm off their nominal places, along and across their
// arms, with biases up to 0.02 m/s²; its calibration is the truth, sealed.
struct Module {
  sim::RedundantGeometry truth = sim::seed_nominal_geometry(0.4);
  ChannelArray bias{};
  calib::ModuleCalibration calibration;
};

Module misplaced_module() {
  Module m;
  for (int i = 0; i < kChannels; ++i) {
    const Eigen::Vector3d d(1e-4 * (i + 1), -0.6e-3 + 1.5e-4 * i, 0.5e-3 - 0.8e-4 * i);
    m.truth.channels[i].rho_b_m += d;
    m.bias[i] = 0.02 * std::sin(i + 1.0);
    calib::ChannelCalibration& c = m.calibration.channels[i];
    c.value.head<3>() = d;
    c.value[calib::kBias] = m.bias[i];
    c.estimated = calib::kSeedParams;
  }
  calib::seal(m.calibration);
  return m;
}

TEST(AbinsCalibrationIntake, TakesTheCalibratedArmsOnTheirAxesAndTheBiases) {
  const Module m = misplaced_module();
  AbinsGeometry g = seed_geometry(0.4);
  AbinsCalibration k;
  const CalibrationIntake in = take_calibration(m.calibration, g, k);
  EXPECT_EQ(in.state, CalibrationState::calibrated);
  ASSERT_TRUE(check_geometry(g).ok());
  const AbinsGeometry nominal = seed_geometry(0.4);
  const AbinsArms arms = arms_of(g);
  for (int i = 0; i < kChannels; ++i) {
    // The arm's own axis: along e for ch1-6, x, y, z for ch7-9; the axes stay nominal.
    const Eigen::Vector3d axis = nominal.ch[i].rho_b_m.normalized();
    EXPECT_NEAR(std::abs(arms.r_m[i]), 0.4 + axis.dot(m.calibration.channels[i].value.head<3>()), 1e-15) << i + 1;
    EXPECT_EQ(g.ch[i].e_b, nominal.ch[i].e_b);
    EXPECT_EQ(k.bias_mps2[i], m.bias[i]);
    EXPECT_EQ(k.scale_factor[i], 0.0);
  }
}

TEST(AbinsCalibrationIntake, RefusesADamagedCalibrationAndLeavesTheNominalValues) {
  Module m = misplaced_module();
  m.calibration.channels[3].value[calib::kBias] += 1e-9;  // after sealing: a flipped bit in flash
  AbinsGeometry g = seed_geometry(0.4);
  AbinsCalibration k;
  k.bias_mps2[0] = 1e-3;
  const CalibrationIntake in = take_calibration(m.calibration, g, k);
  EXPECT_EQ(in.state, CalibrationState::rejected);
  EXPECT_EQ(in.check, calib::CalibrationCheck::kBadCrc);
  for (int i = 0; i < kChannels; ++i) EXPECT_EQ(g.ch[i].rho_b_m, seed_geometry(0.4).ch[i].rho_b_m);
  EXPECT_EQ(k.bias_mps2[0], 1e-3);
}

// The hybrid's accelerometer ω_x at 360 deg/s under 1 g on the misplaced module, mean error over 2 s.
double mean_rate_error_dps(const Module& m, const AbinsConfig& config, CalibrationState expected) {
  HybridRateSwitch hybrid;
  EXPECT_TRUE(hybrid.init(config).ok());
  EXPECT_EQ(hybrid.calibration_intake().state, expected);
  const double w = 360 * kRadPerDeg;
  const sim::MotionLaw motion = test::spin(w);
  double sum = 0;
  constexpr int kCycles = 200;
  for (int k = 0; k < kCycles; ++k) {
    sensing::CycleSample s = sim::sample_motion(motion, m.truth, (k + 1) * test::kCycleUs, test::kCycleUs);
    for (int c = 0; c < kChannels; ++c) s.a_mps2[c] += m.bias[c];
    sum += hybrid.update(s).abins_omega_x_radps - w;
  }
  return sum / kCycles / kRadPerDeg;
}

TEST(AbinsCalibrationIntake, TheCalibratedSwitchRecoversTheSpinRateOfAMisplacedModule) {
  const Module m = misplaced_module();
  AbinsConfig nominal;
  AbinsConfig calibrated = nominal;
  calibrated.has_module_calibration = true;
  calibrated.module_calibration = m.calibration;
  // Sub-millimetre arm errors on 0.8 m baselines and the biases: 0.013 deg/s at 360 deg/s.
  EXPECT_GT(std::abs(mean_rate_error_dps(m, nominal, CalibrationState::nominal)), 0.01);
  EXPECT_LT(std::abs(mean_rate_error_dps(m, calibrated, CalibrationState::calibrated)), 1e-6);
}

TEST(AbinsCalibrationIntake, ASwitchGivenADamagedCalibrationFliesNominalAndFlagsIt) {
  Module m = misplaced_module();
  AbinsConfig damaged;
  damaged.has_module_calibration = true;
  damaged.module_calibration = m.calibration;
  damaged.module_calibration.crc ^= 1u;
  EXPECT_EQ(mean_rate_error_dps(m, damaged, CalibrationState::rejected),
            mean_rate_error_dps(m, AbinsConfig{}, CalibrationState::nominal));
}

}  // namespace
}  // namespace hins::abins
