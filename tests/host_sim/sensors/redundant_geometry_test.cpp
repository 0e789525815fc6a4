#include "hins/sim/redundant_geometry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hins/calib/axis_tilt.hpp"

namespace hins::sim {
namespace {

TEST(SeedNominalGeometry, PlacesTheNineChannelsAsInEqs2To4) {
  const RedundantGeometry g = seed_nominal_geometry(0.4);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d rho[9] = {0.4 * x, 0.4 * y, 0.4 * z, -0.4 * x, -0.4 * y, -0.4 * z, 0.4 * x, 0.4 * y, 0.4 * z};
  const Eigen::Vector3d e[9] = {x, y, z, -x, -y, -z, y, z, x};
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(g.channels[i].rho_b_m, rho[i]) << "channel " << i + 1;
    EXPECT_EQ(g.channels[i].e_b, e[i]) << "channel " << i + 1;
  }
}

TEST(Perturbed, TurnsTheAxisByTheEstimatorsTilts) {
  // One convention for the simulated and the estimated tilts (calib/axis_tilt.hpp pins it).
  const Eigen::Vector3d e = Eigen::Vector3d::UnitY();
  const RedundantChannel c = perturbed({{0.4, 0, 0}, e}, {{0, 0, 0}, 2e-6, -3e-6});
  EXPECT_EQ(c.e_b, calib::tilted_axis(e, calib::axis_tilt_frame(e), 2e-6, -3e-6).e);
}

TEST(Perturbed, AddsPlacementErrorToRho) {
  const RedundantChannel c = perturbed({{0, 0, 0.4}, {1, 0, 0}}, {{1e-6, -2e-6, 3e-6}, 0, 0});
  EXPECT_EQ(c.rho_b_m, Eigen::Vector3d(1e-6, -2e-6, 0.4 + 3e-6));
  EXPECT_EQ(c.e_b, Eigen::Vector3d(1, 0, 0));
}

TEST(RedundantGeometry, RejectsANonUnitAxisNamingTheChannel) {
  RedundantGeometry g = seed_nominal_geometry();
  g.channels[2].e_b = {0, 0, 1.001};
  try {
    validate(g, "redundant.nominal");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_THAT(ex.what(), ::testing::HasSubstr("redundant.nominal.channels[2].e_b"));
  }
}

}  // namespace
}  // namespace hins::sim
