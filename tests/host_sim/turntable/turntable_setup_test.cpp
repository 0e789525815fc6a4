#include "hins/sim/turntable_setup.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "hins/sim/input_error.hpp"
#include "turntable_test_setup.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TurntableProgram, BuiltInProgramsKeepTheComparisonRules) {
  for (const char* name : {"seed-simple", "tumble"}) {
    const TurntableSetup s = load_turntable_setup(name);
    EXPECT_EQ(s.program.name, name);
    EXPECT_DOUBLE_EQ(s.table.sample_rate_hz, 100.0);
    for (const AxisPeaks& p : s.program.peaks()) {
      EXPECT_LE(p.rate_radps, 300 * kDeg);
      EXPECT_LE(p.accel_radps2, 500 * kDeg);
    }
  }
  bool listed = false;
  for (const auto& [name, description] : list_programs()) listed = listed || (name == "tumble" && !description.empty());
  EXPECT_TRUE(listed);
}

TEST(TurntableProgram, SeedSimpleIsTheSeedsMotion) {
  // Oscillation of constant amplitude and frequency about the vertical outer axis, constant
  // rates about the two others.
  const TurntableSetup s = load_turntable_setup("seed-simple");
  const AxisProgram& outer = s.program.axes[calib::kOuter];
  ASSERT_EQ(outer.sinusoids.size(), 1u);
  EXPECT_EQ(outer.rate_radps, 0.0);
  for (int a : {calib::kMiddle, calib::kInner}) {
    EXPECT_TRUE(s.program.axes[a].sinusoids.empty());
    EXPECT_NE(s.program.axes[a].rate_radps, 0.0);
  }
  // The motion evaluates as written: angle, rate and acceleration of the outer oscillation.
  const Sinusoid& o = outer.sinusoids[0];
  const double t = 0.77, w = 2 * std::numbers::pi * o.frequency_hz;
  const calib::TableMotion m = s.program.at(t);
  EXPECT_NEAR(m.angle_rad[calib::kOuter], o.amplitude_rad * std::sin(w * t), 1e-15);
  EXPECT_NEAR(m.rate_radps[calib::kOuter], o.amplitude_rad * w * std::cos(w * t), 1e-15);
  EXPECT_NEAR(m.accel_radps2[calib::kOuter], -o.amplitude_rad * w * w * std::sin(w * t), 1e-14);
  EXPECT_NEAR(m.angle_rad[calib::kInner], s.program.axes[calib::kInner].rate_radps * t, 1e-15);
}

std::string error_of(const std::string& toml, const std::vector<std::string>& sets = {}) {
  const std::filesystem::path file = hins::test::fresh_scratch_dir("setup") / "bad.toml";
  std::ofstream(file) << toml;
  return hins::test::input_error([&] { load_turntable_setup(file.string(), sets); });
}

TEST(TurntableProgram, BadProgramFilesGiveOneInputErrorLine) {
  const struct {
    std::string toml, expected;
    std::vector<std::string> sets;
  } cases[] = {
      {"[program]\nduration_s = 10\n[inner]\nrate_dsp = 30\n", "unknown key 'inner.rate_dsp'", {}},
      {"[program]\nduration_s = -1\n", "key 'program.duration_s' = -1: must be in [1,", {}},
      {"[outer]\namplitude_deg = [10, 20]\nfrequency_hz = [0.5]\n", "'outer.frequency_hz' = [0.5]: must have exactly 2 elements", {}},
      {"[inner]\nrate_dps = 400\n", "the inner axis reaches a rate of (deg/s) 400", {}},
      {"[outer]\namplitude_deg = [10]\nfrequency_hz = [1.5]\n", "the outer axis reaches an angular acceleration", {}},
      {"[module]\nnoise_class = \"loud\"\n", "key 'module.noise_class' = \"loud\": must be one of", {}},
      {"[program\n", "bad.toml:1", {}},
      {"[program]\n", "--set table.lat_deg=95", {"table.lat_deg=95"}},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.toml, c.sets);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  try {
    load_turntable_setup("no-such-program");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("known: seed-simple, single-axis, tumble"), std::string::npos) << e.what();
  }
}

TEST(TurntableProgram, NoiseClassesAreTheSeedsTable1Columns) {
  EXPECT_EQ(noise_class_sd_mps2("low"), 0.03);
  EXPECT_EQ(noise_class_sd_mps2("medium"), 0.003);
  EXPECT_EQ(noise_class_sd_mps2("high"), 0.0003);
  const TurntableSetup s = load_turntable_setup("seed-simple", {"module.noise_class=high"});
  EXPECT_NEAR(channel_noise_sd(s, 0), 0.0003, 1e-18);
  EXPECT_NEAR(channel_noise_sd(s, calib::kFirstGyro), s.imu.gyro.noise_density * 10, 1e-18);
}

}  // namespace
}  // namespace hins::sim
