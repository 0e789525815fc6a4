// Record -> replay: replaying a run's own logs reproduces its nav files byte for byte, on both
// sides of the sensor-source seam (exact samples, and modelled sensors with every error on).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hins/sim/commands.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("hins_record_replay_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expect_replay_identical(const std::string& scenario, const std::vector<std::string>& sets) {
  const fs::path dir = scratch(scenario);
  hins::sim::RunArgs run;
  run.scenario = scenario;
  run.out = (dir / "run").string();
  run.sets = sets;
  run.plots = false;
  ASSERT_EQ(hins::sim::command_run(run), 0);

  hins::sim::ReplayArgs rep;
  rep.sensors = (dir / "run" / "sensors.csv").string();
  rep.gnss = (dir / "run" / "gnss.csv").string();
  rep.alt = (dir / "run" / "alt.csv").string();
  rep.truth = (dir / "run" / "truth.csv").string();
  rep.config = scenario;
  rep.sets = sets;
  rep.out = (dir / "replay").string();
  ASSERT_EQ(hins::sim::command_replay(rep), 0);

  for (const char* f : {"nav_corrected.csv", "nav_autonomous.csv", "nav_selected.csv", "roll_corrections.csv"}) {
    const std::string a = slurp(dir / "run" / f), b = slurp(dir / "replay" / f);
    EXPECT_FALSE(a.empty()) << f;  // roll_corrections.csv: the header at least
    EXPECT_TRUE(a == b) << f << " differs between run and replay";
  }
  // The autonomous channel navigated: the comparison above compared real rows.
  const std::string nav = slurp(dir / "run" / "nav_autonomous.csv");
  EXPECT_GT(std::count(nav.begin(), nav.end(), '\n'), 3000);
}

TEST(RecordReplay, RollCorrectionsReplayByteIdentical) {
  // seed runs the refined roll correction; the seed's own method, too, depends only on the samples.
  expect_replay_identical("seed", {"scenario.duration_s=40", "roll_correction.method=seed"});
}

TEST(RecordReplay, ExactSamplesReplayByteIdentical) {
  expect_replay_identical("seed-ideal", {"scenario.duration_s=40"});
}

TEST(RecordReplay, ModelledSensorsReplayByteIdentical) {
  expect_replay_identical("seed", {"scenario.duration_s=40"});
}

}  // namespace
