#pragma once
// The turntable simulator's truth: the module's attitude, inertial rate, its derivative and the
// specific force at O for given gimbal angles, rates and accelerations. Derived independently of
// the calibrator's model (calib::module_kinematics, which sums the gimbal axes' rates in body
// axes): here the attitude is the quaternion product q_nb = q_z(outer)·q_y(middle)·q_x(inner),
// differentiated twice by the product rule, and the rates come from the quaternion kinematics
//   ω_nb^b = 2·Im(q*·q̇),  ω̇_nb^b = 2·Im(q*·q̈)   (q*·q̈ + q̇*·q̇ has the same vector part,
//                                                  q̇*·q̇ = |q̇|² being real).
// The Earth rate is constant in NED, so in body axes d(ω_ie^b)/dt = −ω_nb^b × ω_ie^b; the
// specific force at O is the point P's (minus local gravity) plus ω̇ × ρ + ω × (ω × ρ). An error
// in either derivation shows as a disagreement (tests/host_sim/turntable), not as a calibration
// that checks itself against its own mistake.
#include <Eigen/Core>

#include "hins/calib/turntable_kinematics.hpp"

namespace hins::sim {

calib::ModuleKinematics gimbal_truth_kinematics(const calib::TableMotion& m, const calib::TableSite& site,
                                                const Eigen::Vector3d& offset_b_m);

}  // namespace hins::sim
