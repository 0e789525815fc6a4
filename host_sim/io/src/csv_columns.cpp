#include "hins/sim/csv.hpp"

namespace hins::sim::columns {

namespace {

std::vector<std::string> numbered(const char* prefix, int count) {
  std::vector<std::string> out;
  for (int i = 1; i <= count; ++i) out.push_back(prefix + std::to_string(i));
  return out;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const std::vector<std::string>& sensors() {
  static const auto c =
      concat({"t", "gyro_x", "gyro_y", "gyro_z", "acc_x", "acc_y", "acc_z"}, numbered("a", 9));
  return c;
}

const std::vector<std::string>& sensors_chip_axes() {
  static const auto c = numbered("b", 18);
  return c;
}

const std::vector<std::string>& sensors_health() {
  static const std::vector<std::string> c{"health", "saturated"};
  return c;
}

const std::vector<std::string>& sensors_optional() {
  static const auto c = concat(sensors_chip_axes(), sensors_health());
  return c;
}

const std::vector<std::string>& gnss() {
  static const std::vector<std::string> c{"t",      "lat_deg", "lon_deg",  "h_m",        "vn_mps",
                                          "ve_mps", "vd_mps",  "pos_std_m", "vel_std_mps"};
  return c;
}

const std::vector<std::string>& gnss_optional() {
  // t_rx: arrival at the firmware; lat_rad, lon_rad: the firmware's own values, so that a
  // replay fuses exactly the fix the run fused (degrees do not convert back to the same bits).
  static const std::vector<std::string> c{"t_rx", "lat_rad", "lon_rad"};
  return c;
}

const std::vector<std::string>& alt() {
  static const std::vector<std::string> c{"t", "h_m", "std_m"};
  return c;
}

const std::vector<std::string>& truth() {
  static const std::vector<std::string> c{"t",      "lat_deg", "lon_deg",  "h_m",       "vn_mps",
                                          "ve_mps", "vd_mps",  "roll_deg", "pitch_deg", "yaw_deg"};
  return c;
}

const std::vector<std::string>& nav() {
  // mode: the channel's attitude source (or align); flight_mode: the firmware's (modes/flight_mode.hpp).
  static const auto c = concat(truth(), {"mode", "flight_mode"});
  return c;
}

}  // namespace hins::sim::columns
