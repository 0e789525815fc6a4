// Robustness of the autonomous channel's roll correction over whole (shortened) simulated flights
// through hins-sim: the seed scenario with its sensors and errors, the firmware's own
// RollCorrector behind the hybrid switch, both methods: noise, a spin-rate sweep, the lateral
// lift gone (the axis pitched up, and a zero-g segment). A tilted lift and one saturated channel
// have their own flights (roll_tilted_lift_flight_test, roll_saturated_channel_flight_test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "flight_csv.hpp"
#include "seed_flight_scenario.hpp"
#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using hins::test::seed_with_segments;
using hins::test::csv_rows;

struct FlightRoll {
  double mean_deg = 0, max_abs_deg = 0;  // roll error over [from_s, to_s]
  int corrections = 0, rejected = 0;
  std::vector<std::vector<std::string>> records;  // roll_corrections.csv
};

FlightRoll fly(const std::string& scenario, const std::string& tag, std::vector<std::string> sets, double from_s,
               double to_s = 1e9) {
  const fs::path out = hins::test::scratch_dir("hins_roll_flight_out_" + tag);
  fs::remove_all(out);
  hins::sim::RunArgs a{scenario, out.string(), std::move(sets), std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  FlightRoll r;
  double sum = 0;
  int n = 0;
  for (const auto& row : csv_rows(out / "errors_autonomous.csv")) {
    const double t = std::stod(row.at(0)), e = std::stod(row.at(7));
    if (t < from_s - 1e-9 || t > to_s + 1e-9) continue;
    sum += e;
    ++n;
    r.max_abs_deg = std::max(r.max_abs_deg, std::fabs(e));
  }
  r.mean_deg = n > 0 ? sum / n : NAN;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  r.corrections = s["roll"]["corrections"].get<int>();
  r.rejected = s["roll"]["rejected"].get<int>();
  r.records = csv_rows(out / "roll_corrections.csv");
  std::cout << tag << ": roll error from " << from_s << " s mean " << r.mean_deg << " deg, max " << r.max_abs_deg
            << " deg; " << r.corrections << " corrections, " << r.rejected << " rejected\n";
  return r;
}

// The seed's launch, then cruise at constant height.
const std::string kLaunch =
    "[[segment]]\nname = \"rest\"\nduration_s = 10.0\n"
    "[[segment]]\nname = \"boost + spin-up\"\nduration_s = 10.0\naccel_body_mps2 = [20.0, 0.0, 0.0]\n"
    "euler_accel_dps2 = [36.0, 0.0, 0.0]\n"
    "[[segment]]\nname = \"boost\"\nduration_s = 10.0\naccel_body_mps2 = [20.0, 0.0, 0.0]\n";

std::string cruise(const char* name, double duration_s, const char* extra = "") {
  return std::string("[[segment]]\nname = \"") + name + "\"\nduration_s = " + std::to_string(duration_s) +
         "\nhold_height = true\n" + extra;
}

TEST(RollCorrectionFlight, TenTimesTheSeedAccelerometerNoise) {
  const std::vector<std::string> noisy{"scenario.duration_s=150", "sensors.redundant.noise_ug_rthz=250",
                                       "sensors.accel.noise_ug_rthz=700"};
  auto with = [&](const char* method) {
    std::vector<std::string> s = noisy;
    s.push_back(std::string("roll_correction.method=") + method);
    return s;
  };
  const FlightRoll refined = fly("seed", "noise_refined", with("refined"), 60);
  const FlightRoll seed = fly("seed", "noise_seed", with("seed"), 60);
  EXPECT_LT(std::fabs(refined.mean_deg), 0.01);
  EXPECT_LT(refined.max_abs_deg, 0.1);
  EXPECT_GT(refined.corrections, 500);  // 4 per revolution from ~13 s: ~550
  // The seed's reset takes the neighbouring sample now and then: degrees, but bounded.
  EXPECT_LT(seed.max_abs_deg, 15.0);
  EXPECT_GT(seed.max_abs_deg, 10 * refined.max_abs_deg);
}

TEST(RollCorrectionFlight, SpinRateSweep100To1800DegPerSecond) {
  // 360 -> 1800 deg/s at 72 deg/s^2, held, then down to 100 deg/s, held. The radial ADXL355s at
  // 0.4 m saturate above ~800 deg/s (R w^2 = 8 g), so the lateral source is the IMU triad at O
  // (16 g) and the roll rate comes from the x gyro (2000 deg/s range), ABINS off.
  const std::string segs = kLaunch + cruise("cruise", 20) +
                           cruise("spin-up to 1800", 20, "euler_accel_dps2 = [72.0, 0.0, 0.0]\n") +
                           cruise("at 1800", 10) +
                           cruise("slow-down to 100", 23.61, "euler_accel_dps2 = [-72.0, 0.0, 0.0]\n") +
                           cruise("at 100", 20, "euler_rate_dps = [100.0, 0.0, 0.0]\n");
  const fs::path sc = seed_with_segments("sweep", segs);
  const std::vector<std::string> base{"abins.enabled=false", "roll_correction.source=imu"};
  auto with = [&](const char* method) {
    std::vector<std::string> s = base;
    s.push_back(std::string("roll_correction.method=") + method);
    return s;
  };
  const FlightRoll refined = fly(sc.string(), "sweep_refined", with("refined"), 40);
  const FlightRoll seed = fly(sc.string(), "sweep_seed", with("seed"), 40);
  EXPECT_LT(std::fabs(refined.mean_deg), 0.01);
  EXPECT_LT(refined.max_abs_deg, 0.1);
  // The seed's error is up to half a sample of spin: 9 deg at 1800 deg/s.
  EXPECT_LT(seed.max_abs_deg, 12.0);
  EXPECT_GT(seed.max_abs_deg, 5.0);
  // Corrections keep coming at every rate of the sweep (1800 deg/s held over 70-80 s, 100 deg/s
  // over 103.6-123.6 s).
  auto accepted_between = [&](double t0, double t1) {
    return std::count_if(refined.records.begin(), refined.records.end(), [&](const auto& r) {
      const double t = std::stod(r.at(0));
      return t >= t0 && t < t1 && r.at(7) == "1";
    });
  };
  EXPECT_GT(accepted_between(70, 80), 100);   // held at 1800 deg/s: 5 rev/s, 4 per revolution
  EXPECT_GT(accepted_between(106, 123), 10);  // held at 100 deg/s: 0.28 rev/s
}

TEST(RollCorrectionFlight, NoLateralLiftNoCorrectionsAndNoWrongRoll) {
  // The spin axis pitched up to 85 deg and back (8.5 deg/s): the lateral lift g cos(pitch) falls
  // to 0.85 m/s², under both methods' 2 m/s² gates. No correction may be taken there, and the roll
  // must be right again once the lift returns. (Roll is judged only level: near pitch 90 deg a
  // ZYX roll error is a yaw error divided by cos(pitch).)
  const std::string segs = kLaunch + cruise("cruise", 30) +
                           cruise("pitch up", 10, "euler_rate_dps = [360.0, 8.5, 0.0]\n") +
                           cruise("near vertical", 5, "euler_rate_dps = [360.0, 0.0, 0.0]\n") +
                           cruise("pitch down", 10, "euler_rate_dps = [360.0, -8.5, 0.0]\n") +
                           cruise("level", 30, "euler_rate_dps = [360.0, 0.0, 0.0]\n");
  const fs::path sc = seed_with_segments("nolift", segs);
  for (const char* method : {"refined", "seed"}) {
    const FlightRoll r = fly(sc.string(), std::string("nolift_") + method,
                             {std::string("roll_correction.method=") + method}, 60 + 25 + 5);
    // Lateral lift below 1.7 m/s² (pitch > 80 deg): t in 69.4 .. 75.6 s.
    int in_low_lift = 0;
    for (const auto& rec : r.records) {
      const double t = std::stod(rec.at(0));
      if (t > 69.4 && t < 75.6 && rec.at(7) == "1") ++in_low_lift;
    }
    EXPECT_EQ(in_low_lift, 0) << method;
    if (std::string(method) == "refined") EXPECT_LT(r.max_abs_deg, 0.1);
    else EXPECT_LT(r.max_abs_deg, 4.0);
  }
}

TEST(RollCorrectionFlight, ZeroGSegmentNoCorrectionsAndNoWrongRoll) {
  // 3 s of free fall (accel_ned_mps2 = g down: the specific force is what is left of gravity's
  // model and the Coriolis term, < 0.1 m/s²) and a 3 s pull-out at 2 g back to level flight.
  // Nothing may be corrected without lift, and the roll must be right once the lift is back.
  const std::string segs =
      kLaunch + cruise("cruise", 40) +
      "[[segment]]\nname = \"free fall\"\nduration_s = 3.0\naccel_ned_mps2 = [0.0, 0.0, 9.81]\n"
      "[[segment]]\nname = \"pull-out\"\nduration_s = 3.0\naccel_ned_mps2 = [0.0, 0.0, -9.81]\n" +
      cruise("level", 44);
  const fs::path sc = seed_with_segments("zero_g", segs);
  for (const char* method : {"refined", "seed"}) {
    const FlightRoll r =
        fly(sc.string(), std::string("zero_g_") + method, {std::string("roll_correction.method=") + method}, 60);
    int in_free_fall = 0, after = 0;
    for (const auto& rec : r.records) {
      const double t = std::stod(rec.at(0));
      if (t > 70.0 && t < 73.0 && rec.at(7) == "1") ++in_free_fall;
      if (t > 90.0 && rec.at(7) == "1") ++after;
    }
    std::cout << method << ": " << in_free_fall << " corrections accepted in the free fall, " << after
              << " after 90 s\n";
    EXPECT_EQ(in_free_fall, 0) << method;
    EXPECT_GT(after, 100) << method;  // 30 s at 4 per revolution of 1 s: 120 (measured 118, 119)
    if (std::string(method) == "refined") {
      EXPECT_LT(std::fabs(r.mean_deg), 0.003);
      EXPECT_LT(r.max_abs_deg, 0.1);
    } else {
      EXPECT_LT(r.max_abs_deg, 4.0);
    }
  }
}

}  // namespace
