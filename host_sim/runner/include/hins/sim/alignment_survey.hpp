#pragma once
// The launcher's survey: a board is configured with where it stands and which way it points
// (firmware.alignment), known only as well as they were surveyed. The corrected channel's
// filter starts with that uncertainty (fusion.init_pos_std_m, init_yaw_std_deg); a Monte-Carlo
// that configures the true start instead gives the filter a prior it never meets, and its NEES
// sits low until the fixes have replaced the prior (docs/fusion.md, "What the position criteria
// can show"). With firmware.alignment.survey_pos_std_m / survey_yaw_std_deg each run draws the
// configuration's errors from its seed.
#include <cstdint>

#include <Eigen/Core>

#include "hins/app/firmware_config.hpp"
#include "hins/sim/scenario.hpp"

namespace hins::sim {

// One run's survey errors: configured minus true.
struct AlignmentSurveyError {
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  double yaw_deg = 0;
};

// N(0, std^2) per NED axis and for the heading, from the seed's own stream; all zero when the
// stds are (the stream is then not drawn from, and the configuration stays bit-exact).
AlignmentSurveyError draw_alignment_survey_error(const AlignmentSurveySettings& s, std::uint64_t seed);

// The firmware's configuration as this run's board is configured: the scenario's, with the
// alignment's position moved and its heading turned by the survey errors.
app::FirmwareConfig surveyed_firmware_config(const app::FirmwareConfig& fw, const AlignmentSurveyError& e);

}  // namespace hins::sim
