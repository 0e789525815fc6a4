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
  // The roll block names its own field (without the "roll." prefix: no strings are built here).
  const roll::RollConfigCheck r = roll::check_config(cfg.roll);
  if (!r.ok) return {false, r.field, r.allowed};
  return {};
}

}  // namespace hins::app
