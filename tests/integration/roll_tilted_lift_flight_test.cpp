// The roll correction through a manoeuvre with the lift tilted, over a whole (shortened) seed
// flight in hins-sim: 60 s of cruise, 20 s with 3 m/s² east in NED (accel_ned_mps2: the lift
// tilted east by atan(3/9.81) = 17 deg, which body-axis accelerations cannot give on a body
// spinning at 360 deg/s), 20 s straight, 20 s with 3 m/s² west, 50 s straight. The refined
// method forms its expected lift with the corrected channel's acceleration over 4 s and measures
// nothing while that is still changing (KinematicAccelerationEstimate); the seed's method assumes
// the lift up and errs by the tilt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "flight_csv.hpp"
#include "hins/sim/commands.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/run_logs.hpp"
#include "seed_flight_scenario.hpp"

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

struct TiltedFlight {
  hins::sim::CsvTable errors;                  // errors_autonomous.csv
  std::vector<std::pair<double, bool>> fixes;  // roll_corrections.csv: t_extremum, accepted
};

// seed.toml flown with kSegments.
TiltedFlight fly_tilted(const std::string& method) {
  const fs::path scenario = hins::test::seed_with_segments("tilted_lift_" + method, kSegments);
  const fs::path out = scenario.parent_path() / "out";
  hins::sim::RunArgs a{scenario.string(), out.string(), {"roll_correction.method=" + method}, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  TiltedFlight f;
  f.errors = hins::sim::read_csv(out / "errors_autonomous.csv", hins::sim::error_columns());
  // roll_corrections.csv: t_extremum,t_applied,channel,kind,roll_before_deg,roll_after_deg,innovation_deg,accepted,...
  for (const auto& row : hins::test::csv_rows(out / "roll_corrections.csv"))
    f.fixes.emplace_back(std::stod(row.at(0)), row.at(7) == "1");
  return f;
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
  const TiltedFlight refined_flight = fly_tilted("refined");
  const hins::sim::CsvTable &refined = refined_flight.errors, seed = fly_tilted("seed").errors;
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
  // Refined: the issue's targets, |mean| <= 0.003 and max <= 0.1 deg from 60 s, over the whole
  // flight and in every part of it (measured: mean +0.00007, max 0.057 deg, in the east
  // manoeuvre: the 4 s velocity difference errs by ~0.01 m/s², 0.06 deg of expected lift).
  EXPECT_LT(std::fabs(r[0].mean_deg), 0.003);
  EXPECT_LT(r[0].max_abs_deg, 0.1);
  for (int i = 1; i <= 6; ++i) {
    EXPECT_LT(std::fabs(r[i].mean_deg), 0.01) << windows[i].what;
    EXPECT_LT(r[i].max_abs_deg, 0.1) << windows[i].what;
  }
  EXPECT_LT(r[6].max_abs_deg, 0.01);  // back to straight-flight accuracy
  // Inside the manoeuvre the roll is measured, not coasting: none while the acceleration is still
  // changing in the 4 s window (onset at 90 s), then 4 per revolution.
  auto accepted_between = [&](double t0, double t1) {
    return std::count_if(refined_flight.fixes.begin(), refined_flight.fixes.end(),
                         [&](const auto& f) { return f.second && f.first > t0 && f.first < t1; });
  };
  std::printf("refined corrections accepted: 90-93 s %td, 95-110 s %td\n", accepted_between(90, 93),
              accepted_between(95, 110));
  EXPECT_EQ(accepted_between(90, 93), 0);
  EXPECT_GT(accepted_between(95, 110), 40);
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
