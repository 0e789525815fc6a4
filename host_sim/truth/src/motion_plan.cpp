#include "hins/sim/truth/motion_plan.hpp"

#include <algorithm>
#include <numbers>

namespace hins::sim::truth {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}

EulerKinematics PlannedSegment::euler_at(double t_s) const {
  const double tau = t_s - t0_s;
  EulerKinematics e = at_start;
  e.angle_rad = at_start.angle_rad + tau * (at_start.rate_radps + 0.5 * tau * at_start.accel_radps2);
  e.rate_radps = at_start.rate_radps + tau * at_start.accel_radps2;
  return e;
}

Eigen::Vector3d PlannedSegment::accel_n_mps2(const Eigen::Matrix3d& c_nb) const {
  Eigen::Vector3d a_n = c_nb * accel_body_mps2 + accel_ned_mps2;
  if (hold_height) a_n.z() = 0;
  return a_n;
}

MotionPlan::MotionPlan(const TrajectorySpec& spec)
    : cycle_s_(spec.cycle_s),
      steps_per_cycle_(spec.steps_per_cycle),
      total_cycles_(cycle_count(spec.duration_s, spec.cycle_s, "duration_s")) {
  EulerKinematics next;
  next.angle_rad = kRadPerDeg * Eigen::Vector3d(spec.start.roll_deg, spec.start.pitch_deg, spec.start.yaw_deg);
  next.rate_radps = kRadPerDeg * spec.start.euler_rate_dps;
  std::int64_t cycle = 0;
  for (std::size_t i = 0; i < spec.segments.size() && cycle < total_cycles_; ++i) {
    const MotionSegment& in = spec.segments[i];
    PlannedSegment seg;
    seg.name = in.name;
    seg.first_cycle = cycle;
    seg.end_cycle = std::min(total_cycles_, cycle + cycle_count(in.duration_s, spec.cycle_s, in.name));
    seg.t0_s = time_of_step(cycle * steps_per_cycle_);
    seg.at_start = next;
    if (in.euler_rate_dps) seg.at_start.rate_radps = kRadPerDeg * *in.euler_rate_dps;
    seg.at_start.accel_radps2 = kRadPerDeg * in.euler_accel_dps2;
    seg.accel_body_mps2 = in.accel_body_mps2;
    seg.accel_ned_mps2 = in.accel_ned_mps2;
    seg.hold_height = in.hold_height;
    next = seg.euler_at(time_of_step(seg.end_cycle * steps_per_cycle_));
    next.accel_radps2.setZero();
    cycle = seg.end_cycle;
    segments_.push_back(std::move(seg));
  }
}

}  // namespace hins::sim::truth
