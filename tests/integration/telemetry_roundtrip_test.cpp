// The CAN telemetry a `hins-sim run` writes (telemetry.candump, the frames the firmware sent)
// decoded back by hins-tlm equals the run's nav_selected.csv within half of each signal's
// stated resolution (docs/telemetry.md), for every cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

std::map<long long, std::vector<double>> numeric_rows(const fs::path& csv, std::size_t columns) {
  std::map<long long, std::vector<double>> rows;
  std::ifstream in(csv);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; v.size() < columns && std::getline(ss, f, ',');) v.push_back(std::stod(f));
    rows[std::llround(v[0] * 1e6)] = v;
  }
  return rows;
}

TEST(TelemetryRoundTrip, CandumpOfARunDecodesBackToItsNavFileWithinResolution) {
  const fs::path out = hins::test::scratch_dir("hins_telemetry_roundtrip");
  fs::remove_all(out);
  hins::sim::RunArgs a{"seed", out.string(), {"scenario.duration_s=40"}, std::nullopt, false};
  ASSERT_EQ(hins::sim::command_run(a), 0);
  const fs::path csv = out / "decoded.csv";
  const std::string cmd = std::string("'") + HINS_TLM_EXE + "' --once --csv '" + csv.string() + "' '" +
                          (out / "telemetry.candump").string() + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto nav = numeric_rows(out / "nav_selected.csv", 10);
  const auto tlm = numeric_rows(csv, 10);
  ASSERT_GT(nav.size(), 3900u);
  // half of: lat/lon 5e-8 deg, height 0.01 m, velocity 0.05 m/s, attitude 0.01 deg
  const double half[10] = {0, 2.5e-8, 2.5e-8, 0.005, 0.025, 0.025, 0.025, 0.005, 0.005, 0.005};
  std::size_t compared = 0;
  for (const auto& [t, n] : nav) {
    const auto it = tlm.find(t);
    ASSERT_NE(it, tlm.end()) << "no decoded telemetry for t = " << t << " us";
    for (int c = 1; c < 10; ++c) {
      double d = std::fabs(n[c] - it->second[c]);
      if (c == 7 || c == 9) d = std::min(d, 360.0 - d);  // roll and yaw wrap
      EXPECT_LE(d, half[c] * (1 + 1e-6)) << "t = " << t << " us, column " << c;
    }
    ++compared;
  }
  EXPECT_EQ(compared, nav.size());
}

}  // namespace
