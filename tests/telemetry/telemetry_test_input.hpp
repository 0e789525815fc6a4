#pragma once
// A full TelemetryInput with values in every field, changing from cycle to cycle, for the
// telemetry tests.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "hins/telemetry/telemetry_input.hpp"

namespace hins::telemetry::testing {

inline constexpr double kRad = std::numbers::pi / 180.0;

inline TelemetryInput sample_input(std::uint32_t cycle) {
  TelemetryInput in;
  const double t = cycle * 0.01;
  in.cycle = cycle;
  in.tov_us = 1000000 + std::int64_t{cycle} * 10000;
  in.uptime_us = in.tov_us + 2500;
  in.selected_source = SolutionSource::corrected;
  in.flight_mode = FlightMode::flight;
  in.in_flight = true;
  in.roll_state = RollCorrectionState::locked;
  in.sample_ok = true;
  in.sample_health = 0x00000104u;
  in.missing_samples = 70000 + cycle;
  in.unhealthy_samples = 3;
  in.saturated_recent = (1u << 1) | (1u << 19);  // a2 and the IMU accelerometer x
  in.saturated_samples = 2;
  in.scheduler = {10000, 1234, 4321, 2, 5, 1030};
  in.identity = {1, 4, 27, 0xA1B2C3D4u, 0x00C0FFEEu};
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    ChannelTelemetry& ch = in.channels[c];
    ch.mode = c == 1 ? AttitudeMode::abins : AttitudeMode::gyro;
    ch.attitude_valid = true;
    ch.rates_valid = c != 2;
    ch.velocity_valid = true;
    ch.position_valid = c != 1;
    ch.lat_rad = (50.0 + 1e-5 * t + 1e-7 * c) * kRad;
    ch.lon_rad = (-36.2 - 2e-5 * t) * kRad;
    ch.h_m = 1000.0 + 3.3 * t - 0.5 * c;
    ch.v_ned_mps = {400.0 + 0.1 * t, -12.34, 0.56 + 0.01 * c};
    ch.euler_rad = {std::remainder(360.0 * t, 360.0) * kRad, 2.5 * kRad, -170.0 * kRad};
    ch.omega_ib_b_radps = {360.0 * kRad, -1.23 * kRad, 0.42 * kRad};
  }
  return in;
}

}  // namespace hins::telemetry::testing
