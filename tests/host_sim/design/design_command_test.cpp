// hins-sim design: options, what it prints and writes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hins/sim/design_command.hpp"
#include "hins/sim/design_plots.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/sim/usage_error.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The UsageError's message for a bad command line ("(no error)" if it is accepted).
std::string error_of(const std::vector<std::string>& args) {
  try {
    parse_design_args(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AbinsDesignCommand, BadCommandLineIsOneLineNamingTheOption) {
  EXPECT_EQ(error_of({"--rho", "0.4", "--accel-error", "5e-5", "--bogus"}),
            "design: The following argument was not expected: --bogus");
  EXPECT_EQ(error_of({"--accel-error", "5e-5"}), "design: --rho is required");
  EXPECT_EQ(error_of({"--rho", "0.4"}), "design: --accel-error is required");
  EXPECT_EQ(error_of({"--rho", "-1", "--accel-error", "5e-5"}), "design: --rho -1: must be a finite number > 0");
  EXPECT_EQ(error_of({"--rho", "0.4", "--accel-error", "5e-5", "--omega", "100,x"}),
            "design: --omega x: must be a finite number > 0");
  EXPECT_EQ(error_of({"--rho", "0.4", "--accel-error", "5e-5", "--monte-carlo", "0"}),
            "design: --monte-carlo 0: must be an integer >= 1");
  EXPECT_EQ(error_of({"--rho", "0.4", "--accel-error", "5e-5", "--monte-carlo", "100001"}),
            "design: --monte-carlo 100001: must be <= 100000");
  EXPECT_EQ(error_of({"--rho", "0.4", "--accel-error"}), "design: --accel-error: 1 required TEXT missing");
  EXPECT_THROW(command_design({"--rho", "0.4"}), UsageError);
}

TEST(AbinsDesignCommand, HelpIsTheOptionsText) {
  try {
    parse_design_args({"--help"});
    FAIL() << "no help";
  } catch (const HelpRequested& h) {
    EXPECT_NE(std::string(h.what()).find("--accel-error"), std::string::npos) << h.what();
  }
}

TEST(AbinsDesignCommand, RatesComeRepeatedOrAsListsWithDefaultsOtherwise) {
  const DesignArgs a = parse_design_args({"--rho", "0.4", "--accel-error", "5e-5", "--omega", "100,360", "--omega", "720"});
  EXPECT_EQ(a.omegas_dps, (std::vector<double>{100, 360, 720}));
  EXPECT_EQ(parse_design_args({"--rho", "0.4", "--accel-error", "5e-5"}).omegas_dps,
            (std::vector<double>{100, 360, 720, 1080, 1800}));
}

TEST(AbinsDesignCommand, JsonCarriesTheClosedForms) {
  const DesignReport r = design_report(parse_design_args(
      {"--rho", "0.4", "--accel-error", "4.9e-5", "--omega", "360", "--eta", "1.2e-6", "--epsilon", "2e-6", "--domega", "36"}));
  const nlohmann::ordered_json j = design_json(r);
  const double R = 0.4, da = 4.9e-5, w = 360 * kDeg;
  EXPECT_DOUBLE_EQ(j["optimal_error_radps"].get<double>(), std::sqrt(3 * da / (4 * R)));
  EXPECT_DOUBLE_EQ(j["lowest_effective_rate_radps"].get<double>(), std::sqrt(3 * da / R));
  const auto& row = j["rates"][0];
  EXPECT_DOUBLE_EQ(row["eq9_radps"].get<double>(), 3 * da / (2 * w * R));
  EXPECT_DOUBLE_EQ(row["eq8_pair_radps"].get<double>(), 3 * da / (4 * w * R));
  EXPECT_DOUBLE_EQ(row["hybrid_bound_radps"].get<double>(), da / (2 * w * R));
  EXPECT_DOUBLE_EQ(row["fig5_requirement"][3]["accel_mps2"].get<double>(), 2 * w * R / 3 * (w / 2));
  const double c_eps = (9.80665 + 2 * R * w * w + R * 36 * kDeg) * std::sqrt(2.0), c_eta = 2 * w * w + 36 * kDeg;
  EXPECT_NEAR(row["eq10"]["c_epsilon"].get<double>(), c_eps, 1e-12);
  EXPECT_NEAR(row["eq10"]["bound_mps2"].get<double>(), c_eps * 2e-6 + c_eta * 1.2e-6, 1e-18);
  EXPECT_NEAR(row["range_use"]["ADXL355"].get<double>(), R * w * w / (8 * 9.80665), 1e-12);
  EXPECT_TRUE(row["in_region"].get<bool>());
  EXPECT_FALSE(j.contains("monte_carlo"));
}

TEST(AbinsDesignCommand, TextNamesEachEquationAndFlagsTheChipsOutOfRange) {
  const std::string t = design_text(design_report(parse_design_args({"--rho", "0.4", "--accel-error", "4.9e-5", "--eta", "1e-6"})));
  for (const char* s : {"eq. (9)", "Omega_minmin", "eq. (8), pair baseline 2R", "Fig. 5", "eq. (10)", "ADXL355", "ADXL357"})
    EXPECT_NE(t.find(s), std::string::npos) << s;
  // In the range table, 360 deg/s (2 g) fits both chips; 1800 deg/s (40 g) neither within 80 %.
  const std::size_t table = t.find("accelerometer range");
  ASSERT_NE(table, std::string::npos);
  const auto line_of = [&](const std::string& rate) {
    const std::size_t b = t.find(rate, table);
    return b == std::string::npos ? std::string() : t.substr(b, t.find('\n', b) - b);
  };
  EXPECT_EQ(line_of("360.0").find("NO"), std::string::npos) << line_of("360.0");
  const std::string fast = line_of("1800.0");
  ASSERT_FALSE(fast.empty());
  EXPECT_NE(fast.find("NO"), fast.rfind("NO")) << fast;  // twice
}

TEST(AbinsDesignPlots, WritesFigures4And5AsPng) {
  const std::filesystem::path dir = hins::test::scratch_dir("hins_design_plots_test");
  std::filesystem::remove_all(dir);
  write_design_plots(design_report(parse_design_args({"--rho", "0.4", "--accel-error", "4.9e-5"})), dir);
  for (const char* name : {"fig4_effective_region.png", "fig5_accel_requirement.png"}) {
    std::ifstream in(dir / name, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;
    EXPECT_GT(std::filesystem::file_size(dir / name), 10000u) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "design_plots.gp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hins::sim
