#pragma once
// Where the nine redundant accelerometers sit and where they point, nominal and true.
#include <array>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hins/sensing/cycle_sample.hpp"

namespace hins::sim {

struct RedundantChannel {
  Eigen::Vector3d rho_b_m = Eigen::Vector3d::Zero();  // position from O, body FRD
  Eigen::Vector3d e_b = Eigen::Vector3d::UnitX();     // unit sensing axis, body FRD
};

struct RedundantGeometry {
  std::array<RedundantChannel, sensing::kRedundantChannels> channels{};
};

// The seed's layout (eqs. 2-4), arm R from O: ch1..6 at ±R along +x,+y,+z,−x,−y,−z with the
// axis collinear to rho; ch7 e=+y at (R,0,0); ch8 e=+z at (0,R,0); ch9 e=+x at (0,0,R).
RedundantGeometry seed_nominal_geometry(double arm_m = 0.4);

// Placement and axis error of one channel. The axis error is two small tilts in the convention
// of geometry.json ("axis_angle_convention", the seed's eq. (10) angles), the estimator's own
// (calib::tilted_axis, calib/axis_tilt.hpp): e_true ≈ e − dlambda·u + dmu·w.
struct ChannelGeometryError {
  Eigen::Vector3d drho_m = Eigen::Vector3d::Zero();
  double dlambda_rad = 0;
  double dmu_rad = 0;
};

RedundantChannel perturbed(const RedundantChannel& nominal, const ChannelGeometryError& error);

// Each rho finite, each e finite and of unit length (to 1e-9).
void validate(const RedundantGeometry& geometry, std::string_view name);

}  // namespace hins::sim
