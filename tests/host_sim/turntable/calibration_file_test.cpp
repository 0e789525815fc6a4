#include "hins/sim/calibration_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hins/sim/input_error.hpp"
#include "hins/sim/turntable_simulator.hpp"
#include "turntable_test_setup.hpp"
#include "hins/test/scratch_dir.hpp"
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

calib::ModuleCalibration example() {
  const TurntableSetup s = test::program_setup("seed-simple", {"module.scale_std_ppm=300"});
  TurntableSimulator sim(s);
  calib::ModuleCalibration c = sim.truth();
  for (calib::ChannelCalibration& ch : c.channels) {
    ch.sd = ch.value.cwiseAbs() * 1e-3;
    ch.estimated = calib::kSeedParams;
  }
  calib::seal(c);
  return c;
}

const CalibrationFileInfo kInfo{"2025-03-01T12:00:00Z", "seed-simple", "test", 0.4};

std::filesystem::path written(const calib::ModuleCalibration& c, const std::string& name) {
  const std::filesystem::path file = hins::test::fresh_scratch_dir(name) / "calibration.toml";
  write_calibration_file(file, c, kInfo);
  return file;
}

TEST(TurntableCalibrationFile, RoundTripKeepsEveryValue) {
  const calib::ModuleCalibration c = example();
  const CalibrationFile back = read_calibration_file(written(c, "roundtrip"), expecting(0.4, true));
  EXPECT_EQ(calib::check(back.calibration), calib::CalibrationCheck::kOk);
  EXPECT_EQ(back.info.date, kInfo.date);
  EXPECT_EQ(back.info.program, "seed-simple");
  EXPECT_TRUE(back.calibration.has_imu);
  EXPECT_EQ(back.calibration.expansion_per_k, c.expansion_per_k);
  for (int ch = 0; ch < calib::kCalibratedChannels; ++ch) {
    EXPECT_EQ(back.calibration.channels[ch].estimated, calib::kSeedParams);
    for (int p = 0; p < calib::kParamCount; ++p) {
      const bool gyro_placement = ch >= calib::kFirstGyro && ch < calib::kFirstImuAccel && p <= calib::kDrhoZ;
      const double v = gyro_placement ? 0.0 : c.channels[ch].value[p];  // gyros have no placement
      // Degrees and ppm in the file: equal to within the unit conversion's rounding.
      EXPECT_NEAR(back.calibration.channels[ch].value[p], v, 1e-15 * std::fabs(v)) << calib::channel_name(ch) << " " << p;
    }
  }
}

std::string error_of(const std::filesystem::path& file, const CalibrationExpectations& expect = {}) {
  return hins::test::input_error([&] { read_calibration_file(file, expect); });
}

std::string text_of(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(TurntableCalibrationFile, RefusesAnEditedFile) {
  const std::filesystem::path f = written(example(), "edited");
  std::string text = text_of(f);
  const std::size_t at = text.find("bias_mps2 = ") + 12;
  text[at] = text[at] == '1' ? '2' : '1';
  std::ofstream(f) << text;
  const std::string e = error_of(f);
  EXPECT_NE(e.find("key 'calibration.checksum'"), std::string::npos) << e;
  EXPECT_NE(e.find("the file was edited or damaged"), std::string::npos) << e;
}

TEST(TurntableCalibrationFile, RefusesAMismatchingOrStaleFile) {
  const std::filesystem::path f = written(example(), "mismatch");
  EXPECT_NE(error_of(f, expecting(0.3)).find("'calibration.nominal_arm_m' = 0.4: the module's nominal arm is 0.3"),
            std::string::npos);
  EXPECT_NE(error_of(f, expecting(std::nullopt, false, "2025-06-01")).find("older than 2025-06-01 (stale)"), std::string::npos);
  calib::ModuleCalibration no_imu = example();
  no_imu.has_imu = false;
  calib::seal(no_imu);
  EXPECT_NE(error_of(written(no_imu, "noimu"), expecting(std::nullopt, true)).find("the IMU channels are needed"), std::string::npos);
}

TEST(TurntableCalibrationFile, RefusesMalformedFilesWithOneLine) {
  const std::filesystem::path dir = hins::test::fresh_scratch_dir("malformed");
  const struct {
    std::string text, expected;
  } cases[] = {
      {"[calibration\n", "calibration.toml:1"},
      {"[calibration]\nformat = 1\n", "missing key 'calibration.checksum'"},
      {"[calibration]\nchecksum = \"crc32:00000000\"\nformat = 2\n", "this build reads format 1"},
  };
  for (const auto& c : cases) {
    std::ofstream(dir / "calibration.toml") << c.text;
    const std::string e = error_of(dir / "calibration.toml");
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace hins::sim

namespace hins::sim {
namespace {

TEST(TurntableCalibrationFile, TriadFormIsTheSimulatedTriadsErrors) {
  // The IMU channels' truth converted back to out = diag(1 + sf)(I + M)·in: the drawn triad.
  const TurntableSetup s = test::program_setup("seed-simple", {});
  TurntableSimulator sim(s);
  for (const auto& [first, truth] : {std::pair{calib::kFirstGyro, &sim.true_gyro_errors()},
                                     std::pair{calib::kFirstImuAccel, &sim.true_accel_errors()}}) {
    const TriadForm t = triad_form(sim.truth(), first);
    EXPECT_LT((t.scale_factor - truth->scale_factor).norm(), 1e-15);
    EXPECT_LT((t.misalignment - truth->misalignment).norm(), 1e-15);
    EXPECT_GT(truth->misalignment.norm(), 1e-4);
  }
  // A rigid small rotation θ of the triad: M = −[θ]×, and the rotation is θ.
  calib::ModuleCalibration c;
  const Eigen::Vector3d theta(1e-3, -2e-3, 3e-3);
  Eigen::Matrix3d R;
  R << 1, theta.z(), -theta.y(), -theta.z(), 1, theta.x(), theta.y(), -theta.x(), 1;  // I − [θ]×
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = R.row(i).transpose();
    const calib::AxisTiltFrame f = calib::axis_tilt_frame(Eigen::Vector3d::Unit(i));
    c.channels[calib::kFirstGyro + i].value[calib::kDlambda] = std::asin(-v.normalized().dot(f.u));
    c.channels[calib::kFirstGyro + i].value[calib::kDmu] = std::atan2(v.dot(f.w), v[i]);
    c.channels[calib::kFirstGyro + i].value[calib::kScale] = v.norm() - 1;
  }
  EXPECT_LT((triad_form(c, calib::kFirstGyro).rotation_rad - theta).norm(), 1e-15);
}

}  // namespace
}  // namespace hins::sim
