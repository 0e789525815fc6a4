// Both channels of the seed (SEED-METHOD.md chapter 4) through `hins-sim run`: the corrected
// channel fuses GNSS, the autonomous one takes over at the launch and never sees a fix again,
// nav_selected follows the seed's rule through a GNSS outage, and the flight modes are in the
// logs and summary.json (docs/navigation.md, "Channels").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "hins/sim/commands.hpp"
#include "hins/sim/csv.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;
using hins::sim::CsvTable;

namespace {

struct SeedRun {
  fs::path dir;
  nlohmann::json summary;
  CsvTable corrected, autonomous, selected;
};

// 60 s of `seed` with the receiver silent from 30 to 40 s.
const SeedRun& seed_with_outage() {
  static const SeedRun run = [] {
    SeedRun r;
    r.dir = hins::test::scratch_dir("hins_two_channels_seed");
    fs::remove_all(r.dir);
    const fs::path scenario = hins::test::scratch_dir("hins_two_channels_seed.toml");
    fs::copy_file(fs::path(HINS_SOURCE_DIR) / "host_sim/scenarios/seed.toml", scenario,
                  fs::copy_options::overwrite_existing);
    std::ofstream(scenario, std::ios::app) << "\n[[sensors.gnss.outage]]\nt_begin_s = 30.0\nt_end_s = 40.0\n";
    hins::sim::RunArgs a{scenario.string(), r.dir.string(), {"scenario.duration_s=60"}, std::nullopt, false};
    EXPECT_EQ(hins::sim::command_run(a), 0);
    std::ifstream in(r.dir / "summary.json");
    r.summary = nlohmann::json::parse(in);
    r.corrected = hins::sim::read_csv(r.dir / "nav_corrected.csv", hins::sim::columns::nav(), {}, 2);
    r.autonomous = hins::sim::read_csv(r.dir / "nav_autonomous.csv", hins::sim::columns::nav(), {}, 2);
    r.selected = hins::sim::read_csv(r.dir / "nav_selected.csv", hins::sim::columns::nav(), {}, 2);
    return r;
  }();
  return run;
}

constexpr std::size_t kT = 0, kLat = 1, kRoll = 7;

TEST(TwoChannelsSeed, BothChannelsAreInTheLogsAndTheSummary) {
  const SeedRun& r = seed_with_outage();
  ASSERT_EQ(r.corrected.rows.size(), r.autonomous.rows.size());
  ASSERT_EQ(r.selected.rows.size(), 6000u);
  const nlohmann::json& c = r.summary["channels"];
  EXPECT_LT(c["corrected"]["pos_err_final_m"].get<double>(), 5.0);
  EXPECT_LT(c["autonomous"]["pos_err_final_m"].get<double>(), 200.0);  // the target
  // Regression bound: 3.054 m measured (seed 1, 60 s with the 10 s outage, 3dfe323).
  EXPECT_LT(c["autonomous"]["pos_err_final_m"].get<double>(), 10.0);
  // Fixes valid at 10, 11, ... 59 s but for the ten of the outage.
  EXPECT_EQ(r.summary["fusion"]["position"]["accepted"].get<int>(), 40);
  EXPECT_EQ(r.summary["fusion"]["position"]["rejected"].get<int>(), 0);
  EXPECT_TRUE(r.summary["fusion"]["covariance_spd"].get<bool>());
  EXPECT_GT(r.summary["altitude_aiding"]["used"].get<int>(), 1000);
}

TEST(TwoChannelsSeed, AutonomousTakesOverTheCorrectedStateAtTheLaunch) {
  const SeedRun& r = seed_with_outage();
  EXPECT_DOUBLE_EQ(r.summary["modes"]["launch_t_s"].get<double>(), 10.01);
  for (std::size_t i = 0; i < r.corrected.rows.size(); ++i) {
    const double t = r.corrected.rows[i][kT];
    if (t > 10.0 + 1e-9) break;
    ASSERT_EQ(r.corrected.rows[i], r.autonomous.rows[i]) << "t = " << t;
  }
  // From the launch on they differ (the corrected channel fuses the fixes, and its roll has
  // no ABINS): by 20 s their latitudes disagree.
  const std::size_t i20 = 1999;
  ASSERT_NEAR(r.corrected.rows[i20][kT], 20.0, 1e-9);
  EXPECT_NE(r.corrected.rows[i20][kLat], r.autonomous.rows[i20][kLat]);
}

TEST(TwoChannelsSeed, SelectedFollowsTheSeedsRuleThroughAnOutage) {
  const SeedRun& r = seed_with_outage();
  int from_corrected = 0, from_autonomous = 0;
  for (std::size_t i = 0; i < r.selected.rows.size(); ++i) {
    const double t = r.selected.rows[i][kT];
    if (t <= 12.0) continue;
    // Attitude from the autonomous channel always.
    ASSERT_EQ(r.selected.rows[i][kRoll], r.autonomous.rows[i][kRoll]) << "t = " << t;
    // The last fix before the outage is valid at 29 s and arrives at 29.05 s: GNSS is valid for
    // modes.gnss_lost_after_s = 3 s more; the fix valid at 40 s arrives at 40.05 s.
    const bool gnss_valid = t < 32.0 || t > 40.1;
    const bool gnss_lost = t > 32.1 && t < 40.0;
    if (gnss_valid) {
      ASSERT_EQ(r.selected.rows[i][kLat], r.corrected.rows[i][kLat]) << "t = " << t;
      ++from_corrected;
    }
    if (gnss_lost) {
      ASSERT_EQ(r.selected.rows[i][kLat], r.autonomous.rows[i][kLat]) << "t = " << t;
      ASSERT_EQ(r.selected.texts[i][1], "gnss_lost") << "t = " << t;
      ++from_autonomous;
    }
  }
  EXPECT_GT(from_corrected, 3000);
  EXPECT_GT(from_autonomous, 700);
  std::vector<std::string> path;
  for (const auto& tr : r.summary["modes"]["transitions"]) path.push_back(tr["to"].get<std::string>());
  EXPECT_EQ(path, (std::vector<std::string>{"align", "ready", "flight", "gnss_lost", "flight"}));
}

TEST(TwoChannelsSeed, TheStandardInsTakesTheCorrectedAttitudeWhileGnssIsValid) {
  // Without ABINS and roll correction the autonomous roll runs away (0.36 deg/s): the selected
  // attitude is then the corrected channel's while GNSS is valid (docs/navigation.md).
  const fs::path dir = hins::test::scratch_dir("hins_two_channels_standard");
  fs::remove_all(dir);
  hins::sim::RunArgs a{"seed-standard", dir.string(), {"scenario.duration_s=40"}, std::nullopt, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  const CsvTable c = hins::sim::read_csv(dir / "nav_corrected.csv", hins::sim::columns::nav(), {}, 2);
  const CsvTable au = hins::sim::read_csv(dir / "nav_autonomous.csv", hins::sim::columns::nav(), {}, 2);
  const CsvTable s = hins::sim::read_csv(dir / "nav_selected.csv", hins::sim::columns::nav(), {}, 2);
  int compared = 0;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    if (s.rows[i][kT] < 12.0) continue;  // GNSS valid from the first fix on
    ASSERT_EQ(s.rows[i][kRoll], c.rows[i][kRoll]) << "t = " << s.rows[i][kT];
    ++compared;
  }
  EXPECT_GT(compared, 2500);
  EXPECT_GT(std::fabs(au.rows.back()[kRoll] - c.rows.back()[kRoll]), 1.0);  // the autonomous roll has run away
}

}  // namespace
