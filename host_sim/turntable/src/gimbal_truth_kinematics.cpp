#include "hins/sim/gimbal_truth_kinematics.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "hins/sim/truth/wgs84.hpp"

namespace hins::sim {
namespace {

using Q = Eigen::Quaterniond;

Q pure(const Eigen::Vector3d& v) { return Q(0.0, v.x(), v.y(), v.z()); }
Q scaled(const Q& q, double s) { return Q(q.w() * s, q.x() * s, q.y() * s, q.z() * s); }
Q sum(const Q& a, const Q& b) { return Q(a.w() + b.w(), a.x() + b.x(), a.y() + b.y(), a.z() + b.z()); }

// One gimbal's rotation about unit axis a by angle α and its first two time derivatives:
// q = (cos α/2, a sin α/2), dq/dα = ½·q·(0, a), d²q/dα² = −¼·q.
struct AxisQuaternion {
  Q q, dq, ddq;
};

AxisQuaternion axis_quaternion(const Eigen::Vector3d& a, double angle, double rate, double accel) {
  AxisQuaternion r;
  r.q = Q(Eigen::AngleAxisd(angle, a));
  const Q half_q_a = scaled(r.q * pure(a), 0.5);
  r.dq = scaled(half_q_a, rate);
  r.ddq = sum(scaled(half_q_a, accel), scaled(r.q, -0.25 * rate * rate));
  return r;
}

}  // namespace

calib::ModuleKinematics gimbal_truth_kinematics(const calib::TableMotion& m, const calib::TableSite& site,
                                                const Eigen::Vector3d& offset_b_m) {
  const AxisQuaternion z = axis_quaternion(Eigen::Vector3d::UnitZ(), m.angle_rad[calib::kOuter],
                                           m.rate_radps[calib::kOuter], m.accel_radps2[calib::kOuter]);
  const AxisQuaternion y = axis_quaternion(Eigen::Vector3d::UnitY(), m.angle_rad[calib::kMiddle],
                                           m.rate_radps[calib::kMiddle], m.accel_radps2[calib::kMiddle]);
  const AxisQuaternion x = axis_quaternion(Eigen::Vector3d::UnitX(), m.angle_rad[calib::kInner],
                                           m.rate_radps[calib::kInner], m.accel_radps2[calib::kInner]);
  const Q q = z.q * y.q * x.q;
  const Q dq = sum(sum(z.dq * y.q * x.q, z.q * y.dq * x.q), z.q * y.q * x.dq);
  const Q ddq = sum(sum(sum(z.ddq * y.q * x.q, z.q * y.ddq * x.q), z.q * y.q * x.ddq),
                    scaled(sum(sum(z.dq * y.dq * x.q, z.dq * y.q * x.dq), z.q * y.dq * x.dq), 2.0));
  const Eigen::Vector3d omega_nb_b = 2.0 * (q.conjugate() * dq).vec();
  const Eigen::Vector3d domega_nb_b = 2.0 * (q.conjugate() * ddq).vec();

  calib::ModuleKinematics k;
  k.C_nb = q.toRotationMatrix();
  const Eigen::Matrix3d C_bn = k.C_nb.transpose();
  const double w_ie = truth::kEarthRate_radps;
  const Eigen::Vector3d omega_ie_b = C_bn * Eigen::Vector3d(w_ie * std::cos(site.lat_rad), 0.0, -w_ie * std::sin(site.lat_rad));
  k.omega_ib_b_radps = omega_nb_b + omega_ie_b;
  k.domega_ib_b_radps2 = domega_nb_b - omega_nb_b.cross(omega_ie_b);
  const Eigen::Vector3d& w = k.omega_ib_b_radps;
  const Eigen::Vector3d& dw = k.domega_ib_b_radps2;
  k.f_O_b_mps2 = C_bn * Eigen::Vector3d(0.0, 0.0, -site.gravity_mps2) + dw.cross(offset_b_m) + w.cross(w.cross(offset_b_m));
  return k;
}

}  // namespace hins::sim
