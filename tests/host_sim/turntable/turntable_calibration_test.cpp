#include "hins/sim/calibration_session.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hins/sim/turntable_simulator.hpp"
#include "turntable_test_setup.hpp"

namespace hins::sim {
namespace {

double tilt_error(const calib::ParamVector& a, const calib::ParamVector& b) {
  return std::hypot(a[calib::kDlambda] - b[calib::kDlambda], a[calib::kDmu] - b[calib::kDmu]);
}

TEST(TurntableCalibration, RecoversTheTrueErrorsFromNoiseFreeRecords) {
  // Every channel, the IMU's too, from the encoders' record alone: what is left is the
  // encoders' interpolation within a 10 ms sample (≈1e-10 m), not the estimator.
  TurntableSetup s = test::program_setup("tumble", {"program.duration_s=30", "estimator.scale=true",
                                                    "imu.position_m=[0.01, -0.02, 0.005]"});
  test::without_noise(s);
  TurntableSimulator sim(s);
  const CalibrationOutcome o = calibrate_records(s, sim.record(), false);
  ASSERT_EQ(o.failed_channel, -1) << o.failure();
  for (int c = 0; c < calib::kCalibratedChannels; ++c) {
    const calib::ParamVector& est = o.result.channels[c].value;
    const calib::ParamVector& truth = sim.truth().channels[c].value;
    const bool gyro = c >= calib::kFirstGyro && c < calib::kFirstImuAccel;
    if (!gyro) {
      EXPECT_LT((est.head<3>() - truth.head<3>()).norm(), 2e-9) << calib::channel_name(c);
    }
    EXPECT_LT(tilt_error(est, truth), 2e-8) << calib::channel_name(c);
    EXPECT_NEAR(est[calib::kBias], truth[calib::kBias], 1e-8) << calib::channel_name(c);
    EXPECT_NEAR(est[calib::kScale], truth[calib::kScale], 1e-9) << calib::channel_name(c);
  }
  // The IMU truth is not small: scale factors and misalignments of 1e-3, a real lever arm.
  EXPECT_GT(std::fabs(sim.truth().channels[calib::kFirstGyro].value[calib::kScale]), 1e-5);
  EXPECT_NEAR(o.result.channels[calib::kFirstImuAccel + 1].value[calib::kDrhoY], -0.02, 1e-8);
}

TEST(TurntableCalibration, ReportedStdMatchesTheScatterOverSeeds) {
  // Normalised errors (estimate − truth)/σ over 30 seeds × 9 channels of 5 s runs: their RMS is 1 when the
  // reported σ is the real scatter.
  TurntableSetup s = test::program_setup("tumble", {"program.duration_s=5", "module.noise_class=medium",
                                                    "imu.enabled=false"});
  calib::ParamVector sum_z2 = calib::ParamVector::Zero();
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    s.seed = seed;
    TurntableSimulator sim(s);
    const CalibrationOutcome o = calibrate_records(s, sim.record(), false);
    ASSERT_EQ(o.failed_channel, -1) << o.failure();
    for (int c = 0; c < calib::kRedundant; ++c, ++n)
      for (int p = 0; p < calib::kParamCount; ++p)
        if (o.result.channels[c].estimated & calib::param_bit(p)) {
          const double z = (o.result.channels[c].value[p] - sim.truth().channels[c].value[p]) / o.result.channels[c].sd[p];
          sum_z2[p] += z * z;
        }
  }
  for (int p = 0; p < calib::kParamCount; ++p) {
    if (!(calib::kSeedParams & calib::param_bit(p))) continue;
    EXPECT_NEAR(std::sqrt(sum_z2[p] / n), 1.0, 0.2) << calib::param_name(p);
  }
}

TEST(TurntableCalibration, RefusesAProgramSpinningAboutOneAxisOnly) {
  const ProgramObservability o = assess_program(test::program_setup("single-axis", {"module.noise_class=high", "program.duration_s=30"}));
  EXPECT_NE(o.refusal.find("program 'single-axis' cannot see"), std::string::npos) << o.refusal;
  EXPECT_NE(o.refusal.find("first a1.drho_x (it would be known to ±"), std::string::npos) << o.refusal;
  EXPECT_NE(o.refusal.find("gyro_x.scale"), std::string::npos) << o.refusal;
  EXPECT_EQ(o.refusal.find('\n'), std::string::npos);
  EXPECT_TRUE(o.reports[0].unseen & calib::param_bit(calib::kDrhoX));
}

TEST(TurntableCalibration, BuiltInProgramsSeeEveryParameter) {
  for (const char* p : {"seed-simple", "tumble"}) {
    const ProgramObservability o = assess_program(test::program_setup(p, {"module.noise_class=low", "estimator.scale=true",
                                                                          "program.duration_s=30"}));
    EXPECT_EQ(o.refusal, "") << p;
    EXPECT_EQ(o.channels, calib::kCalibratedChannels);
  }
}

TEST(TurntableCalibration, TumbleIsPredictedToBeatSeedSimple) {
  // The information matrices alone (the Monte-Carlo of Table 1 confirms it, LABELS long).
  double rho[2] = {0, 0}, alpha[2] = {0, 0};
  int k = 0;
  for (const char* p : {"seed-simple", "tumble"}) {
    const ProgramObservability o = assess_program(test::program_setup(p, {"imu.enabled=false", "program.duration_s=40"}));
    for (int c = 0; c < calib::kRedundant; ++c) {
      rho[k] += o.reports[c].posterior_sd.head<3>().norm();
      alpha[k] += std::hypot(o.reports[c].posterior_sd[calib::kDlambda], o.reports[c].posterior_sd[calib::kDmu]);
    }
    ++k;
  }
  EXPECT_LT(rho[1] / rho[0], 0.75);
  EXPECT_LT(alpha[1] / alpha[0], 0.8);
}

TEST(TurntableCalibration, ConvergenceIsReportedEveryPeriod) {
  const TurntableSetup s = test::program_setup("seed-simple", {"program.duration_s=5", "estimator.report_period_s=0.5"});
  TurntableSimulator sim(s);
  const CalibrationOutcome o = calibrate_records(s, sim.record());
  ASSERT_EQ(o.failed_channel, -1);
  ASSERT_FALSE(o.history.empty());
  EXPECT_DOUBLE_EQ(o.history.back().t_s, 5.0);
  int at_end = 0;
  for (const ConvergenceRow& r : o.history) at_end += r.t_s == 5.0;
  EXPECT_EQ(at_end, calib::kCalibratedChannels);
  // σ shrinks as data accumulate.
  std::vector<double> sd;
  for (const ConvergenceRow& r : o.history)
    if (r.channel == 0) sd.push_back(r.sd[calib::kDrhoX]);
  ASSERT_EQ(sd.size(), 10u);
  EXPECT_LT(sd.back(), 0.5 * sd.front());
}

}  // namespace
}  // namespace hins::sim
