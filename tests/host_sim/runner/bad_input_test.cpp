// Bad input stops hins-sim with one line naming where and what, and leaves nothing behind:
// no output folder is created, and an existing one is left as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hins/sim/commands.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = hins::test::fresh_scratch_dir("hins_bad_input_" + name);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

const std::string kMinimal =
    "[scenario]\nname = \"tiny\"\n[start]\nlat_deg = 50.0\nlon_deg = 36.2\nh_m = 1000.0\n"
    "[[segment]]\nduration_s = 1.0\n[sensors]\nsource = \"exact\"\n[firmware.alignment]\nduration_s = 0.5\n";

// Runs and returns the InputError message ("(no error)" if the run is accepted).
std::string run_error(const std::string& scenario, const fs::path& out, std::vector<std::string> sets = {}) {
  hins::sim::RunArgs a;
  a.scenario = scenario;
  a.out = out.string();
  a.sets = std::move(sets);
  a.plots = false;
  return hins::test::input_error([&] { hins::sim::command_run(a); });
}

TEST(BadInput, MinimalScenarioRuns) {
  const fs::path d = scratch("ok");
  write(d / "tiny.toml", kMinimal);
  hins::sim::RunArgs a{(d / "tiny.toml").string(), (d / "out").string(), {}, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
}

TEST(BadInput, UnknownScenarioKeyNamesFileLineAndKey) {
  const fs::path d = scratch("unknown");
  write(d / "s.toml", kMinimal + "[sensors.gyro]\nbais = 3.0\n");
  const std::string msg = run_error((d / "s.toml").string(), d / "out");
  EXPECT_NE(msg.find("s.toml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("bais"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(BadInput, OutOfRangeValueNamesTheAllowedRange) {
  const fs::path d = scratch("range");
  write(d / "s.toml", kMinimal);
  const std::string msg = run_error((d / "s.toml").string(), d / "out", {"start.lat_deg=123"});
  EXPECT_NE(msg.find("start.lat_deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("123"), std::string::npos) << msg;
  EXPECT_NE(msg.find("90"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(BadInput, MissingScenarioIsNamed) {
  const fs::path d = scratch("missing");
  const std::string msg = run_error("no-such-scenario", d / "out");
  EXPECT_NE(msg.find("no-such-scenario"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(BadInput, FailedRunLeavesAnExistingOutputFolderIntact) {
  const fs::path d = scratch("keep");
  fs::create_directories(d / "out");  // an earlier run's output, which a good run would replace
  write(d / "out" / ".hins-output", "earlier run\n");
  write(d / "out" / "marker.txt", "old");
  write(d / "s.toml", kMinimal + "[firmware]\nbogus = 1\n");
  EXPECT_NE(run_error((d / "s.toml").string(), d / "out"), "(no error)");
  EXPECT_TRUE(fs::exists(d / "out" / "marker.txt"));
  for (const auto& e : fs::directory_iterator(d))  // and no temporary folder was left beside it
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(BadInput, MalformedSensorRowStopsReplayBeforeAnyOutput) {
  const fs::path d = scratch("csv");
  write(d / "tiny.toml", kMinimal);
  write(d / "sensors.csv",
        "t,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,a1,a2,a3,a4,a5,a6,a7,a8,a9\n"
        "0.01,0,0,0,0,0,-9.8,0,0,0,0,0,0,0,0,0\n"
        "0.02,0,0,abc,0,0,-9.8,0,0,0,0,0,0,0,0,0\n");
  hins::sim::ReplayArgs a;
  a.sensors = (d / "sensors.csv").string();
  a.config = (d / "tiny.toml").string();
  a.out = (d / "out").string();
  std::string msg;
  try {
    hins::sim::command_replay(a);
  } catch (const hins::sim::InputError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("sensors.csv:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("gyro_z"), std::string::npos) << msg;
  EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d / "out"));
}

// Replays sensors_csv with the minimal scenario: it must stop with an InputError whose message
// holds `expected`, before any output.
void expect_replay_rejected(const std::string& name, const std::string& sensors_csv, const std::string& expected) {
  const fs::path d = scratch(name);
  write(d / "tiny.toml", kMinimal);
  write(d / "sensors.csv", sensors_csv);
  hins::sim::ReplayArgs a;
  a.sensors = (d / "sensors.csv").string();
  a.config = (d / "tiny.toml").string();
  a.out = (d / "out").string();
  try {
    hins::sim::command_replay(a);
    ADD_FAILURE() << "accepted " << sensors_csv;
  } catch (const hins::sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(BadInput, SensorRowOffTheCycleGridIsRejected) {
  expect_replay_rejected("grid",
                         "t,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,a1,a2,a3,a4,a5,a6,a7,a8,a9\n"
                         "0.015,0,0,0,0,0,-9.8,0,0,0,0,0,0,0,0,0\n",
                         "sensors.csv:2");
}

TEST(BadInput, SaturationWordThatIsNoBitWordIsRejected) {
  expect_replay_rejected("saturated_word",
                         "t,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,a1,a2,a3,a4,a5,a6,a7,a8,a9,health,saturated\n"
                         "0.01,0,0,0,0,0,-9.8,0,0,0,0,0,0,0,0,0,8,2\n"
                         "0.02,0,0,0,0,0,-9.8,0,0,0,0,0,0,0,0,0,8,2.5\n",
                         "sensors.csv:3: column 'saturated'");
}

TEST(BadInput, CommandLineErrorsAreUsageErrors) {
  EXPECT_THROW(hins::sim::parse_run_args({"seed"}), hins::sim::UsageError);                       // no --out
  EXPECT_THROW(hins::sim::parse_run_args({"seed", "--out", "x", "--frob"}), hins::sim::UsageError);
  EXPECT_THROW(hins::sim::parse_run_args({"seed", "--out", "x", "--seed", "-3"}), hins::sim::UsageError);
  EXPECT_THROW(hins::sim::parse_run_args({"seed", "--out", "x", "--set", "novalue"}), hins::sim::UsageError);
  EXPECT_THROW(hins::sim::parse_replay_args({"--sensors", "s.csv", "--out", "x"}), hins::sim::UsageError);
  const hins::sim::RunArgs ok = hins::sim::parse_run_args({"seed", "--out", "x", "--seed", "7", "--no-plots"});
  EXPECT_EQ(ok.seed.value(), 7u);
  EXPECT_FALSE(ok.plots);
}

}  // namespace
