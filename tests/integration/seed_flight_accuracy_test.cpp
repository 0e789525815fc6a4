// Accuracy of the navigation core, judged by whole simulated flights with fixed seeds
// (numbers in the README come from the same commands):
//  - seed-ideal, the whole 930 s on exact samples: position < 1 m, attitude < 0.001 deg;
//  - the independent 120 s reference flight replayed through `hins-sim replay`: < 0.1 m, < 1e-4 deg;
//  - seed-standard: the roll error grows at x-gyro scale factor x spin rate (within 10 %).
// Beside each target, a regression bound near what is measured today (Release build, x86-64,
// 3dfe323; the test prints the values): within 10x of it for errors that are round-off, a few
// percent for physical ratios. A regression far below the target still fails.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = hins::test::scratch_dir("hins_accuracy_" + name);
  fs::remove_all(d);
  return d;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

// Largest |attitude error| component (roll, pitch, yaw) in the last row of errors_<channel>.csv.
std::vector<double> last_error_row(const fs::path& dir, const std::string& channel) {
  std::ifstream in(dir / ("errors_" + channel + ".csv"));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') last = line;
  std::vector<double> v;
  std::stringstream ss(last);
  for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
  return v;
}

double final_attitude_error_deg(const fs::path& dir) {
  const std::vector<double> r = last_error_row(dir, "autonomous");
  EXPECT_EQ(r.size(), 10u);
  return std::max({std::fabs(r.at(7)), std::fabs(r.at(8)), std::fabs(r.at(9))});
}

TEST(SeedFlightAccuracy, SeedIdealWholeFlightOnExactSamples) {
  const fs::path out = scratch("seed_ideal");
  hins::sim::RunArgs a{"seed-ideal", out.string(), {}, std::nullopt, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  const nlohmann::json s = summary(out);
  EXPECT_NEAR(s["duration_s"].get<double>(), 930.0, 1e-9);
  const auto& c = s["channels"]["autonomous"];
  std::cout << "seed-ideal: final position error " << c["pos_err_final_m"] << " m, final attitude error "
            << final_attitude_error_deg(out) << " deg\n";
  EXPECT_LT(c["pos_err_final_m"].get<double>(), 1.0);  // target
  EXPECT_LT(final_attitude_error_deg(out), 1e-3);        // target
  EXPECT_LT(c["roll_err_max_deg"].get<double>(), 1e-3);  // target
  // Measured: 0.0218 m, 1.27e-8 deg, max roll 5.49e-9 deg.
  EXPECT_LT(c["pos_err_final_m"].get<double>(), 0.22);
  EXPECT_LT(final_attitude_error_deg(out), 1.3e-7);
  EXPECT_LT(c["roll_err_max_deg"].get<double>(), 5.5e-8);
  EXPECT_EQ(s["heap_allocations_in_loop"], 0);
}

TEST(SeedFlightAccuracy, IndependentReferenceFlightReplayed) {
  const fs::path data = fs::path(HINS_TEST_DATA_DIR) / "independent-seedlike-120s";
  const fs::path out = scratch("independent");
  hins::sim::ReplayArgs a;
  a.sensors = (data / "sensors.csv.gz").string();
  a.truth = (data / "truth.csv.gz").string();
  a.gnss = (data / "gnss.csv.gz").string();
  a.config = (data / "scenario.toml").string();
  a.out = out.string();
  ASSERT_EQ(hins::sim::command_replay(a), 0);
  const nlohmann::json s = summary(out);
  EXPECT_EQ(s["scheduler"]["cycles"], 12000);
  const auto& c = s["channels"]["autonomous"];
  std::cout << "independent flight: final position error " << c["pos_err_final_m"] << " m, final attitude error "
            << final_attitude_error_deg(out) << " deg\n";
  EXPECT_LT(c["pos_err_final_m"].get<double>(), 0.1);  // target
  EXPECT_LT(final_attitude_error_deg(out), 1e-4);       // target
  // Measured: 1.67e-3 m, 5.91e-9 deg.
  EXPECT_LT(c["pos_err_final_m"].get<double>(), 0.017);
  EXPECT_LT(final_attitude_error_deg(out), 6e-8);
}

TEST(SeedFlightAccuracy, StandardInsRollDivergesAtScaleFactorTimesSpinRate) {
  // x-gyro scale factor 0.1 % (scenario value) x 360 deg/s = 0.36 deg/s of roll error growth.
  const fs::path out = scratch("standard");
  hins::sim::RunArgs a{"seed-standard", out.string(), {"scenario.duration_s=60"}, std::nullopt, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  std::ifstream in(out / "errors_autonomous.csv");
  std::string line;
  double roll30 = NAN, roll60 = NAN;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    const double t = std::stod(line);
    std::stringstream ss(line);
    std::vector<double> v;
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
    if (std::fabs(t - 30.0) < 1e-9) roll30 = v.at(7);
    if (std::fabs(t - 60.0) < 1e-9) roll60 = v.at(7);
  }
  const double rate = (roll60 - roll30) / 30.0;
  const double expected = 1e-3 * 360.0;
  std::cout << "seed-standard: roll error growth " << rate << " deg/s, scale factor x spin rate " << expected
            << " deg/s, ratio " << rate / expected << "\n";
  EXPECT_NEAR(rate / expected, 1.0, 0.10);  // target
  // Measured: 0.99516 (the rest of the growth is the spin-up's share, not noise: fixed seed).
  EXPECT_NEAR(rate / expected, 0.9952, 0.005);
}

double final_roll_error_deg(const fs::path& dir) { return std::fabs(last_error_row(dir, "autonomous").at(7)); }

TEST(SeedFlightAccuracy, AbinsCutsTheAutonomousRollDriftAHundredfold) {
  // The seed's final experiment, roll correction off in both: seed (ABINS above 100 deg/s)
  // against seed-standard (gyros only), the first 150 s.
  const fs::path with = scratch("abins"), without = scratch("gyros_only");
  hins::sim::RunArgs a{"seed", with.string(), {"scenario.duration_s=150", "roll_correction.method=off"}, std::nullopt,
                       false};
  hins::sim::RunArgs b{"seed-standard", without.string(), {"scenario.duration_s=150"}, std::nullopt, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  ASSERT_EQ(hins::sim::command_run(b), 0);
  const double r_abins = final_roll_error_deg(with), r_gyro = final_roll_error_deg(without);
  const nlohmann::json s = summary(with);
  std::cout << "autonomous roll error at 150 s: with ABINS " << r_abins << " deg, gyros only " << r_gyro
            << " deg, ratio " << r_gyro / r_abins << "; ABINS switches " << s["abins"]["switch_count"]
            << ", time in ABINS " << s["abins"]["time_in_abins_s"] << " s\n";
  EXPECT_GT(r_gyro / r_abins, 100.0);  // target
  // Measured: 0.1829 deg with ABINS, 48.31 deg gyros only (ratio 264); 0.14 deg of the 0.18
  // accrue on the gyro below the 100 deg/s switch, so the ABINS share is bounded near it.
  EXPECT_LT(r_abins, 0.25);
  EXPECT_NEAR(r_gyro, 48.31, 1.0);
  EXPECT_EQ(s["abins"]["switch_count"], 1);  // once, at 100 deg/s during the spin-up; no chatter
  EXPECT_GT(s["abins"]["time_in_abins_s"].get<double>(), 130.0);
  EXPECT_EQ(summary(without)["abins"]["switch_count"], 0);
}

}  // namespace
