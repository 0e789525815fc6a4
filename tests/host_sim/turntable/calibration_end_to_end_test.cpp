// End to end (docs/calibration.md): the module of the seed-uncalibrated flight, calibrated on the
// turntable by `hins-sim calibrate` as documented, then its ABINS rate error on its nominal
// geometry and with calibration.file, on the flight shortened to 330 s (the full flight and its
// roll errors: calibration_end_to_end_flight_test, long).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "end_to_end_lab.hpp"
#include "hins/sim/commands.hpp"
#include "hins/sim/flight_rate_error.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/sim/turntable_simulator.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim {
namespace {

namespace fs = std::filesystem;

// The documented lab run: hins-sim calibrate --program tumble --noise-class board --set imu.enabled=false
TEST(CalibrationEndToEnd, TheTurntableDrawsTheModuleTheFlightFlies) {
  const Scenario s = load_scenario("seed-uncalibrated", {});
  const SensorSuite flight(s.sensors, s.seed);
  const TurntableSetup lab = load_turntable_setup("tumble", {"module.noise_class=board", "imu.enabled=false"});
  ASSERT_EQ(lab.seed, s.seed);
  const TurntableSimulator table(lab);
  double misplaced = 0;
  for (int i = 0; i < sensing::kRedundantChannels; ++i) {
    EXPECT_EQ(table.true_geometry().channels[i].rho_b_m, flight.true_geometry().channels[i].rho_b_m) << i + 1;
    EXPECT_EQ(table.true_geometry().channels[i].e_b, flight.true_geometry().channels[i].e_b) << i + 1;
    EXPECT_NEAR(table.truth().channels[i].value[calib::kBias], flight.redundant_bias_mps2(i), 1e-15) << i + 1;
    misplaced += (flight.true_geometry().channels[i].rho_b_m - flight.nominal_geometry().channels[i].rho_b_m).norm();
  }
  EXPECT_GT(misplaced / sensing::kRedundantChannels, 5e-4);  // ≈1 mm per channel: not the seed's 1.2 µm
}

TEST(CalibrationEndToEnd, TheCalibratedGeometryCutsTheAbinsRateError) {
  const std::string file = test::lab_calibration("rate").string();
  const Scenario nominal = load_scenario("seed-uncalibrated", {"scenario.duration_s=330"});
  const Scenario calibrated = load_scenario("seed-uncalibrated", {"scenario.duration_s=330", "calibration.file=" + file});
  ASSERT_TRUE(calibrated.firmware.abins.has_module_calibration);
  const FlightRateError before =
      flight_abins_rate_error(nominal.trajectory, nominal.sensors, nominal.seed, nominal.firmware.abins);
  const FlightRateError after =
      flight_abins_rate_error(calibrated.trajectory, calibrated.sensors, calibrated.seed, calibrated.firmware.abins);
  EXPECT_NEAR(before.abins_s, 317.2, 0.5);  // from 100 deg/s in the spin-up (t = 12.8 s)
  EXPECT_NEAR(after.abins_s, before.abins_s, 0.5);
  // 0.114 -> 0.0026 deg/s: what is left is the tilts' pickup of the boost (docs).
  EXPECT_GT(std::abs(before.mean_dps), 0.1);
  EXPECT_GT(std::abs(before.mean_dps), 20 * std::abs(after.mean_dps));
  EXPECT_GT(before.rms_dps, 2 * after.rms_dps);
}

// summary.json says which geometry flew: the file's, or the nominal one when none is given.
TEST(CalibrationEndToEnd, TheSummarySaysWhichCalibrationFlew) {
  const std::string file = test::lab_calibration("summary", {"--duration", "20"}).parent_path() / "calibration.toml";
  const auto flown = [](std::vector<std::string> sets, const std::string& name) {
    const fs::path out = hins::test::scratch_dir("hins_calib_e2e_summary_" + name);
    fs::remove_all(out);
    sets.push_back("scenario.duration_s=2");
    EXPECT_EQ(command_run(RunArgs{"seed-uncalibrated", out.string(), sets, std::nullopt, false}), 0);
    std::ifstream in(out / "summary.json");
    return nlohmann::json::parse(in)["abins"];
  };
  const nlohmann::json with_file = flown({"calibration.file=" + file}, "file");
  EXPECT_EQ(with_file["calibration"], "calibrated");
  EXPECT_EQ(with_file["calibration_check"], "ok");
  EXPECT_EQ(flown({}, "none")["calibration"], "nominal");
}

TEST(CalibrationEndToEnd, RefusesABadCalibrationFileNamingItAndWhy) {
  const fs::path dir = test::lab_calibration("bad", {"--duration", "20"}).parent_path();
  const std::string file = (dir / "calibration.toml").string();
  const auto refusal = [](std::vector<std::string> sets) {
    return hins::test::input_error([&] { load_scenario("seed-uncalibrated", sets); });
  };
  EXPECT_EQ(refusal({"calibration.file=" + file}), "(no error)");
  EXPECT_NE(refusal({"calibration.file=" + file, "sensors.redundant.arm_m=0.3"}).find("the module's nominal arm is 0.3"),
            std::string::npos);
  EXPECT_NE(refusal({"calibration.file=" + file, "calibration.not_before=\"2999-01-01\""}).find("(stale)"),
            std::string::npos);
  EXPECT_NE(refusal({"calibration.file=" + (dir / "none.toml").string()}).find("none.toml: cannot open"),
            std::string::npos);
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = text.find("\nbias_mps2 = ") + 1;
  text.replace(at, text.find('\n', at) - at, "bias_mps2 = 0.5");  // an edited value
  std::ofstream(dir / "edited.toml") << text;
  EXPECT_NE(refusal({"calibration.file=" + (dir / "edited.toml").string()}).find("edited.toml: key 'calibration.checksum'"),
            std::string::npos);
}

}  // namespace
}  // namespace hins::sim
