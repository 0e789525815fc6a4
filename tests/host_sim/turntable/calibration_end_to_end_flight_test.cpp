// The table of docs/calibration.md "End to end": the 930 s seed-uncalibrated flight on its nominal
// geometry and with the lab's calibration file — the ABINS rate error (flight_abins_rate_error)
// and the autonomous roll error of `hins-sim run` (summary.json). Long: two full flights.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <fstream>

#include <nlohmann/json.hpp>

#include "end_to_end_lab.hpp"
#include "hins/sim/commands.hpp"
#include "hins/sim/flight_rate_error.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/test/scratch_dir.hpp"

namespace hins::sim {
namespace {

namespace fs = std::filesystem;

struct FlightErrors {
  FlightRateError rate;
  double roll_rms_deg = 0, roll_max_deg = 0;
};

FlightErrors fly(const std::string& name, const std::vector<std::string>& sets) {
  const Scenario s = load_scenario("seed-uncalibrated", sets);
  FlightErrors e;
  e.rate = flight_abins_rate_error(s.trajectory, s.sensors, s.seed, s.firmware.abins);
  const fs::path out = hins::test::scratch_dir("hins_calib_e2e_flight_" + name);
  fs::remove_all(out);
  EXPECT_EQ(command_run(RunArgs{"seed-uncalibrated", out.string(), sets, std::nullopt, false}), 0);
  std::ifstream in(out / "summary.json");
  const nlohmann::json a = nlohmann::json::parse(in)["channels"]["autonomous"];
  e.roll_rms_deg = a["roll_err_rms_deg"].get<double>();
  e.roll_max_deg = a["roll_err_max_deg"].get<double>();
  return e;
}

TEST(CalibrationEndToEndFlight, TheSeedFlightOnCalibratedGeometryKeepsItsRoll) {
  const FlightErrors before = fly("nominal", {});
  const FlightErrors after = fly("calibrated", {"calibration.file=" + test::lab_calibration("flight").string()});
  // ABINS runs from the hybrid switch at 100 deg/s, reached during the spin-up at 36 deg/s^2 that
  // starts at 10 s (seed-uncalibrated.toml): t = 10 + 100/36 = 12.78 s, to the end at 930 s.
  EXPECT_NEAR(before.rate.abins_s, 930.0 - (10.0 + 100.0 / 36.0), 0.05);
  // The calibration removes the systematic part of the ABINS rate error and with it the roll
  // drift. Measured (44cd211; the test prints them): rate mean 0.1127 -> 0.00079 deg/s (143x), rms
  // 0.1160 -> 0.0277 deg/s (4.2x, the rest is the accelerometers' noise), roll rms 53.1 -> 0.747 deg
  // (71x), max 84.7 -> 0.984 deg (86x).
  EXPECT_LT(std::fabs(after.rate.mean_dps), std::fabs(before.rate.mean_dps) / 50);
  EXPECT_LT(after.rate.rms_dps, before.rate.rms_dps / 3);
  EXPECT_LT(after.roll_rms_deg, before.roll_rms_deg / 35);
  EXPECT_LT(after.roll_max_deg, before.roll_max_deg / 35);
  // Regression bounds near today's values (2x). Issue 24's target, the calibrated module flying
  // like the true geometry (roll 0.014 deg rms), is not met yet: ABINS does not take the axis tilts.
  EXPECT_LT(after.rate.rms_dps, 0.055);
  EXPECT_LT(after.roll_rms_deg, 1.5);
  EXPECT_LT(after.roll_max_deg, 2.0);
  std::cout << "seed-uncalibrated: rate mean " << before.rate.mean_dps << " -> " << after.rate.mean_dps << " deg/s, rms "
            << before.rate.rms_dps << " -> " << after.rate.rms_dps << " deg/s; roll rms " << before.roll_rms_deg << " -> "
            << after.roll_rms_deg << " deg, max " << before.roll_max_deg << " -> " << after.roll_max_deg << " deg\n";
}

}  // namespace
}  // namespace hins::sim
