#pragma once
// The app's tests on a level launcher (specific force straight up, at rest), with what a test
// adds from a time on: a knock and a boost along body x, a spin about it, health and saturation
// words on every sample. Times are compared with each sample's midpoint, so a start on the 10 ms grid takes
// effect with the sample that begins there.
#include <cmath>
#include <cstdint>

#include "hins/app/firmware_config.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::test {

class LauncherSampleSource final : public sensing::CycleSampleSource {
 public:
  double knock_from_s = -1, knock_s = 0.05, knock_mps2 = 100.0;  // negative: none
  double boost_from_s = -1, boost_mps2 = 20.0;  // launch detected 0.2 s later with the default modes
  double spin_from_s = -1, spin_radps = 2 * M_PI;
  std::uint32_t health = 0;     // sensing::SampleHealth bits
  std::uint32_t saturated = 0;  // CycleSample::saturated bits

  bool read(std::int64_t t_us, sensing::CycleSample& s) override {
    s = sensing::CycleSample{};
    s.t_us = t_us;
    s.dt_us = 10000;
    const double t_mid_s = static_cast<double>(t_us) * 1e-6 - 0.005;
    s.acc_mps2 = {0.0, 0.0, -9.81};
    if (knock_from_s >= 0 && t_mid_s > knock_from_s && t_mid_s < knock_from_s + knock_s) s.acc_mps2.x() = knock_mps2;
    if (boost_from_s >= 0 && t_mid_s > boost_from_s) s.acc_mps2.x() = boost_mps2;
    if (spin_from_s >= 0 && t_mid_s > spin_from_s) s.gyro_radps.x() = spin_radps;
    s.health = health;
    s.saturated = saturated;
    return true;
  }
};

inline constexpr double kLauncherLatRad = 50.0 * M_PI / 180.0, kLauncherLonRad = 36.2 * M_PI / 180.0,
                        kLauncherHeightM = 1000.0;

// The launcher's site, and a 10 s alignment.
inline app::FirmwareConfig launcher_config() {
  app::FirmwareConfig c;
  c.alignment.duration_s = 10.0;
  c.alignment.lat_rad = kLauncherLatRad;
  c.alignment.lon_rad = kLauncherLonRad;
  c.alignment.h_m = kLauncherHeightM;
  return c;
}

}  // namespace hins::test
