#pragma once
// What telemetry reports in one 100 Hz cycle, as plain data: the application fills it from its
// NavOutput, scheduler statistics and identity, and the encoders read nothing else. Units are
// the code's (SI, radians); degrees appear only in the frames, at the edge.
#include <array>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace hins::telemetry {

// The solutions telemetry carries: `selected` is what an autopilot steers by, the other two
// are the channels it is selected from.
enum class Channel : std::uint8_t { selected, autonomous, corrected };
inline constexpr std::size_t kChannelCount = 3;

// What drives a channel's attitude (the hybrid switch), or that it is still aligning.
enum class AttitudeMode : std::uint8_t { off, align, gyro, abins };
enum class SolutionSource : std::uint8_t { none, autonomous, corrected };
enum class FlightMode : std::uint8_t { built_in_test, alignment, ready, launch, flight, flight_gnss_lost, fault };
enum class RollCorrectionState : std::uint8_t { inactive, acquiring, locked, lost };

constexpr const char* to_string(AttitudeMode m) {
  switch (m) {
    case AttitudeMode::off: return "off";
    case AttitudeMode::align: return "align";
    case AttitudeMode::gyro: return "gyro";
    case AttitudeMode::abins: return "abins";
  }
  return "unknown";
}
constexpr const char* to_string(SolutionSource s) {
  switch (s) {
    case SolutionSource::none: return "none";
    case SolutionSource::autonomous: return "autonomous";
    case SolutionSource::corrected: return "corrected";
  }
  return "unknown";
}
constexpr const char* to_string(FlightMode m) {
  switch (m) {
    case FlightMode::built_in_test: return "built_in_test";
    case FlightMode::alignment: return "alignment";
    case FlightMode::ready: return "ready";
    case FlightMode::launch: return "launch";
    case FlightMode::flight: return "flight";
    case FlightMode::flight_gnss_lost: return "flight_gnss_lost";
    case FlightMode::fault: return "fault";
  }
  return "unknown";
}
constexpr const char* to_string(RollCorrectionState s) {
  switch (s) {
    case RollCorrectionState::inactive: return "inactive";
    case RollCorrectionState::acquiring: return "acquiring";
    case RollCorrectionState::locked: return "locked";
    case RollCorrectionState::lost: return "lost";
  }
  return "unknown";
}

struct ChannelTelemetry {
  AttitudeMode mode = AttitudeMode::off;
  bool attitude_valid = false;
  bool rates_valid = false;
  bool velocity_valid = false;
  bool position_valid = false;
  double lat_rad = 0, lon_rad = 0, h_m = 0;
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();         // roll, pitch, yaw (ZYX), body FRD wrt NED
  Eigen::Vector3d omega_ib_b_radps = Eigen::Vector3d::Zero();  // body rates p, q, r
};

struct SchedulerLoad {
  std::uint32_t cycle_us = 10000;  // the period the load is a fraction of
  std::uint32_t last_cycle_us = 0;
  std::uint32_t max_cycle_us = 0;
  std::uint32_t cycle_overruns = 0;
  std::uint32_t task_overruns = 0;  // summed over the tasks
  std::uint64_t missed_ticks = 0;
};

struct FirmwareIdentity {
  std::uint8_t version_major = 0, version_minor = 0, version_patch = 0;
  std::uint32_t config_checksum = 0;  // the frame carries the low 24 bits
  std::uint32_t calib_checksum = 0;
};

struct TelemetryInput {
  std::uint32_t cycle = 0;   // index of the 100 Hz cycle; its low 4 bits tag the cycle's frames
  std::int64_t tov_us = 0;   // time of validity of every solution in this input
  std::int64_t uptime_us = 0;
  std::array<ChannelTelemetry, kChannelCount> channels{};  // indexed by Channel
  SolutionSource selected_source = SolutionSource::none;
  FlightMode flight_mode = FlightMode::built_in_test;
  bool in_flight = false;
  RollCorrectionState roll_state = RollCorrectionState::inactive;
  bool sample_ok = false;
  std::uint32_t sample_health = 0;  // the cycle's sample health bits
  std::uint32_t missing_samples = 0;
  std::uint32_t unhealthy_samples = 0;
  std::uint32_t saturated_recent = 0;   // sensing::saturated_channels OR-ed over the last 10 cycles
  std::uint32_t saturated_samples = 0;  // cycles whose sample had a saturated channel
  bool calibration_rejected = false;    // a calibration was given but failed its check: nominal values fly
  SchedulerLoad scheduler;
  FirmwareIdentity identity;

  ChannelTelemetry& channel(Channel c) { return channels[static_cast<std::size_t>(c)]; }
  const ChannelTelemetry& channel(Channel c) const { return channels[static_cast<std::size_t>(c)]; }
};

}  // namespace hins::telemetry
