// The firmware flown through the register-level chip models (sensor-source seam (a): drivers,
// FIFOs, data-ready time tags, filter-delay compensation, interval integration) against the
// same flight on exact samples (seam (b)): the samples agree within the chips' resolution, the
// loop stays allocation-free, and replaying the device run's own log reproduces its nav files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../drivers/chip_lsb.hpp"
#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using Rows = std::map<long long, std::vector<double>>;  // by t in µs

Rows read_rows(const fs::path& csv) {
  Rows rows;
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
    rows[std::llround(v[0] * 1e6)] = v;
  }
  return rows;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path run(const std::string& name, std::vector<std::string> sets) {
  const fs::path out = hins::test::scratch_dir("hins_device_path_" + name);
  fs::remove_all(out);
  sets.push_back("scenario.duration_s=30");
  hins::sim::RunArgs a{"seed-ideal", out.string(), sets, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  return out;
}

// Where trajectory segments join (the launch at 10 s, the end of the spin-up at 20 s) the
// truth's specific force or angular acceleration steps: infinite jerk, which no band-limited
// chip passes. A chip's filter spreads a step S over its impulse response, and the share of it
// that lands on the other side of the step is the first moment of that response's half: for
// the ADXL chain (1-sample average, [−1 9 9 −1]/16) 9/16·1/2 − 1/16·3/2 = 3/16 sample, for the
// ICM chain (1-sample average, [1 2 1]/4) 5/16; the hold reconstruction moves it by less than
// 1/16 with the chip's phase. The cycle on each side of a joint is judged against that share
// of S over the 10 samples of the cycle, plus the resolution.
constexpr double kArmStepLeak = (3.0 + 1.0) / 16.0 / 10.0;
constexpr double kImuStepLeak = (5.0 + 1.0) / 16.0 / 10.0;
// Smooth parts of the flight change a cycle-to-cycle difference by less than 0.003 m/s²
// (gravity turning at 360 deg/s: g·ω³·dt³); the joints by 0.25 m/s² (dω × ρ) and more.
constexpr double kStepThreshold = 0.05;

// The change of column c of the exact samples across the boundary after row `it` beyond the
// mean change on either side (0 where it is not defined).
double excess_change(const Rows& e, Rows::const_iterator it, int c) {
  if (it == e.begin() || it == e.end()) return 0;
  const auto prev = std::prev(it), next = std::next(it);
  if (next == e.end() || std::next(next) == e.end()) return 0;
  const double across = next->second[c] - it->second[c];
  return across - 0.5 * ((it->second[c] - prev->second[c]) + (std::next(next)->second[c] - next->second[c]));
}

// The step of column c at the boundary after row `it`: a large excess change that is the
// largest of its neighbours' (a step also shows, halved, at the boundaries on either side).
double step_after(const Rows& e, Rows::const_iterator it, int c) {
  const double s = std::fabs(excess_change(e, it, c));
  if (s <= kStepThreshold) return 0;
  const double before = it == e.begin() ? 0.0 : std::fabs(excess_change(e, std::prev(it), c));
  const double after = std::fabs(excess_change(e, std::next(it), c));
  return s >= before && s >= after ? s : 0.0;
}

// Every sample of the firmware's run through the device models (noise off, clocks off by up to
// ±1 % and drifting, the default [sensors.devices]) against the exact interval averages of the
// same flight: within one LSB of each chip (a cycle average of samples each within half an LSB,
// plus sub-µs timing), and at the trajectory's joints within the filters' step leak. One LSB
// (tests/drivers/chip_lsb.hpp): gyro 0.0076 dps, IMU accel 1.2e-3 m/s², ADXL355 1.5e-4 m/s².
TEST(DevicePath, SamplesMatchExactSamplesWithinTheChipsResolution) {
  const fs::path exact = run("exact", {});
  const fs::path dev = run("devices", {"sensors.source=devices", "sensors.devices.noise=false"});
  const auto e = read_rows(exact / "sensors.csv");
  const auto d = read_rows(dev / "sensors.csv");
  // Noise-free chips at rest give bit-identical readings, which the drivers rightly flag as
  // stuck; from the launch on (t = 10 s) the signals move and every cycle has its sample.
  ASSERT_GT(d.size(), 1950u);
  double worst[3] = {0, 0, 0}, worst_joint[3] = {0, 0, 0};
  int joint_cycles = 0;
  for (const auto& [t, row] : d) {
    const auto it = e.find(t);
    ASSERT_NE(it, e.end()) << "device sample at t = " << t << " us has no exact twin";
    bool joint_row = false;
    for (int c = 1; c <= 15; ++c) {
      const int group = c <= 3 ? 0 : c <= 6 ? 1 : 2;
      const double lsb = group == 0   ? hins::test::kGyroLsb_radps
                         : group == 1 ? hins::test::kImuAccelLsb_mps2
                                      : hins::test::kArmAccelLsb_mps2;
      const double leak = group == 2 ? kArmStepLeak : kImuStepLeak;
      // A step at either end of this row's interval.
      const double step = std::max(step_after(e, it, c), it == e.begin() ? 0.0 : step_after(e, std::prev(it), c));
      const double diff = std::fabs(row[c] - it->second[c]);
      if (step > 0) {
        joint_row = true;
        const double bound = leak * step + lsb;
        EXPECT_LE(diff, bound) << "t = " << t << " us, column " << c << ", step " << step;
        worst_joint[group] = std::max(worst_joint[group], diff / bound);
      } else {
        EXPECT_LE(diff, lsb) << "t = " << t << " us, column " << c;
        worst[group] = std::max(worst[group], diff / lsb);
      }
    }
    joint_cycles += joint_row;
  }
  std::cout << "device vs exact samples, worst |difference| in LSB: gyro " << worst[0] << ", IMU accel " << worst[1]
            << ", redundant " << worst[2] << "; " << joint_cycles
            << " cycles at joints, worst share of their bound: gyro " << worst_joint[0]
            << ", IMU accel " << worst_joint[1] << ", redundant " << worst_joint[2] << "\n";
  EXPECT_EQ(joint_cycles, 4);  // the cycles on either side of 10 s and 20 s
}

TEST(DevicePath, RunIsAllocationFreeAndReplaysByteIdentical) {
  const fs::path dev = run("devices_replay", {"sensors.source=devices"});
  std::ifstream in(dev / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["heap_allocations_in_loop"], 0);
  EXPECT_EQ(s["sensor_source"], "devices");
  EXPECT_LT(s["channels"]["autonomous"]["roll_err_max_deg"].get<double>(), 0.1);

  const fs::path rep = hins::test::scratch_dir("hins_device_path_replayed");
  fs::remove_all(rep);
  hins::sim::ReplayArgs r;
  r.sensors = (dev / "sensors.csv").string();
  r.gnss = (dev / "gnss.csv").string();
  r.alt = (dev / "alt.csv").string();
  r.config = "seed-ideal";
  r.sets = {"sensors.source=devices", "scenario.duration_s=30"};
  r.out = rep.string();
  ASSERT_EQ(hins::sim::command_replay(r), 0);
  EXPECT_TRUE(slurp(dev / "nav_autonomous.csv") == slurp(rep / "nav_autonomous.csv"));
}

}  // namespace
