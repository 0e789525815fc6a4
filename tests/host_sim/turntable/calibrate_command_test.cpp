#include "hins/sim/calibrate_command.hpp"

#include <gtest/gtest.h>

#include "hins/sim/calibration_file.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/input_error.hpp"
#include "turntable_test_setup.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/sim/usage_error.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim {
namespace {

inline CalibrationExpectations expecting(std::optional<double> arm, bool imu = false,
                                         std::optional<std::string> not_before = std::nullopt) {
  CalibrationExpectations e;
  e.nominal_arm_m = arm;
  e.need_imu = imu;
  e.not_before = not_before;
  return e;
}

TEST(TurntableCommand, SimulatesCalibratesAndWritesWhatTheReadersAccept) {
  const std::filesystem::path dir = hins::test::fresh_scratch_dir("command") / "run";
  testing::internal::CaptureStdout();
  EXPECT_EQ(command_calibrate({"--program", "seed-simple", "--duration", "10", "--noise-class", "medium", "--seed", "3",
                               "--out", dir.string()}),
            0);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_NE(printed.find("calibrated 1000 samples of program 'seed-simple'"), std::string::npos) << printed;
  const CalibrationFile cal = read_calibration_file(dir / "calibration.toml", expecting(0.4, true));
  const CalibrationFile truth = read_calibration_file(dir / "truth.toml");
  EXPECT_EQ(cal.info.source, "simulation, seed 3");
  // Medium noise for 10 s: within a few σ of the truth.
  const calib::ChannelCalibration& a1 = cal.calibration.channels[0];
  EXPECT_LT((a1.value.head<3>() - truth.calibration.channels[0].value.head<3>()).norm(), 5 * a1.sd.head<3>().norm());
  const CsvTable conv = read_csv(dir / "convergence.csv",
                                 {"elapsed_s", "drho_x_m", "drho_y_m", "drho_z_m", "dlambda_deg", "dmu_deg", "bias", "scale_ppm",
                                  "temp_coeff", "sd_drho_x_m", "sd_drho_y_m", "sd_drho_z_m", "sd_dlambda_deg", "sd_dmu_deg",
                                  "sd_bias", "sd_scale_ppm", "sd_temp_coeff", "err_drho_m", "err_alpha_deg", "channel"},
                                 {}, true);
  EXPECT_EQ(conv.rows.size(), 10u * calib::kCalibratedChannels);
  EXPECT_EQ(conv.text_column.front(), "a1");

  // The recorded log gives the same calibration.
  const std::filesystem::path again = dir.parent_path() / "from-log";
  testing::internal::CaptureStdout();
  EXPECT_EQ(command_calibrate({"--log", (dir / "turntable.csv").string(), "--program", "seed-simple", "--out", again.string()}), 0);
  testing::internal::GetCapturedStdout();
  const CalibrationFile from_log = read_calibration_file(again / "calibration.toml");
  for (int c = 0; c < calib::kCalibratedChannels; ++c)
    EXPECT_EQ(from_log.calibration.channels[c].value, cal.calibration.channels[c].value) << calib::channel_name(c);
  EXPECT_EQ(from_log.info.source, "log " + (dir / "turntable.csv").string());
}

// The one-line message of a bad command line (UsageError) or bad input (InputError).
std::string error_of(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  std::string message;
  try {
    message = hins::test::input_error([&] { command_calibrate(args); });
  } catch (const UsageError& e) {
    message = e.what();
  }
  testing::internal::GetCapturedStdout();
  return message;
}

TEST(TurntableCommand, RefusesAProgramThatCannotSeeAndBadArguments) {
  const std::string out = (hins::test::fresh_scratch_dir("refused") / "x").string();
  const struct {
    std::vector<std::string> args;
    std::string expected;
  } cases[] = {
      {{"--program", "single-axis", "--duration", "10", "--out", out}, "program 'single-axis' cannot see"},
      {{"--program", "seed-simple"}, "calibrate: --out DIR is missing"},
      {{"--out", out}, "calibrate: give exactly one --program NAME|FILE"},
      {{"--program", "seed-simple", "--out", out, "--seed", "x"}, "--seed: x: expected a non-negative integer"},
      {{"--program", "seed-simple", "--out", out, "--noise-class", "loud"}, "--noise-class: loud not in {low,medium,high,board}"},
      {{"--table1", "--log", "f"}, "calibrate: --log excludes --table1"},
      {{"--program", "seed-simple", "--frobnicate"}, "calibrate: The following argument was not expected: --frobnicate"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.args);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(TurntableCommand, HelpListsTheOptionsAndTheForms) {
  try {
    command_calibrate({"--help"});
    FAIL() << "no help";
  } catch (const HelpRequested& h) {
    const std::string printed = h.what();
    EXPECT_NE(printed.find("Usage: hins-sim calibrate [OPTIONS]"), std::string::npos) << printed;
    EXPECT_NE(printed.find("hins-sim calibrate --program NAME|FILE --out DIR"), std::string::npos) << printed;
  }
  EXPECT_NE(std::string(calibrate_usage()).find("--table1"), std::string::npos);
}

TEST(TurntableCommand, PrintsTheObservabilityOfAProgram) {
  testing::internal::CaptureStdout();
  EXPECT_EQ(command_calibrate({"--observability", "--program", "single-axis", "--duration", "10"}), 0);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_NE(printed.find("program 'single-axis', 10 s"), std::string::npos) << printed;
  EXPECT_NE(printed.find("cannot see"), std::string::npos) << printed;
}

}  // namespace
}  // namespace hins::sim
