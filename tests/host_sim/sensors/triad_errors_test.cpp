#include "hins/sim/triad_errors.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <vector>

#include "sample_stats.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kMicroG = 9.80665e-6;

TEST(TriadErrorModel, MisalignmentAndScaleFactorApplyAsDiagScaleTimesAlignment) {
  TriadErrors e;
  e.misalignment << 0, 1e-3, -2e-3,  //
      0.5e-3, 0, 1.5e-3,             //
      -1e-3, 3e-3, 0;
  e.scale_factor = {1e-3, -2e-3, 5e-4};
  Rng rng(1);
  TriadErrorModel m(e, rng);
  const Eigen::Vector3d in(6.283, -0.2, 0.7);
  const Eigen::Vector3d expected =
      (Eigen::Vector3d::Ones() + e.scale_factor).asDiagonal() * (Eigen::Matrix3d::Identity() + e.misalignment) * in;
  EXPECT_LT((m.apply(in, 0.01, rng).value - expected).norm(), 1e-14);  // rounding of ~6 rad/s
}

TEST(TriadErrorModel, BiasPerAxisIsAddedExactly) {
  TriadErrors e;
  e.bias = {1e-4, -2e-4, 3e-4};
  Rng rng(1);
  TriadErrorModel m(e, rng);
  const Eigen::Vector3d out = m.apply({1, 2, 3}, 0.01, rng).value;
  EXPECT_DOUBLE_EQ(out.x(), 1 + 1e-4);
  EXPECT_DOUBLE_EQ(out.y(), 2 - 2e-4);
  EXPECT_DOUBLE_EQ(out.z(), 3 + 3e-4);
  EXPECT_EQ(m.bias(), e.bias);
}

TEST(TriadErrorModel, ASaturatedAxisFlagsThatAxisOnly) {
  TriadErrors e;
  e.range = 1.0;
  Rng rng(1);
  TriadErrorModel m(e, rng);
  EXPECT_EQ(m.apply({0.5, -0.5, 0.9}, 0.01, rng).saturated_axes, 0u);
  const TriadSample s = m.apply({0.5, -1.5, 0.9}, 0.01, rng);
  EXPECT_EQ(s.saturated_axes, 1u << 1);
  EXPECT_EQ(s.value.y(), -1.0);
}

TEST(GyroErrors, ReferenceBoardDefaults) {
  const GyroErrors g;
  EXPECT_EQ(g.scale_factor, Eigen::Vector3d(1e-3, 0, 0));  // the seed's x-gyro scale factor
  EXPECT_DOUBLE_EQ(g.noise_density / std::sqrt(0.01), 0.028 * kDeg);  // 0.0028 deg/s/√Hz at 100 Hz
  EXPECT_DOUBLE_EQ(g.range, 2000 * kDeg);
  EXPECT_EQ(g.bits, 16);
  Rng rng(1);
  EXPECT_NEAR(ChannelErrorModel(g.axis(0), rng).lsb() / kDeg, 0.061, 1e-4);
  EXPECT_DOUBLE_EQ(g.instability_std, 5 * kDeg / 3600);
}

TEST(GyroErrorModel, ReferenceGyroIntervalNoiseIsAbout0028DegPerSecond) {
  // Noise 0.028 deg/s per 10 ms, plus the 1 kHz chip's 0.061 deg/s LSB (LSB²/12 per chip
  // sample: 0.0285 deg/s in all). Instability off, so the mean isolates the quantisation.
  GyroErrors g;
  g.scale_factor.setZero();
  g.instability_std = 0;
  Rng rng(4);
  TriadErrorModel m(g, rng);
  std::vector<double> z;
  for (int i = 0; i < 20000; ++i) z.push_back(m.apply({2 * std::numbers::pi, 0, 0.01}, 0.01, rng).value.z() - 0.01);
  EXPECT_NEAR(test::stddev(z) / kDeg, 0.0285, 0.03 * 0.0285);
  EXPECT_NEAR(test::mean(z) / kDeg, 0.0, 0.002);  // dithered: no quantisation bias
}

TEST(AccelErrors, ReferenceBoardDefaults) {
  const AccelErrors a;
  EXPECT_DOUBLE_EQ(a.noise_density, 70 * kMicroG);
  EXPECT_DOUBLE_EQ(a.range, 16 * 9.80665);
  EXPECT_EQ(a.bits, 16);
  EXPECT_EQ(a.position_b_m, Eigen::Vector3d::Zero());  // the IMU defines O
}

TEST(TriadErrorModel, RejectsMisalignmentWithADiagonal) {
  TriadErrors e;
  e.misalignment(1, 1) = 1e-3;
  Rng rng(1);
  try {
    TriadErrorModel m(e, rng, "gyro");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), ::testing::HasSubstr("gyro.misalignment"));
  }
}

}  // namespace
}  // namespace hins::sim
