// One lateral channel of the roll correction saturating over a whole (shortened) seed flight
// through hins-sim: a2, the y channel of the default redundant_radial source, fitted as a ±2.2 g
// part. At 360 deg/s it reads -rho ω² ± g = -25.6 .. -6.0 m/s², so every y minimum clips
// (|f| > 21.6 m/s² over ±54 deg of roll) and the per-channel saturation bit must cost the y
// extrema only: z keeps correcting, and ABINS keeps its rate from the z pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flight_csv.hpp"
#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using hins::test::csv_rows;

struct SaturatedFlight {
  double mean_deg = 0, max_abs_deg = 0;  // autonomous roll error from 60 s
  // roll_corrections.csv from 60 s: [channel y/z][kind min/max] accepted and rejected-saturated
  int accepted[2][2] = {}, saturated[2][2] = {};
  int saturated_samples = 0;  // sensors.csv rows with a2's saturation bit
  int abins_switches = 0;     // summary.json
};

constexpr double kFrom_s = 60;

SaturatedFlight fly(const char* method) {
  const fs::path out = hins::test::scratch_dir(std::string("hins_roll_saturated_") + method);
  fs::remove_all(out);
  hins::sim::RunArgs a{"seed",
                       out.string(),
                       {"scenario.duration_s=150", "sensors.redundant.channel_range_g=[0,2.2,0,0,0,0,0,0,0]",
                        std::string("roll_correction.method=") + method},
                       std::nullopt,
                       false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  SaturatedFlight f;
  double sum = 0;
  int n = 0;
  for (const auto& row : csv_rows(out / "errors_autonomous.csv")) {
    if (std::stod(row.at(0)) < kFrom_s) continue;
    const double e = std::stod(row.at(7));
    sum += e;
    ++n;
    f.max_abs_deg = std::max(f.max_abs_deg, std::fabs(e));
  }
  f.mean_deg = sum / std::max(n, 1);
  for (const auto& r : csv_rows(out / "roll_corrections.csv")) {
    if (std::stod(r.at(1)) < kFrom_s) continue;
    const int ch = r.at(2) == "y" ? 0 : 1, kind = r.at(3) == "min" ? 0 : 1;
    if (r.at(7) == "1") ++f.accepted[ch][kind];
    if (r.at(8) == "saturated") ++f.saturated[ch][kind];
  }
  for (const auto& row : csv_rows(out / "sensors.csv"))
    if (std::stoul(row.back()) & (1u << 1)) ++f.saturated_samples;
  std::ifstream summary(out / "summary.json");
  f.abins_switches = nlohmann::json::parse(summary)["abins"]["switch_count"].get<int>();
  std::cout << method << ", a2 at ±2.2 g: roll error from " << kFrom_s << " s mean " << f.mean_deg << " deg, max "
            << f.max_abs_deg << " deg; accepted y min/max " << f.accepted[0][0] << "/" << f.accepted[0][1]
            << ", z min/max " << f.accepted[1][0] << "/" << f.accepted[1][1] << "; rejected saturated y min/max "
            << f.saturated[0][0] << "/" << f.saturated[0][1] << ", z " << f.saturated[1][0] + f.saturated[1][1]
            << "; " << f.saturated_samples << " samples with a2 clipped; " << f.abins_switches
            << " ABINS switches\n";
  return f;
}

TEST(RollSaturatedChannelFlight, SaturatedYChannelRejectsItsExtremaAndZKeepsTheRoll) {
  const SaturatedFlight refined = fly("refined");
  // 90 s at 1 rev/s: ~90 extrema of each kind on each axis.
  EXPECT_GT(refined.saturated_samples, 2000);
  EXPECT_GT(refined.saturated[0][0], 80);                      // every y minimum clips
  EXPECT_EQ(refined.accepted[0][0], 0);
  EXPECT_EQ(refined.saturated[1][0] + refined.saturated[1][1], 0);  // z is untouched
  EXPECT_GT(refined.accepted[1][0], 80);
  EXPECT_GT(refined.accepted[1][1], 80);
  // The refined fit spans half a revolution, so the y maxima's windows reach the clipped
  // minimum too: rejected as saturated as well.
  EXPECT_GT(refined.saturated[0][1], 80);
  // ABINS took ω_x from the z pair alone while a2 clipped: the one switch of the spin-up only.
  EXPECT_EQ(refined.abins_switches, 1);
  EXPECT_LT(std::fabs(refined.mean_deg), 0.003);
  EXPECT_LT(refined.max_abs_deg, 0.02);

  const SaturatedFlight seed = fly("seed");
  // The seed's reset reads only the extreme sample and its neighbours: the y maxima stay.
  EXPECT_GT(seed.saturated[0][0], 80);
  EXPECT_EQ(seed.accepted[0][0], 0);
  EXPECT_GT(seed.accepted[0][1], 80);
  EXPECT_EQ(seed.saturated[1][0] + seed.saturated[1][1], 0);
  EXPECT_GT(seed.accepted[1][0] + seed.accepted[1][1], 160);
  EXPECT_LT(seed.max_abs_deg, 2.5);
  EXPECT_GT(seed.max_abs_deg, 10 * refined.max_abs_deg);
}

}  // namespace
