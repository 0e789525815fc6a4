#pragma once
// A validated TrajectorySpec laid out on the integer cycle grid: per segment its cycle range and
// the Euler angles, rates and angle accelerations at its start (chained across segments), so the
// attitude at any time is a closed-form quadratic. Times come from integer step counts, never
// from accumulated sums, so segment boundaries land exactly on grid nodes.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hins/sim/trajectory_spec.hpp"
#include "hins/sim/truth/euler_motion.hpp"

namespace hins::sim::truth {

struct PlannedSegment {
  std::string name;
  std::int64_t first_cycle = 0, end_cycle = 0;  // [first_cycle, end_cycle)
  double t0_s = 0;
  EulerKinematics at_start;                     // accel_radps2 is constant over the segment
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();
  bool hold_height = false;

  EulerKinematics euler_at(double t_s) const;
  // dv_n/dt = C_nb a_b + a_n for the attitude C_nb (the down component removed when holding height).
  Eigen::Vector3d accel_n_mps2(const Eigen::Matrix3d& c_nb) const;
  bool accelerates() const { return !accel_body_mps2.isZero(0.0) || !accel_ned_mps2.isZero(0.0); }
};

class MotionPlan {
 public:
  explicit MotionPlan(const TrajectorySpec& spec);  // spec must be validated

  double time_of_step(std::int64_t step) const {
    return static_cast<double>(step) * cycle_s_ / static_cast<double>(steps_per_cycle_);
  }
  int steps_per_cycle() const { return steps_per_cycle_; }
  std::int64_t total_cycles() const { return total_cycles_; }
  const std::vector<PlannedSegment>& segments() const { return segments_; }

 private:
  double cycle_s_;
  int steps_per_cycle_;
  std::int64_t total_cycles_;
  std::vector<PlannedSegment> segments_;
};

}  // namespace hins::sim::truth
