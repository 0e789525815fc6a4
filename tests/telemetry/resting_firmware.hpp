#pragma once
// The firmware on the ground for command tests: level and at rest, so only the alignment's
// timing (10 s from its start) decides when the autonomous channel navigates; a boost from
// launch_at_s on (if set) puts it in flight.
#include <cmath>
#include <cstdint>

#include "hins/app/firmware_config.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::telemetry::testing {

class RestSource final : public sensing::CycleSampleSource {
 public:
  bool read(std::int64_t t_us, sensing::CycleSample& s) override {
    s = sensing::CycleSample{};
    s.t_us = t_us;
    s.dt_us = 10000;
    s.acc_mps2 = {0.0, 0.0, -9.81};
    if (launch_at_s >= 0 && static_cast<double>(t_us) * 1e-6 > launch_at_s + 1e-9) s.acc_mps2.x() = 20.0;
    s.health = health;
    return true;
  }
  std::uint32_t health = 0;  // sensing::SampleHealth bits every sample carries
  double launch_at_s = -1;   // the boost along x starts here (launch detected 0.2 s later)
};

inline app::FirmwareConfig resting_config() {
  app::FirmwareConfig c;
  c.alignment.duration_s = 10.0;
  c.alignment.lat_rad = 50.0 * M_PI / 180.0;
  c.alignment.lon_rad = 36.2 * M_PI / 180.0;
  c.alignment.h_m = 1000.0;
  return c;
}

}  // namespace hins::telemetry::testing
