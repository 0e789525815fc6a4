#include "hins/roll/kinematic_acceleration_estimate.hpp"

namespace hins::roll {

void KinematicAccelerationEstimate::update(std::int64_t t_us, const Eigen::Vector3d& v_ned_mps, bool valid) {
  if (!valid || (count_ > 0 && (t_us - last_update_us_ > kMaxGap_us || t_us <= last_update_us_))) reset();
  if (!valid) return;
  last_update_us_ = t_us;
  latest_ = {t_us, v_ned_mps};
  if (count_ > 0 && t_us - ring_[static_cast<std::size_t>(newest_)].t_us < kPushPeriod_us - kPushSlack_us) return;
  newest_ = (newest_ + 1) % kSlots;
  ring_[static_cast<std::size_t>(newest_)] = latest_;
  if (count_ < kSlots) ++count_;
}

Eigen::Vector3d KinematicAccelerationEstimate::a_n_mps2(const Eigen::Quaterniond& q_nb) const {
  if (count_ < kSlots) return Eigen::Vector3d::Zero();
  const Entry& oldest = ring_[static_cast<std::size_t>((newest_ + 1) % kSlots)];
  const Eigen::Vector3d a = (latest_.v_ned_mps - oldest.v_ned_mps) / (1e-6 * static_cast<double>(latest_.t_us - oldest.t_us));
  const Eigen::Vector3d spin_axis_n = q_nb * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d across = a - a.dot(spin_axis_n) * spin_axis_n;
  return across.norm() >= kDeadband_mps2 + kDeadbandPerAccel * a.norm() ? a : Eigen::Vector3d::Zero();
}

}  // namespace hins::roll
