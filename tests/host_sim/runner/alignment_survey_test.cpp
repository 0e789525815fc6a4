// The launcher survey's errors (alignment_survey.hpp, docs/scenarios.md firmware.alignment.survey_*):
// drawn per seed with the configured spread, zero by default, applied to the firmware's
// configured position in NED metres and heading in degrees, and reported in summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "hins/fusion/ned_offset.hpp"
#include "hins/sim/alignment_survey.hpp"
#include "hins/sim/commands.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;
using hins::sim::AlignmentSurveyError;
using hins::sim::AlignmentSurveySettings;
using hins::sim::draw_alignment_survey_error;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(AlignmentSurvey, WithoutSurveyKeysTheConfigurationIsTheTrueStart) {
  const hins::sim::Scenario s = hins::sim::load_scenario("seed", {});
  EXPECT_EQ(s.alignment_survey.pos_std_m, 0.0);
  EXPECT_EQ(s.alignment_survey.yaw_std_deg, 0.0);
  const AlignmentSurveyError e = draw_alignment_survey_error(s.alignment_survey, 7);
  EXPECT_EQ(e.pos_ned_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(e.yaw_deg, 0.0);
  const hins::app::FirmwareConfig fw = hins::sim::surveyed_firmware_config(s.firmware, e);
  EXPECT_EQ(fw.alignment.lat_rad, s.firmware.alignment.lat_rad);
  EXPECT_EQ(fw.alignment.lon_rad, s.firmware.alignment.lon_rad);
  EXPECT_EQ(fw.alignment.h_m, s.firmware.alignment.h_m);
  EXPECT_EQ(fw.alignment.yaw_rad, s.firmware.alignment.yaw_rad);
}

TEST(AlignmentSurvey, TheMonteCarloScenarioDrawsWithTheFiltersPrior) {
  const hins::sim::Scenario s = hins::sim::load_scenario("aircraft-2h", {});
  EXPECT_EQ(s.alignment_survey.pos_std_m, s.firmware.corrected.filter.init_pos_std_m);
  EXPECT_NEAR(s.alignment_survey.yaw_std_deg * kDeg, s.firmware.corrected.filter.init_yaw_std_rad, 1e-15);
}

TEST(AlignmentSurvey, EachSeedDrawsItsOwnErrorsWithTheConfiguredSpread) {
  const AlignmentSurveySettings set{5.0, 1.0};
  EXPECT_EQ(draw_alignment_survey_error(set, 3).pos_ned_m, draw_alignment_survey_error(set, 3).pos_ned_m);
  EXPECT_NE(draw_alignment_survey_error(set, 3).pos_ned_m, draw_alignment_survey_error(set, 4).pos_ned_m);
  constexpr int kSeeds = 4000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum_sq = Eigen::Vector3d::Zero();
  double yaw_sum = 0, yaw_sq = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const AlignmentSurveyError e = draw_alignment_survey_error(set, static_cast<std::uint64_t>(seed));
    sum += e.pos_ned_m;
    sum_sq += e.pos_ned_m.cwiseAbs2();
    yaw_sum += e.yaw_deg;
    yaw_sq += e.yaw_deg * e.yaw_deg;
  }
  // 4000 draws: the mean's standard error is std/63, the variance's 2.2 % of it.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum(k) / kSeeds, 0.0, 4 * 5.0 / std::sqrt(kSeeds)) << "axis " << k;
    EXPECT_NEAR(sum_sq(k) / kSeeds, 25.0, 25.0 * 0.09) << "axis " << k;
  }
  EXPECT_NEAR(yaw_sum / kSeeds, 0.0, 4 * 1.0 / std::sqrt(kSeeds));
  EXPECT_NEAR(yaw_sq / kSeeds, 1.0, 0.09);
}

TEST(AlignmentSurvey, TheErrorMovesTheConfiguredPositionByItsNedMetres) {
  const hins::sim::Scenario s = hins::sim::load_scenario("aircraft-2h", {});
  AlignmentSurveyError e;
  e.pos_ned_m = {3.0, -4.0, 2.0};
  e.yaw_deg = 0.5;
  const hins::app::FirmwareConfig fw = hins::sim::surveyed_firmware_config(s.firmware, e);
  const hins::app::AlignmentConfig& a = s.firmware.alignment;
  const Eigen::Vector3d moved =
      hins::fusion::ned_offset_m(fw.alignment.lat_rad, fw.alignment.lon_rad, fw.alignment.h_m, a.lat_rad, a.lon_rad,
                                 a.h_m);
  EXPECT_NEAR((moved - e.pos_ned_m).norm(), 0.0, 1e-6);
  EXPECT_NEAR(fw.alignment.h_m, a.h_m - 2.0, 1e-12);  // down is minus height
  EXPECT_NEAR(fw.alignment.yaw_rad - a.yaw_rad, 0.5 * kDeg, 1e-15);
}

TEST(AlignmentSurvey, ARunReportsItsDrawAndFliesFromTheSurveyedPosition) {
  const fs::path out = hins::test::scratch_dir("hins_alignment_survey");
  fs::remove_all(out);
  hins::sim::RunArgs a{"seed", out.string(),
                       {"scenario.duration_s=12", "firmware.alignment.survey_pos_std_m=5",
                        "firmware.alignment.survey_yaw_std_deg=1"},
                       std::uint64_t{11}, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const AlignmentSurveyError e = draw_alignment_survey_error({5.0, 1.0}, 11);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(j["alignment_survey"]["pos_error_ned_m"][k].get<double>(), e.pos_ned_m(k));
  EXPECT_EQ(j["alignment_survey"]["yaw_error_deg"].get<double>(), e.yaw_deg);
  // Before the first fix the corrected channel stands where it was told: its error is the draw.
  EXPECT_NEAR(j["channels"]["corrected"]["pos_err_max_m"].get<double>(), e.pos_ned_m.norm(), 0.5);
}

}  // namespace
