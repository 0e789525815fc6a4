#include "hins/roll/kinematic_acceleration_estimate.hpp"

namespace hins::roll {
namespace {

Eigen::Vector3d mean_acceleration(const Eigen::Vector3d& v0, std::int64_t t0_us, const Eigen::Vector3d& v1,
                                  std::int64_t t1_us) {
  return (v1 - v0) / (1e-6 * static_cast<double>(t1_us - t0_us));
}

}  // namespace

void KinematicAccelerationEstimate::update(std::int64_t t_us, const Eigen::Vector3d& v_ned_mps, bool valid) {
  if (!valid || (count_ > 0 && (t_us - last_update_us_ > kMaxGap_us || t_us <= last_update_us_))) reset();
  if (!valid) return;
  last_update_us_ = t_us;
  latest_ = {t_us, v_ned_mps};
  if (count_ > 0 && t_us - pushed(0).t_us < kPushPeriod_us - kPushSlack_us) return;
  newest_ = (newest_ + 1) % kSlots;
  ring_[static_cast<std::size_t>(newest_)] = latest_;
  if (count_ < kSlots) ++count_;
}

LiftAcceleration KinematicAccelerationEstimate::estimate(const Eigen::Quaterniond& q_nb) const {
  if (count_ < kSlots) return {};
  const Entry &oldest = pushed(kSlots - 1), &middle = pushed((kSlots - 1) / 2);
  const Eigen::Vector3d a = mean_acceleration(oldest.v_ned_mps, oldest.t_us, latest_.v_ned_mps, latest_.t_us);
  const Eigen::Vector3d spin_axis_n = q_nb * Eigen::Vector3d::UnitX();
  auto across = [&](const Eigen::Vector3d& x) { return (x - x.dot(spin_axis_n) * spin_axis_n).norm(); };
  const double deadband = kDeadband_mps2 + kDeadbandPerAccel * a.norm();
  if (across(a) < deadband) return {};
  const Eigen::Vector3d change = mean_acceleration(middle.v_ned_mps, middle.t_us, latest_.v_ned_mps, latest_.t_us) -
                                 mean_acceleration(oldest.v_ned_mps, oldest.t_us, middle.v_ned_mps, middle.t_us);
  return {a, across(change) < 2.0 * deadband};
}

}  // namespace hins::roll
