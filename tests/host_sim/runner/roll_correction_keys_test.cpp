// The [roll_correction] scenario keys (docs/scenarios.md) reach the firmware's RollCorrectionConfig
// in radians, unknown keys and names are refused as every other key is, and a run logs the
// roll block: roll_corrections.csv (docs/file-formats.md) and summary.json roll.* agree.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "hins/sim/commands.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace fs = std::filesystem;
using hins::roll::RollCorrectionMethod;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string load_error(const std::string& scenario, const std::vector<std::string>& sets) {
  return hins::test::input_error([&] { hins::sim::load_scenario(scenario, sets); });
}

TEST(RollCorrectionKeys, SeedUsesRefinedAndTheStandardInsHasNone) {
  EXPECT_EQ(hins::sim::load_scenario("seed", {}).firmware.roll.method, RollCorrectionMethod::refined);
  EXPECT_EQ(hins::sim::load_scenario("seed-standard", {}).firmware.roll.method, RollCorrectionMethod::off);
  EXPECT_EQ(hins::sim::load_scenario("seed", {"roll_correction.method=seed"}).firmware.roll.method,
            RollCorrectionMethod::seed);
}

TEST(RollCorrectionKeys, TunablesArriveInRadians) {
  const hins::sim::Scenario s = hins::sim::load_scenario(
      "seed", {"roll_correction.min_spin_rate_dps=90", "roll_correction.max_extremum_offset_deg=30",
               "roll_correction.source=imu", "roll_correction.axes=z", "roll_correction.group_delay_s=0.001",
               "roll_correction.max_half_window=40", "roll_correction.fuser.roll_noise_deg_rtsec=0.01",
               "roll_correction.fuser.scale_feedback=increment", "roll_correction.fuser.reacquire_after=3"});
  const hins::roll::RollCorrectionConfig& r = s.firmware.roll;
  EXPECT_NEAR(r.min_spin_rate_radps, 90 * kDeg, 1e-15);
  EXPECT_NEAR(r.max_extremum_offset_rad, 30 * kDeg, 1e-15);
  EXPECT_EQ(r.source, hins::roll::LateralSource::imu);
  EXPECT_EQ(r.axes, hins::roll::LateralAxes::z);
  EXPECT_DOUBLE_EQ(r.group_delay_s, 0.001);
  EXPECT_EQ(r.max_half_window, 40);
  EXPECT_NEAR(r.fuser.roll_noise_rad_rtsec, 0.01 * kDeg, 1e-15);
  EXPECT_EQ(r.fuser.scale_feedback, hins::roll::ScaleFeedback::increment);
  EXPECT_EQ(r.fuser.reacquire_after, 3);
  // Untouched tunables keep the library's defaults.
  EXPECT_DOUBLE_EQ(r.max_lift_mismatch, hins::roll::RollCorrectionConfig{}.max_lift_mismatch);
}

TEST(RollCorrectionKeys, UnknownMethodIsRefusedWithTheAllowedNames) {
  const std::string msg = load_error("seed", {"roll_correction.method=best"});
  EXPECT_NE(msg.find("roll_correction.method"), std::string::npos) << msg;
  EXPECT_NE(msg.find("refined"), std::string::npos) << msg;
}

TEST(RollCorrectionKeys, UnknownKeyIsRefused) {
  const std::string msg = load_error("seed", {"roll_correction.hysteresis=1"});
  EXPECT_NE(msg.find("roll_correction.hysteresis"), std::string::npos) << msg;
}

TEST(RollCorrectionKeys, InconsistentTunablesNameTheBlocksField) {
  const std::string msg = load_error("seed", {"roll_correction.min_modulation_mps2=0.5"});
  EXPECT_NE(msg.find("roll_correction.min_modulation_mps2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("hysteresis"), std::string::npos) << msg;
}

struct CsvRows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

CsvRows read_rows(const fs::path& p) {
  CsvRows c;
  std::ifstream in(p);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

nlohmann::json run_seed(const std::string& name, std::vector<std::string> sets, const fs::path& out) {
  fs::remove_all(out);
  sets.push_back("scenario.duration_s=40");
  hins::sim::RunArgs a{name, out.string(), sets, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(RollCorrectionLog, CsvRowsAndSummaryCountsAgree) {
  const fs::path out = hins::test::scratch_dir("hins_roll_log_seed");
  const nlohmann::json s = run_seed("seed", {}, out);
  const CsvRows c = read_rows(out / "roll_corrections.csv");
  const std::vector<std::string> columns{"t_extremum", "t_applied", "channel", "kind", "roll_before_deg",
                                         "roll_after_deg", "innovation_deg", "accepted", "reason", "std_deg",
                                         "amplitude_mps2"};
  EXPECT_EQ(c.header, columns);
  int accepted = 0, rejected = 0;
  for (const auto& r : c.rows) {
    ASSERT_EQ(r.size(), columns.size());
    EXPECT_LE(std::stod(r[0]), std::stod(r[1]));  // dated at the extremum, applied later
    EXPECT_TRUE(r[2] == "y" || r[2] == "z") << r[2];
    EXPECT_TRUE(r[3] == "min" || r[3] == "max") << r[3];
    (r[7] == "1" ? accepted : rejected) += 1;
    EXPECT_EQ(r[7] == "1", r[8] == "none") << r[8];
  }
  EXPECT_EQ(s["roll"]["method"], "refined");
  EXPECT_EQ(s["roll"]["corrections"].get<int>(), accepted);
  EXPECT_EQ(s["roll"]["rejected"].get<int>(), rejected);
  // Two axes, a min and a max each per revolution at ~360 deg/s from ~13 s: about 100 by 40 s.
  EXPECT_GT(accepted, 80);
  std::cout << "seed, 40 s: " << accepted << " corrections, " << rejected << " rejected\n";
}

TEST(RollCorrectionLog, StandardInsLogsNoCorrections) {
  const fs::path out = hins::test::scratch_dir("hins_roll_log_standard");
  const nlohmann::json s = run_seed("seed-standard", {}, out);
  EXPECT_EQ(s["roll"]["method"], "off");
  EXPECT_EQ(s["roll"]["corrections"], 0);
  EXPECT_EQ(s["roll"]["rejected"], 0);
  EXPECT_TRUE(read_rows(out / "roll_corrections.csv").rows.empty());
}

}  // namespace
