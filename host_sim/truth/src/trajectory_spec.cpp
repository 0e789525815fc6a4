#include "hins/sim/trajectory_spec.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hins::sim {
namespace {

[[noreturn]] void reject(const std::string& what, const std::string& why) {
  throw std::invalid_argument("TrajectorySpec: " + what + " " + why);
}

std::string str(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) reject(what, "is not finite (" + str(v) + ")");
}

void require_finite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) reject(what, "has a non-finite component");
}

std::string segment_name(const TrajectorySpec& spec, std::size_t i) {
  return "segments[" + std::to_string(i) + "] ('" + spec.segments[i].name + "')";
}

}  // namespace

std::int64_t cycle_count(double duration_s, double cycle_s, const std::string& what) {
  require_finite(duration_s, what);
  const double n = duration_s / cycle_s;
  const double rounded = std::round(n);
  if (!(duration_s > 0) || rounded < 1 || rounded > 1e15 || std::abs(n - rounded) > 1e-9 * rounded)
    reject(what, "= " + str(duration_s) + " s is not a positive multiple of cycle_s = " + str(cycle_s) + " s");
  return static_cast<std::int64_t>(rounded);
}

void validate(const TrajectorySpec& spec) {
  require_finite(spec.cycle_s, "cycle_s");
  if (!(spec.cycle_s > 0)) reject("cycle_s", "must be positive (" + str(spec.cycle_s) + ")");
  if (spec.steps_per_cycle < 1 || spec.steps_per_cycle > 1000)
    reject("steps_per_cycle", "must be in [1, 1000] (" + std::to_string(spec.steps_per_cycle) + ")");
  if (spec.average_subintervals < 1 || spec.average_subintervals > 1000)
    reject("average_subintervals", "must be in [1, 1000] (" + std::to_string(spec.average_subintervals) + ")");

  const TrajectoryStart& s = spec.start;
  for (auto [v, name] : {std::pair{s.lat_deg, "start.lat_deg"}, {s.lon_deg, "start.lon_deg"}, {s.h_m, "start.h_m"},
                         {s.roll_deg, "start.roll_deg"}, {s.pitch_deg, "start.pitch_deg"}, {s.yaw_deg, "start.yaw_deg"}})
    require_finite(v, name);
  require_finite(s.v_ned_mps, "start.v_ned_mps");
  require_finite(s.euler_rate_dps, "start.euler_rate_dps");
  // NED (and longitude) is undefined at the poles.
  if (!(std::abs(s.lat_deg) < 90)) reject("start.lat_deg", "must be inside (-90, 90) deg (" + str(s.lat_deg) + ")");
  if (s.h_m < -1e4 || s.h_m > 1e7) reject("start.h_m", "must be in [-1e4, 1e7] m (" + str(s.h_m) + ")");

  const std::int64_t total = cycle_count(spec.duration_s, spec.cycle_s, "duration_s");
  if (spec.segments.empty()) reject("segments", "is empty");
  std::int64_t covered = 0;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const MotionSegment& seg = spec.segments[i];
    const std::string name = segment_name(spec, i);
    covered += cycle_count(seg.duration_s, spec.cycle_s, name + ".duration_s");
    require_finite(seg.accel_body_mps2, name + ".accel_body_mps2");
    require_finite(seg.accel_ned_mps2, name + ".accel_ned_mps2");
    if (seg.hold_height && seg.accel_ned_mps2.z() != 0)
      reject(name + ".accel_ned_mps2", "has a down part (" + str(seg.accel_ned_mps2.z()) +
                                           " m/s^2) in a hold_height segment, which keeps a_down = 0");
    require_finite(seg.euler_accel_dps2, name + ".euler_accel_dps2");
    if (seg.euler_rate_dps) require_finite(*seg.euler_rate_dps, name + ".euler_rate_dps");
  }
  if (covered < total)
    reject("segments", "last " + str(static_cast<double>(covered) * spec.cycle_s) + " s, less than duration_s = " +
                           str(spec.duration_s) + " s");
  if (spec.segments.front().hold_height && s.v_ned_mps.z() != 0)
    reject(segment_name(spec, 0) + ".hold_height", "needs start.v_ned_mps down = 0 (" + str(s.v_ned_mps.z()) + ")");
}

}  // namespace hins::sim
