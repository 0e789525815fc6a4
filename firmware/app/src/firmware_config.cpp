#include "hins/app/firmware_config.hpp"

#include <cmath>

namespace hins::app {

ConfigCheck check_config(const FirmwareConfig& cfg) {
  constexpr double kPi = 3.14159265358979323846;
  if (cfg.cycle_us != 10000) return {false, "cycle_us", "10000 (the 100 Hz base rate)"};
  const AlignmentConfig& a = cfg.alignment;
  if (!(a.duration_s >= 0.1 && a.duration_s <= 600.0))
    return {false, "alignment.duration_s", "[0.1, 600] s"};
  if (!(std::fabs(a.lat_rad) <= kPi / 2)) return {false, "alignment.lat", "[-90, 90] deg"};
  if (!(std::fabs(a.lon_rad) <= kPi)) return {false, "alignment.lon", "[-180, 180] deg"};
  if (!(a.h_m >= -1000.0 && a.h_m <= 100000.0)) return {false, "alignment.h_m", "[-1000, 100000] m"};
  if (!(std::fabs(a.yaw_rad) <= 2 * kPi)) return {false, "alignment.yaw", "[-360, 360] deg"};
  if (cfg.corrected.enabled) {
    const fusion::FusionConfigCheck f = fusion::check_fusion_config(cfg.corrected.filter);
    if (!f.ok) return {false, f.field, f.allowed};
  }
  if (cfg.altitude_aiding.enabled) {
    const nav::AltitudeAidingCheck h = nav::check_config(cfg.altitude_aiding);
    if (!h.ok) return {false, h.field, h.allowed};
  }
  const modes::FlightModeConfig& m = cfg.modes;
  if (!(m.launch_accel_x_mps2 > 0.0 && m.launch_accel_x_mps2 <= 10000.0))
    return {false, "modes.launch_accel_x_mps2", "(0, 10000] m/s^2"};
  if (!(m.launch_persistence_s >= 0.0 && m.launch_persistence_s <= 10.0))
    return {false, "modes.launch_persistence_s", "[0, 10] s"};
  if (!(m.gnss_lost_after_s > 0.0 && m.gnss_lost_after_s <= 600.0)) return {false, "modes.gnss_lost_after_s", "(0, 600] s"};
  if (!(m.imu_lost_after_s >= 0.01 && m.imu_lost_after_s <= 10.0)) return {false, "modes.imu_lost_after_s", "[0.01, 10] s"};
  if (!(m.bit_timeout_s > 0.0 && m.bit_timeout_s <= 600.0)) return {false, "modes.bit_timeout_s", "(0, 600] s"};
  // The roll block names its own field (without the "roll." prefix: no strings are built here).
  const roll::RollConfigCheck r = roll::check_config(cfg.roll);
  if (!r.ok) return {false, r.field, r.allowed};
  return {};
}

}  // namespace hins::app
