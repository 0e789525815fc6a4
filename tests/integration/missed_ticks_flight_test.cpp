// Missed ticks and missing samples lose no motion (docs/navigation.md, "Missed ticks and
// missing samples"): on the seed's spinning flight (360 deg/s from t = 20 s), ticks that go
// unserved ([sim.faults] missed_ticks: the world and the chips' FIFOs advance, the firmware's
// cycle does not run) and cycles without a sample (dropped_samples) leave the autonomous
// channel's roll within 1e-3 deg of the same flight uninterrupted, on both seams.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kFaultAtS = 30.0;
constexpr double kDurationS = 34.0;

// t (µs) -> droll_deg of errors_autonomous.csv.
std::map<long long, double> roll_errors(const fs::path& dir) {
  std::map<long long, double> rows;
  std::ifstream in(dir / "errors_autonomous.csv");
  std::string line;
  int col = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (col < 0) {
      col = static_cast<int>(std::find(f.begin(), f.end(), "droll_deg") - f.begin());
      EXPECT_LT(col, static_cast<int>(f.size())) << "no droll_deg column";
      continue;
    }
    rows[std::llround(std::stod(f[0]) * 1e6)] = std::stod(f[static_cast<std::size_t>(col)]);
  }
  return rows;
}

fs::path run(const std::string& scenario, const std::string& name, std::vector<std::string> sets) {
  const fs::path out = hins::test::scratch_dir("hins_missed_ticks_" + name);
  fs::remove_all(out);
  sets.push_back("scenario.duration_s=" + std::to_string(kDurationS));
  hins::sim::RunArgs a{scenario, out.string(), sets, std::nullopt, false};
  a.quiet = true;
  EXPECT_EQ(hins::sim::command_run(a), 0);
  return out;
}

struct Case {
  const char* name;
  const char* scenario;
  std::vector<std::string> base;  // both runs
  const char* fault;              // "missed_ticks" or "dropped_samples"
  int count;
  double limit_deg = 1e-3;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The largest |roll error difference| after the fault, over the rows both runs logged.
double worst_after(const std::map<long long, double>& clean, const std::map<long long, double>& faulty,
                   long long from_us, std::size_t& compared) {
  double worst = 0;
  compared = 0;
  for (const auto& [t, e] : faulty) {
    if (t < from_us) continue;
    const auto it = clean.find(t);
    if (it == clean.end()) continue;
    double d = std::fabs(e - it->second);
    if (d > 180) d = 360 - d;
    worst = std::max(worst, d);
    ++compared;
  }
  return worst;
}

class MissedTicksFlight : public ::testing::TestWithParam<Case> {};

TEST_P(MissedTicksFlight, RollWithinAMillidegreeOfTheUninterruptedRun) {
  const Case& c = GetParam();
  static std::map<std::string, std::map<long long, double>> clean_runs;  // one clean run per seam
  const std::string key = std::string(c.scenario) + (c.base.empty() ? "" : c.base.front());
  if (!clean_runs.count(key)) clean_runs[key] = roll_errors(run(c.scenario, std::string("clean_") + c.name, c.base));
  std::vector<std::string> sets = c.base;
  sets.push_back(std::string("sim.faults.") + c.fault + "_at_s=" + std::to_string(kFaultAtS));
  sets.push_back(std::string("sim.faults.") + c.fault + "=" + std::to_string(c.count));
  const auto faulty = roll_errors(run(c.scenario, c.name, sets));
  const auto& clean = clean_runs[key];
  ASSERT_GT(clean.size(), 100u);
  const long long end_us = std::llround(kFaultAtS * 1e6) + 10000LL * c.count;
  std::size_t compared = 0;
  const double worst = worst_after(clean, faulty, end_us, compared);
  std::cout << c.name << ": " << c.count << " " << c.fault << " at " << kFaultAtS
            << " s: max |roll error - uninterrupted| after them " << worst << " deg over " << compared << " rows\n";
  EXPECT_GT(compared, 300u);
  EXPECT_LT(worst, c.limit_deg);
}

const std::vector<std::string> kDevices = {"sensors.source=devices"};
// On the device path one missed tick (20 ms between drains) is within every chip's FIFO; from
// three on (40 ms, > 32 samples) the ADXL35x FIFO overflows and its stream restarts, so ABINS
// has no pairs for those cycles (the x-gyro carries ω_x, the hybrid switch resumes ABINS as soon
// as the pairs are back); after ten (> 2 KiB) the ICM-42688-P's overflows too and the gap is
// bridged (docs/navigation.md).

INSTANTIATE_TEST_SUITE_P(
    Seed, MissedTicksFlight,
    ::testing::Values(Case{"models_missed_1", "seed", {}, "missed_ticks", 1},
                      Case{"models_missed_3", "seed", {}, "missed_ticks", 3},
                      Case{"models_missed_10", "seed", {}, "missed_ticks", 10},
                      Case{"exact_dropped_1", "seed-ideal", {}, "dropped_samples", 1},
                      Case{"exact_dropped_3", "seed-ideal", {}, "dropped_samples", 3},
                      Case{"exact_dropped_10", "seed-ideal", {}, "dropped_samples", 10},
                      Case{"devices_missed_1", "seed-ideal", kDevices, "missed_ticks", 1},
                      Case{"devices_missed_3", "seed-ideal", kDevices, "missed_ticks", 3},
                      Case{"devices_missed_10", "seed-ideal", kDevices, "missed_ticks", 10}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
