// The roll correction through a manoeuvre with the lift tilted, over a whole (shortened) seed
// flight in hins-sim: 60 s of cruise, 20 s with 3 m/s² east in NED (accel_ned_mps2: the lift
// tilted east by atan(3/9.81) = 17 deg, which body-axis accelerations cannot give on a body
// spinning at 360 deg/s), 20 s straight, 20 s with 3 m/s² west, 50 s straight. The refined
// method forms its expected lift with the corrected channel's acceleration over 2 s
// (KinematicAccelerationEstimate); the seed's method assumes the lift up and errs by the tilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hins/sim/commands.hpp"
#include "hins/sim/csv.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kTiltDeg = 17.0;  // atan(3 / 9.81)

const char* const kSegments = R"([[segment]]
name = "rest"
duration_s = 10.0
[[segment]]
name = "boost + spin-up"
duration_s = 10.0
accel_body_mps2 = [20.0, 0.0, 0.0]
euler_accel_dps2 = [36.0, 0.0, 0.0]
[[segment]]
name = "boost"
duration_s = 10.0
accel_body_mps2 = [20.0, 0.0, 0.0]
[[segment]]
name = "cruise"
duration_s = 60.0
hold_height = true
[[segment]]
name = "lift tilted east"
duration_s = 20.0
accel_ned_mps2 = [0.0, 3.0, 0.0]
hold_height = true
[[segment]]
name = "straight"
duration_s = 20.0
hold_height = true
[[segment]]
name = "lift tilted west"
duration_s = 20.0
accel_ned_mps2 = [0.0, -3.0, 0.0]
hold_height = true
[[segment]]
name = "straight again"
duration_s = 50.0
hold_height = true

)";

// The autonomous channel's roll error (errors_autonomous.csv) of seed.toml flown with kSegments.
hins::sim::CsvTable fly_tilted(const std::string& method) {
  std::ifstream seed(fs::path(HINS_SOURCE_DIR) / "host_sim/scenarios/seed.toml");
  std::stringstream text;
  text << seed.rdbuf();
  std::string s = text.str();
  const auto begin = s.find("[[segment]]"), end = s.find("[sensors]");
  EXPECT_TRUE(begin != std::string::npos && end != std::string::npos);
  s.replace(begin, end - begin, kSegments);
  const fs::path dir = fs::path(::testing::TempDir()) / ("hins_roll_tilted_lift_" + method);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.toml") << s;
  hins::sim::RunArgs a{(dir / "scenario.toml").string(), (dir / "out").string(),
                       {"roll_correction.method=" + method}, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  return hins::sim::read_csv(dir / "out/errors_autonomous.csv",
                             {"t", "dn_m", "de_m", "dd_m", "dvn_mps", "dve_mps", "dvd_mps", "droll_deg", "dpitch_deg",
                              "dyaw_deg"});
}

struct Span {
  double mean_deg = 0, max_abs_deg = 0;
};

Span roll_error(const hins::sim::CsvTable& e, double from_s, double to_s) {
  double sum = 0, max_abs = 0;
  int n = 0;
  for (const auto& row : e.rows) {
    if (row[0] < from_s || row[0] > to_s) continue;
    sum += row[7];
    max_abs = std::max(max_abs, std::fabs(row[7]));
    ++n;
  }
  EXPECT_GT(n, 0);
  return {sum / n, max_abs};
}

TEST(RollTiltedLiftFlight, RefinedKeepsTheRollThroughTheManoeuvreSeedErrsByTheTilt) {
  const hins::sim::CsvTable refined = fly_tilted("refined");
  const hins::sim::CsvTable seed = fly_tilted("seed");
  struct Window {
    const char* what;
    double from_s, to_s;
  };
  const Window windows[] = {{"whole flight from 60 s", 60, 200}, {"straight before", 60, 90},
                            {"tilted east", 90, 110},           {"after east", 110, 130},
                            {"tilted west", 130, 150},          {"after west", 150, 200},
                            {"straight from 160 s", 160, 200}};
  Span r[7], s[7];
  for (int i = 0; i < 7; ++i) {
    r[i] = roll_error(refined, windows[i].from_s, windows[i].to_s);
    s[i] = roll_error(seed, windows[i].from_s, windows[i].to_s);
    std::printf("%-24s refined mean %+.5f max %.4f deg | seed mean %+8.3f max %6.3f deg\n", windows[i].what,
                r[i].mean_deg, r[i].max_abs_deg, s[i].mean_deg, s[i].max_abs_deg);
  }
  // Refined, honest bounds (measured: mean +0.0073, max 0.21 deg from 60 s). The issue's targets
  // (|mean| 0.003, max 0.1 deg) hold in straight flight; inside and just after the manoeuvre the
  // expected lift carries the 2 s velocity difference's error, 0.01-0.02 m/s² (0.06-0.12 deg),
  // and its lag at the end of the manoeuvre (rejected, the roll held: +0.18 deg at 113 s).
  EXPECT_LT(std::fabs(r[0].mean_deg), 0.015);
  EXPECT_LT(r[0].max_abs_deg, 0.3);
  EXPECT_LT(r[1].max_abs_deg, 0.01);
  EXPECT_LT(std::fabs(r[1].mean_deg), 0.003);
  for (int i = 2; i <= 5; ++i) EXPECT_LT(r[i].max_abs_deg, 0.3) << windows[i].what;
  EXPECT_LT(r[6].max_abs_deg, 0.02);  // back to straight-flight accuracy
  EXPECT_LT(std::fabs(r[6].mean_deg), 0.003);
  // The seed assumes the lift up: in the steady part of each manoeuvre (2 s in) it errs by the
  // tilt, -17 deg east, +17 deg west (its own phase-locked offset at 360 deg/s: up to 1.8 deg).
  const Span seed_east = roll_error(seed, 93, 110), seed_west = roll_error(seed, 133, 150);
  std::printf("seed in the steady manoeuvre: east %+.3f, west %+.3f deg (tilt %.1f deg)\n", seed_east.mean_deg,
              seed_west.mean_deg, kTiltDeg);
  EXPECT_NEAR(seed_east.mean_deg, -kTiltDeg, 2.0);
  EXPECT_NEAR(seed_west.mean_deg, kTiltDeg, 2.0);
  EXPECT_LT(s[1].max_abs_deg, 3.0);  // and is bounded again in straight flight
  EXPECT_LT(s[6].max_abs_deg, 3.0);
}

}  // namespace
