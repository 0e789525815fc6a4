// Record -> replay: replaying a run's own logs reproduces its nav files byte for byte, on both
// sides of the sensor-source seam (exact samples, and modelled sensors with every error on).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <zlib.h>

#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = hins::test::fresh_scratch_dir("hins_record_replay_" + name);
  return d;
}

// Returns the run's directory; name: its scratch directory, unique per test.
fs::path expect_replay_identical(const std::string& scenario, const std::vector<std::string>& sets,
                                 const std::string& name, std::optional<std::uint64_t> seed = std::nullopt) {
  const fs::path dir = scratch(name);
  hins::sim::RunArgs run;
  run.scenario = scenario;
  run.out = (dir / "run").string();
  run.sets = sets;
  run.seed = seed;
  run.plots = false;
  EXPECT_EQ(hins::sim::command_run(run), 0);

  hins::sim::ReplayArgs rep;
  rep.sensors = (dir / "run" / "sensors.csv").string();
  rep.gnss = (dir / "run" / "gnss.csv").string();
  rep.alt = (dir / "run" / "alt.csv").string();
  rep.truth = (dir / "run" / "truth.csv").string();
  rep.config = scenario;
  rep.sets = sets;
  rep.seed = seed;
  rep.out = (dir / "replay").string();
  EXPECT_EQ(hins::sim::command_replay(rep), 0);

  for (const char* f : {"nav_corrected.csv", "nav_autonomous.csv", "nav_selected.csv", "roll_corrections.csv"}) {
    const std::string a = slurp(dir / "run" / f), b = slurp(dir / "replay" / f);
    EXPECT_FALSE(a.empty()) << f;  // roll_corrections.csv: the header at least
    EXPECT_TRUE(a == b) << f << " differs between run and replay";
  }
  // The autonomous channel navigated: the comparison above compared real rows.
  const std::string nav = slurp(dir / "run" / "nav_autonomous.csv");
  EXPECT_GT(std::count(nav.begin(), nav.end(), '\n'), 3000);
  return dir / "run";
}

// Every scenario shipped in host_sim/scenarios, shortened: aircraft-2h draws a launcher-survey
// error from its seed, which the replay must draw too (issue 23: it navigated without it, and
// its nav files differed from the second line).
class EveryScenario : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(HINS_SOURCE_DIR) / "host_sim" / "scenarios"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST_P(EveryScenario, ReplaysByteIdentical) {
  expect_replay_identical(GetParam(), {"scenario.duration_s=40"}, "every_" + GetParam());
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryScenario, ::testing::ValuesIn(shipped_scenarios()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(RecordReplay, RunSeedGivenToReplayReproducesTheSurveyedRun) {
  // run --seed 7 draws another survey error than the scenario's seed 1; replay --seed 7 the same.
  expect_replay_identical("aircraft-2h", {"scenario.duration_s=40"}, "aircraft_seed7", 7);
}

// The text inside a gzip file (zlib), to compare with a plain log.
std::string gunzip(const fs::path& p) {
  gzFile f = gzopen(p.c_str(), "rb");
  std::string out;
  if (!f) return out;
  char buf[1 << 16];
  for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

TEST(RecordReplay, GzippedLogsHoldTheSameTextAndReplayFromThemByteIdentical) {
  const fs::path plain = expect_replay_identical("seed", {"scenario.duration_s=40"}, "gzip_plain");
  const fs::path dir = scratch("gzip");
  hins::sim::RunArgs run;
  run.scenario = "seed";
  run.out = (dir / "run").string();
  run.sets = {"scenario.duration_s=40"};
  run.plots = false;
  run.gzip = true;
  ASSERT_EQ(hins::sim::command_run(run), 0);
  for (const char* f : {"sensors", "gnss", "alt", "truth", "nav_corrected", "nav_autonomous", "nav_selected", "fusion"}) {
    EXPECT_FALSE(fs::exists(dir / "run" / (std::string(f) + ".csv"))) << f;
    const std::string text = gunzip(dir / "run" / (std::string(f) + ".csv.gz"));
    EXPECT_FALSE(text.empty()) << f;
    EXPECT_TRUE(text == slurp(plain / (std::string(f) + ".csv"))) << f << ".csv.gz holds other text than " << f << ".csv";
  }
  hins::sim::ReplayArgs rep;
  rep.sensors = (dir / "run" / "sensors.csv.gz").string();
  rep.gnss = (dir / "run" / "gnss.csv.gz").string();
  rep.alt = (dir / "run" / "alt.csv.gz").string();
  rep.config = "seed";
  rep.sets = run.sets;
  rep.out = (dir / "replay").string();
  ASSERT_EQ(hins::sim::command_replay(rep), 0);
  EXPECT_TRUE(slurp(dir / "replay" / "nav_autonomous.csv") == slurp(plain / "nav_autonomous.csv"));
}

TEST(RecordReplay, RollCorrectionsReplayByteIdentical) {
  // seed runs the refined roll correction; the seed's own method, too, depends only on the samples.
  expect_replay_identical("seed", {"scenario.duration_s=40", "roll_correction.method=seed"}, "roll_seed");
}

TEST(RecordReplay, ExactSamplesReplayByteIdentical) {
  expect_replay_identical("seed-ideal", {"scenario.duration_s=40"}, "exact");
}

TEST(RecordReplay, ModelledSensorsReplayByteIdentical) {
  expect_replay_identical("seed", {"scenario.duration_s=40"}, "modelled");
}

TEST(RecordReplay, SaturatedChannelReplaysByteIdentical) {
  // a2 at ±2.2 g clips every y minimum from ~19 s (310 deg/s): the saturation bits must come
  // back from sensors.csv, or the roll correction would take those extrema in the replay.
  const fs::path run = expect_replay_identical(
      "seed", {"scenario.duration_s=40", "sensors.redundant.channel_range_g=[0,2.2,0,0,0,0,0,0,0]"}, "saturated");
  const std::string rolls = slurp(run / "roll_corrections.csv");
  int saturated = 0;
  for (std::size_t at = rolls.find(",saturated,"); at != std::string::npos; at = rolls.find(",saturated,", at + 1))
    ++saturated;
  EXPECT_GT(saturated, 20);
}

TEST(RecordReplay, SensorsWithoutTheHealthColumnsReplayAsUnsaturated) {
  // An older recording: sensors.csv without health and saturated. It must still replay, and
  // as healthy samples: the same as the recording with both words zeroed, and (a2 clipped in
  // the recording) not the same as the run.
  const std::vector<std::string> sets{"scenario.duration_s=40", "roll_correction.method=seed",
                                      "sensors.redundant.channel_range_g=[0,2.2,0,0,0,0,0,0,0]"};
  const fs::path run = expect_replay_identical("seed", sets, "old_format");
  std::ifstream in(run / "sensors.csv");
  std::ofstream old_file(run / "sensors_old.csv"), zeroed(run / "sensors_zeroed.csv");
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    const std::size_t cut = line.rfind(',', line.rfind(',') - 1);  // before health,saturated
    old_file << line.substr(0, cut) << "\n";
    zeroed << line.substr(0, cut) << (header ? ",health,saturated" : ",0,0") << "\n";
    header = false;
  }
  old_file.close();
  zeroed.close();
  std::string nav[2];
  for (int k = 0; k < 2; ++k) {
    hins::sim::ReplayArgs rep;
    rep.sensors = (run / (k == 0 ? "sensors_old.csv" : "sensors_zeroed.csv")).string();
    rep.config = "seed";
    rep.sets = sets;
    rep.out = (run.parent_path() / ("replay_" + std::to_string(k))).string();
    EXPECT_EQ(hins::sim::command_replay(rep), 0);
    nav[k] = slurp(fs::path(rep.out) / "nav_autonomous.csv");
  }
  EXPECT_GT(std::count(nav[0].begin(), nav[0].end(), '\n'), 3000);
  EXPECT_TRUE(nav[0] == nav[1]);
  EXPECT_FALSE(nav[0] == slurp(run / "nav_autonomous.csv"));
}

}  // namespace
