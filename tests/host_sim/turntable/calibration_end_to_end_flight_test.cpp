// The table of docs/calibration.md "End to end": the 930 s seed-uncalibrated flight on its nominal
// geometry and with the lab's calibration file — the ABINS rate error (flight_abins_rate_error)
// and the autonomous roll error of `hins-sim run` (summary.json). Long: two full flights.
#include <gtest/gtest.h>

#include <filesystem>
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
  EXPECT_NEAR(before.rate.abins_s, 917.2, 0.05);
  EXPECT_NEAR(before.rate.mean_dps, 0.1127, 0.0005);
  EXPECT_NEAR(before.rate.rms_dps, 0.1160, 0.0005);
  EXPECT_NEAR(after.rate.mean_dps, 0.00079, 0.00005);
  EXPECT_NEAR(after.rate.rms_dps, 0.0277, 0.0005);
  EXPECT_NEAR(before.roll_rms_deg, 52.8, 0.1);
  EXPECT_NEAR(before.roll_max_deg, 82.9, 0.1);
  EXPECT_NEAR(after.roll_rms_deg, 0.747, 0.005);
  EXPECT_NEAR(after.roll_max_deg, 0.984, 0.005);
}

}  // namespace
}  // namespace hins::sim
