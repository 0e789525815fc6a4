#include "hins/sim/redundant_geometry.hpp"

#include <cmath>
#include <string>

#include "config_check.hpp"
#include "hins/calib/axis_tilt.hpp"

namespace hins::sim {

RedundantGeometry seed_nominal_geometry(double arm_m) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  RedundantGeometry g;
  g.channels = {RedundantChannel{arm_m * x, x},  RedundantChannel{arm_m * y, y},
                RedundantChannel{arm_m * z, z},  RedundantChannel{-arm_m * x, -x},
                RedundantChannel{-arm_m * y, -y}, RedundantChannel{-arm_m * z, -z},
                RedundantChannel{arm_m * x, y},  RedundantChannel{arm_m * y, z},
                RedundantChannel{arm_m * z, x}};
  return g;
}

RedundantChannel perturbed(const RedundantChannel& nominal, const ChannelGeometryError& error) {
  return {nominal.rho_b_m + error.drho_m,
          calib::tilted_axis(nominal.e_b, calib::axis_tilt_frame(nominal.e_b), error.dlambda_rad, error.dmu_rad).e};
}

void validate(const RedundantGeometry& geometry, std::string_view name) {
  for (std::size_t i = 0; i < geometry.channels.size(); ++i) {
    const RedundantChannel& c = geometry.channels[i];
    const std::string field = "channels[" + std::to_string(i) + "]";
    check::finite(c.rho_b_m, name, field + ".rho_b_m");
    if (!c.e_b.allFinite() || std::abs(c.e_b.norm() - 1) > 1e-9)
      check::fail(name, field + ".e_b", "(norm " + std::to_string(c.e_b.norm()) + ")",
                  "a finite unit vector");
  }
}

}  // namespace hins::sim
