#pragma once
// A channel's axis error as two small tilts off its nominal axis e, in the angle convention of
// geometry.json (the seed's eq. (10) angles; host_sim draws its true axes with it too):
//   e* = sin(l)cos(m)·e + cos(l)·u + sin(l)sin(m)·w,  l = π/2 + dlambda, m = dmu
//      ≈ e − dlambda·u + dmu·w,
// with (e, u, w) right-handed, u = +y for e = ±x, +z for e = ±y, +x for e = ±z (for an axis off
// the body axes: the next body axis after e's largest component, made orthogonal to e). Both
// tilts are about axes orthogonal to e, so the pair is non-singular for every channel; the
// seed's Δα = sqrt(dlambda² + dmu²).
#include <Eigen/Core>

namespace hins::calib {

struct AxisTiltFrame {
  Eigen::Vector3d u, w;
};

AxisTiltFrame axis_tilt_frame(const Eigen::Vector3d& e_b);

// e* and its partial derivatives with respect to the two tilts.
struct TiltedAxis {
  Eigen::Vector3d e, d_dlambda, d_dmu;
};

TiltedAxis tilted_axis(const Eigen::Vector3d& e_b, const AxisTiltFrame& frame, double dlambda_rad,
                       double dmu_rad);

}  // namespace hins::calib
