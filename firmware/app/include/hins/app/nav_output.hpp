#pragma once
// What the firmware publishes after every cycle: the flight recorder and telemetry read this,
// and so does the host simulator's logger.
#include <cstdint>

#include <Eigen/Core>

#include "hins/modes/flight_mode.hpp"
#include "hins/nav/nav_state.hpp"

namespace hins::app {

// Which source drives the channel's attitude, or that it is still aligning. The names are the
// `mode` column of the nav logs.
enum class ChannelMode : std::uint8_t { off, align, align_failed, gyro, abins };

constexpr const char* to_string(ChannelMode m) {
  switch (m) {
    case ChannelMode::off: return "off";
    case ChannelMode::align: return "align";
    case ChannelMode::align_failed: return "align_failed";
    case ChannelMode::gyro: return "gyro";
    case ChannelMode::abins: return "abins";
  }
  return "unknown";
}

// True while the channel integrates a navigation solution (not off, not aligning).
constexpr bool is_navigating(ChannelMode m) { return m == ChannelMode::gyro || m == ChannelMode::abins; }

struct ChannelOutput {
  ChannelMode mode = ChannelMode::off;  // off: this channel does not exist (yet) in this build
  nav::NavState state;
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw (ZYX) of state.q_nb
};

// Where the selected solution's position and velocity come from (its attitude is always the
// autonomous channel's: docs/navigation.md, "The selected solution").
enum class PositionSource : std::uint8_t { none, corrected, autonomous };

constexpr const char* to_string(PositionSource s) {
  switch (s) {
    case PositionSource::none: return "none";
    case PositionSource::corrected: return "corrected";
    case PositionSource::autonomous: return "autonomous";
  }
  return "unknown";
}

struct NavOutput {
  std::int64_t t_us = 0;     // time of validity: end of the cycle's sensor interval
  bool sample_ok = false;    // the cycle had a sensor sample
  std::uint32_t sample_health = 0;
  modes::FlightMode flight_mode = modes::FlightMode::bit;
  std::int64_t launch_t_us = -1;  // the detected launch = the autonomous channel's hand-over; -1 before
  bool gnss_valid = false;        // the corrected channel used a fix within modes.gnss_lost_after_s
  bool altitude_aided = false;    // the autonomous channel's altitude loop has a recent sample
  ChannelOutput corrected;   // INS + GNSS (SEED-METHOD.md chapter 4), no extremum roll correction
  ChannelOutput autonomous;  // inertial from the hand-over, altitude-aided, ABINS
  ChannelOutput selected;    // what a user should steer by (see docs/navigation.md)
  PositionSource selected_position = PositionSource::none;
};

}  // namespace hins::app
