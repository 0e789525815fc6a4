#include "hins/calib/axis_tilt.hpp"

#include <gtest/gtest.h>

#include "hins/sim/redundant_geometry.hpp"

namespace hins::calib {
namespace {

TEST(CalibAxisTilt, FrameMatchesGeometryJsonForEveryChannelAxis) {
  // axis_frame_u / axis_frame_w of independent-seedlike-120s/geometry.json, channels 1..9: the
  // simulation draws its tilts in this frame too (host_sim's perturbed), so a recovered "truth"
  // is a calibration, not a convention.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d e[9] = {x, y, z, -x, -y, -z, y, z, x};
  const Eigen::Vector3d u[9] = {y, z, x, y, z, x, z, x, y};
  const Eigen::Vector3d w[9] = {z, x, y, -z, -x, -y, x, y, z};
  for (int i = 0; i < 9; ++i) {
    const AxisTiltFrame f = axis_tilt_frame(e[i]);
    EXPECT_EQ(f.u, u[i]) << "channel " << i + 1;
    EXPECT_EQ(f.w, w[i]) << "channel " << i + 1;
  }
}

TEST(CalibAxisTilt, FrameIsOrthonormalForAnAxisOffTheBodyAxes) {
  const Eigen::Vector3d e = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
  const AxisTiltFrame f = axis_tilt_frame(e);
  EXPECT_NEAR(f.u.dot(e), 0.0, 1e-15);
  EXPECT_NEAR(f.u.norm(), 1.0, 1e-15);
  EXPECT_LT((f.w - e.cross(f.u)).norm(), 1e-15);
}

TEST(CalibAxisTilt, FollowsTheGeometryJsonAngleConvention) {
  // e* = sin(l)cos(m) e + cos(l) u + sin(l)sin(m) w, l = π/2 + 0.01, m = 0.02, for e = +x:
  // (0.99975001708, -0.00999983333, 0.01999766677).
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t = tilted_axis(x, axis_tilt_frame(x), 0.01, 0.02).e;
  EXPECT_NEAR(t.x(), 0.9997500170828264, 1e-15);
  EXPECT_NEAR(t.y(), -0.009999833334166612, 1e-15);
  EXPECT_NEAR(t.z(), 0.019997666768331163, 1e-15);
  EXPECT_NEAR(t.norm(), 1.0, 1e-15);
}

TEST(CalibAxisTilt, SmallTiltsTurnTheAxisByMinusDlambdaAlongUAndDmuAlongW) {
  const Eigen::Vector3d e = Eigen::Vector3d::UnitY();  // channel 7: u = +z, w = +x
  const AxisTiltFrame f = axis_tilt_frame(e);
  const Eigen::Vector3d t = tilted_axis(e, f, 2e-6, -3e-6).e;
  EXPECT_LT((t - (e - 2e-6 * Eigen::Vector3d::UnitZ() - 3e-6 * Eigen::Vector3d::UnitX())).norm(), 1e-11);
  EXPECT_EQ(tilted_axis(e, f, 0, 0).e, e);  // zero tilts: the nominal axis to the bit
}

TEST(CalibAxisTilt, DerivativesMatchCentralDifferences) {
  const Eigen::Vector3d e = Eigen::Vector3d(0.2, -0.9, 0.4).normalized();
  const AxisTiltFrame f = axis_tilt_frame(e);
  const double l = 0.013, m = -0.021, h = 1e-5;
  const TiltedAxis t = tilted_axis(e, f, l, m);
  const Eigen::Vector3d dl = (tilted_axis(e, f, l + h, m).e - tilted_axis(e, f, l - h, m).e) / (2 * h);
  const Eigen::Vector3d dm = (tilted_axis(e, f, l, m + h).e - tilted_axis(e, f, l, m - h).e) / (2 * h);
  EXPECT_LT((t.d_dlambda - dl).norm(), 1e-9);
  EXPECT_LT((t.d_dmu - dm).norm(), 1e-9);
  EXPECT_NEAR(t.e.norm(), 1.0, 1e-15);
}

TEST(CalibAxisTilt, BothTiltsTurnTheAxisAcrossItselfForEveryChannel) {
  // Non-singular: at zero tilts the two derivatives are orthonormal and orthogonal to e.
  for (const sim::RedundantChannel& ch : sim::seed_nominal_geometry(0.4).channels) {
    const TiltedAxis t = tilted_axis(ch.e_b, axis_tilt_frame(ch.e_b), 0, 0);
    EXPECT_NEAR(t.d_dlambda.dot(ch.e_b), 0.0, 1e-16);
    EXPECT_NEAR(t.d_dmu.dot(ch.e_b), 0.0, 1e-16);
    EXPECT_NEAR(t.d_dlambda.dot(t.d_dmu), 0.0, 1e-16);
    EXPECT_NEAR(t.d_dlambda.norm(), 1.0, 1e-16);
    EXPECT_NEAR(t.d_dmu.norm(), 1.0, 1e-16);
  }
}

}  // namespace
}  // namespace hins::calib
