#include "hins/sim/alignment_survey.hpp"

#include <numbers>

#include "hins/fusion/ned_offset.hpp"
#include "hins/sim/sensor_rng.hpp"

namespace hins::sim {

AlignmentSurveyError draw_alignment_survey_error(const AlignmentSurveySettings& s, std::uint64_t seed) {
  AlignmentSurveyError e;
  if (s.pos_std_m == 0 && s.yaw_std_deg == 0) return e;
  Rng rng = substream(seed, SensorStream::kAlignmentSurvey);
  for (int k = 0; k < 3; ++k) e.pos_ned_m(k) = s.pos_std_m * rng.normal();
  e.yaw_deg = s.yaw_std_deg * rng.normal();
  return e;
}

app::FirmwareConfig surveyed_firmware_config(const app::FirmwareConfig& fw, const AlignmentSurveyError& e) {
  app::FirmwareConfig out = fw;
  nav::NavState p;
  p.lat_rad = fw.alignment.lat_rad;
  p.lon_rad = fw.alignment.lon_rad;
  p.h_m = fw.alignment.h_m;
  fusion::displace(p, e.pos_ned_m);
  out.alignment.lat_rad = p.lat_rad;
  out.alignment.lon_rad = p.lon_rad;
  out.alignment.h_m = p.h_m;
  out.alignment.yaw_rad = fw.alignment.yaw_rad + e.yaw_deg * std::numbers::pi / 180.0;
  return out;
}

}  // namespace hins::sim
