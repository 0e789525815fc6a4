#pragma once
// Everything the firmware is configured with. Plain data: the host simulator fills it from a
// scenario file, a board fills it from its configuration store; the firmware checks it once at
// init (check_config) and never again.
#include <cstdint>

#include "hins/abins/hybrid_rate_switch.hpp"
#include "hins/fusion/fusion_config.hpp"
#include "hins/modes/flight_mode.hpp"
#include "hins/nav/altitude_aiding_loop.hpp"
#include "hins/roll/roll_correction_config.hpp"

namespace hins::app {

struct AlignmentConfig {
  // Static alignment at rest: levelling from the accelerometers until duration_s after power-up
  // (or after the last start_alignment/reset ground command),
  // heading and position from configuration (no gyrocompassing: a spinning vehicle's gyros are
  // not good enough for it, and launch rails fix the heading anyway).
  double duration_s = 10.0;
  double lat_rad = 0, lon_rad = 0, h_m = 0;
  double yaw_rad = 0;
};

// The corrected channel (INS + GNSS, docs/fusion.md). It starts from the levelling at rest, so
// its initial velocity is known to the launcher's vibration, not to a receiver's 0.1 m/s: a
// first fix must not pull the velocity that the autonomous channel inherits at launch.
struct CorrectedChannelConfig {
  bool enabled = true;  // false: no corrected channel (nav_corrected.csv stays empty)
  fusion::FusionConfig filter = [] {
    fusion::FusionConfig f;
    f.init_vel_std_mps = 0.01;
    return f;
  }();
};

struct FirmwareConfig {
  std::uint32_t cycle_us = 10000;  // the 100 Hz base rate; only 10000 is supported
  AlignmentConfig alignment;
  // The autonomous channel's roll-axis rate: x-gyro below abins.switch_dps, the nine-accelerometer
  // block above it (docs/abins.md). enabled = false: the standard configuration, gyros only.
  abins::AbinsConfig abins;
  CorrectedChannelConfig corrected;
  // The autonomous channel's vertical, aided by the altimeter (never by GNSS, never by truth).
  nav::AltitudeAidingConfig altitude_aiding;
  modes::FlightModeConfig modes;
  // Roll correction of the autonomous channel from the lateral accelerometers' extrema
  // (docs/roll-correction.md). Off unless configured: the standard INS has none.
  roll::RollCorrectionConfig roll = roll_correction_off();
  // The built-in test fails (bit_calibration) unless a module calibration was accepted; false: a
  // missing or rejected calibration flies the nominal values, with calibration_rejected in
  // telemetry when one was given.
  bool require_calibration = false;

  static roll::RollCorrectionConfig roll_correction_off() {
    roll::RollCorrectionConfig c;
    c.method = roll::RollCorrectionMethod::off;
    return c;
  }
};

struct ConfigCheck {
  bool ok = true;
  const char* field = "";    // the offending field when !ok
  const char* allowed = "";  // what would have been accepted
};

ConfigCheck check_config(const FirmwareConfig& cfg);

}  // namespace hins::app
