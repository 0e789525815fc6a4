#include "hins/sim/redundant_block.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hins/calib/axis_tilt.hpp"

#include "sample_stats.hpp"

namespace hins::sim {
namespace {

RedundantBlockModel make(const RedundantBlockConfig& c, std::uint64_t seed) {
  Rng geometry = substream(seed, SensorStream::kRedundantGeometry);
  Rng channels = substream(seed, SensorStream::kRedundantChannels);
  return RedundantBlockModel(c, geometry, channels);
}

TEST(RedundantBlockModel, DrawnPlacementErrorHasTheSeedsRmsOf0_0003PercentOfTheArm) {
  const RedundantBlockConfig c;  // 3e-6 of 0.4 m = 1.2 µm
  double sum_sq = 0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const RedundantBlockModel m = make(c, seed);
    for (int i = 0; i < 9; ++i, ++n)
      sum_sq += (m.true_geometry().channels[i].rho_b_m - m.nominal_geometry().channels[i].rho_b_m).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1.2e-6, 0.03 * 1.2e-6);
}

TEST(RedundantBlockModel, DrawnAxisErrorHasTheConfiguredRmsAngle) {
  RedundantBlockConfig c;
  c.axis_error_rad = 1e-3;
  double sum_sq = 0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const RedundantBlockModel m = make(c, seed);
    for (int i = 0; i < 9; ++i, ++n) {
      const Eigen::Vector3d e = m.nominal_geometry().channels[i].e_b, t = m.true_geometry().channels[i].e_b;
      const calib::AxisTiltFrame f = calib::axis_tilt_frame(e);
      const double dlambda = std::asin(-t.dot(f.u)), dmu = std::atan2(t.dot(f.w), t.dot(e));
      sum_sq += dlambda * dlambda + dmu * dmu;
    }
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 1e-3, 0.03e-3);
}

TEST(RedundantBlockModel, FixedErrorsGiveExactlyThatTrueGeometry) {
  RedundantBlockConfig c;
  c.placement_error_rel = 0;
  c.axis_error_rad = 0;
  c.fixed_errors[6] = {{1e-5, -2e-5, 0}, 5e-4, -2e-4};
  const RedundantBlockModel m = make(c, 3);
  const RedundantChannel expected = perturbed(c.nominal.channels[6], c.fixed_errors[6]);
  EXPECT_EQ(m.true_geometry().channels[6].rho_b_m, expected.rho_b_m);
  EXPECT_EQ(m.true_geometry().channels[6].e_b, expected.e_b);
  EXPECT_EQ(m.true_geometry().channels[0].e_b, c.nominal.channels[0].e_b);
}

TEST(RedundantBlockModel, GeometryDoesNotDependOnChannelNoiseSettings) {
  RedundantBlockConfig quiet, noisy;
  noisy.channel.noise_density *= 10;
  noisy.channel.bias_std = 1e-3;
  const RedundantBlockModel a = make(quiet, 8), b = make(noisy, 8);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(a.true_geometry().channels[i].rho_b_m, b.true_geometry().channels[i].rho_b_m);
}

TEST(RedundantBlockModel, EachChannelDrawsItsOwnTurnOnBiasOfFiveMicroG) {
  std::vector<double> b;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const RedundantBlockModel m = make(RedundantBlockConfig{}, seed);
    for (int i = 0; i < 9; ++i) b.push_back(m.bias_mps2(i));
  }
  EXPECT_NE(b[0], b[1]);
  EXPECT_NEAR(test::stddev(b), 5 * 9.80665e-6, 0.03 * 5 * 9.80665e-6);
}

TEST(RedundantBlockModel, ReferenceChannelIsAdxl355ClassAt8g) {
  const ChannelErrors e = reference_redundant_channel_errors();
  EXPECT_DOUBLE_EQ(e.noise_density, 25 * 9.80665e-6);
  EXPECT_DOUBLE_EQ(e.range, 8 * 9.80665);
  EXPECT_EQ(e.bits, 20);
  // ±8 g at 0.4 m saturates above ≈800 deg/s (HIGH-SPIN item 7)
  EXPECT_NEAR(std::sqrt(e.range / 0.4) * 180 / std::numbers::pi, 802, 1);
}

TEST(RedundantBlockModel, RejectsInvalidConfigNamingTheField) {
  const auto message = [](const RedundantBlockConfig& c) {
    try {
      make(c, 1);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string("accepted");
  };
  RedundantBlockConfig c;
  c.placement_error_rel = -1e-6;
  EXPECT_THAT(message(c), ::testing::HasSubstr("redundant.placement_error_rel"));
  c = {};
  c.fixed_errors[4].dmu_rad = std::nan("");
  EXPECT_THAT(message(c), ::testing::HasSubstr("redundant.fixed_errors[4].dmu_rad"));
  c = {};
  c.channel.bits = 40;
  EXPECT_THAT(message(c), ::testing::HasSubstr("redundant.channel.bits"));
}

}  // namespace
}  // namespace hins::sim
