#pragma once
// What the truth generator is asked to fly: a start state and a list of motion segments.
// Within a segment the Euler angles are quadratic in time and the Earth-relative acceleration
// is fixed in body axes plus fixed in NED: dv_n/dt = C_nb a_b + a_n. A thrust along the spin axis
// is roll-invariant in body axes; a sustained lateral manoeuvre on a spinning body (a turn, the
// lift tilted) is only expressible in NED, where it does not rotate with the spin.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hins::sim {

struct TrajectoryStart {
  double lat_deg = 0, lon_deg = 0, h_m = 0;
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rate_dps = Eigen::Vector3d::Zero();  // roll, pitch, yaw rates
};

struct MotionSegment {
  std::string name = {};
  double duration_s = 0;                                       // a positive multiple of cycle_s
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();   // a_b: dv_n/dt = C_nb a_b + a_n
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();    // a_n, constant over the segment
  Eigen::Vector3d euler_accel_dps2 = Eigen::Vector3d::Zero();  // constant over the segment
  std::optional<Eigen::Vector3d> euler_rate_dps = std::nullopt;  // rates set at the segment start
  // v_down := 0 and a_down := 0: the height stays constant, following the ellipsoid. The
  // incoming v_down must already be ~0 (a velocity jump has no finite specific force). The down
  // part of C_nb a_b is dropped; a non-zero down part of accel_ned_mps2 is refused (it would
  // never act).
  bool hold_height = false;
};

struct TrajectorySpec {
  TrajectoryStart start;
  std::vector<MotionSegment> segments;
  double duration_s = 0;  // total; the last segment reached is cut there
  double cycle_s = 0.01;  // one TruthInterval per cycle
  // Integration grid (RK4) per cycle and the 3-point Gauss-Legendre sub-intervals of the
  // interval averages (the reference's 1 kHz grid and 20 x 3 nodes).
  int steps_per_cycle = 10;
  int average_subintervals = 20;
};

// Throws std::invalid_argument naming the offending field. Segment and total durations must be
// positive multiples of cycle_s, so that every jump in a derivative falls on a cycle boundary.
void validate(const TrajectorySpec& spec);

// duration_s / cycle_s as an exact count; throws std::invalid_argument if it is not a positive integer.
std::int64_t cycle_count(double duration_s, double cycle_s, const std::string& what);

}  // namespace hins::sim
