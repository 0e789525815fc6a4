// Configuration checks: the seed layout passes; each rule fails on its own, naming the channel.
#include <cctype>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "hins/abins/abins_calibration.hpp"
#include "hins/abins/abins_geometry.hpp"
#include "hins/abins/hybrid_rate_switch.hpp"
#include "hins/sim/redundant_geometry.hpp"

namespace hins::abins {
namespace {

using Eigen::Vector3d;

TEST(AbinsGeometryCheck, SeedLayoutPassesAndArmsAreTheDistances) {
  const AbinsGeometry g = seed_geometry(0.4);
  EXPECT_TRUE(check_geometry(g).ok());
  for (const double r : arms_of(g).r_m) EXPECT_DOUBLE_EQ(r, 0.4);
}

TEST(AbinsGeometryCheck, SeedLayoutMatchesTheSimulatorsIndependentLayout) {
  const AbinsGeometry g = seed_geometry(0.4);
  const sim::RedundantGeometry s = sim::seed_nominal_geometry(0.4);
  for (int k = 0; k < kChannels; ++k) {
    EXPECT_EQ(g.ch[k].rho_b_m, s.channels[k].rho_b_m) << "channel " << k + 1;
    EXPECT_EQ(g.ch[k].e_b, s.channels[k].e_b) << "channel " << k + 1;
  }
}

TEST(AbinsGeometryCheck, UnequalArmsAndNegativeCrossArmsAreAllowed) {
  AbinsGeometry g = seed_geometry(0.4);
  g.ch[0].rho_b_m *= 0.7;
  g.ch[4].rho_b_m *= 1.3;
  g.ch[6].rho_b_m = {-0.25, 0, 0};
  ASSERT_TRUE(check_geometry(g).ok());
  EXPECT_DOUBLE_EQ(arms_of(g).r_m[0], 0.28);
  EXPECT_DOUBLE_EQ(arms_of(g).r_m[4], 0.52);
  EXPECT_DOUBLE_EQ(arms_of(g).r_m[6], -0.25);
}

TEST(AbinsGeometryCheck, MisalignmentBelowTheLayoutToleranceIsACalibrationMatter) {
  AbinsGeometry g = seed_geometry(0.4);
  g.ch[2].e_b = Vector3d(5e-4, 0, 1).normalized();
  g.ch[7].rho_b_m = {3e-4, 0.4, 0};
  EXPECT_TRUE(check_geometry(g).ok());
}

struct BrokenLayout {
  const char* what;
  int channel;  // 1..9
  AbinsChannel replacement;
  AbinsRule rule;
};

// What gtest prints for a case (its ctest listing shows it): what is broken.
void PrintTo(const BrokenLayout& b, std::ostream* os) { *os << b.what; }

class AbinsGeometryRule : public ::testing::TestWithParam<BrokenLayout> {};

TEST_P(AbinsGeometryRule, IsReportedWithItsChannel) {
  const BrokenLayout& b = GetParam();
  AbinsGeometry g = seed_geometry(0.4);
  g.ch[b.channel - 1] = b.replacement;
  const AbinsCheck c = check_geometry(g);
  EXPECT_EQ(c.rule, b.rule) << b.what << ": got " << to_string(c.rule);
  EXPECT_EQ(c.channel, b.channel) << b.what;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
INSTANTIATE_TEST_SUITE_P(
    EachRule, AbinsGeometryRule,
    ::testing::Values(
        BrokenLayout{"rho not finite", 9, {{0, 0, kNaN}, {1, 0, 0}}, AbinsRule::non_finite},
        BrokenLayout{"axis not unit", 1, {{0.4, 0, 0}, {2, 0, 0}}, AbinsRule::axis_not_unit},
        BrokenLayout{"ch2 sensing along x", 2, {{0.4, 0, 0}, {1, 0, 0}}, AbinsRule::axis_not_body_axis},
        BrokenLayout{"ch5 not opposite ch2", 5, {{0, 0.4, 0}, {0, 1, 0}}, AbinsRule::pair_not_opposite},
        BrokenLayout{"ch3 axis across its arm", 3, {{0.4, 0, 0}, {0, 0, 1}}, AbinsRule::axis_not_along_arm},
        BrokenLayout{"ch4 pointing at O", 4, {{0.4, 0, 0}, {-1, 0, 0}}, AbinsRule::axis_not_along_arm},
        BrokenLayout{"ch6 at O", 6, {{0, 0, 0}, {0, 0, -1}}, AbinsRule::arm_too_short},
        BrokenLayout{"ch7 sensing along z", 7, {{0.4, 0, 0}, {0, 0, 1}}, AbinsRule::cross_axis_wrong},
        BrokenLayout{"ch8 on the x axis", 8, {{0.4, 0, 0}, {0, 0, 1}}, AbinsRule::cross_arm_wrong},
        BrokenLayout{"ch9 off its axis", 9, {{0.05, 0, 0.4}, {1, 0, 0}}, AbinsRule::cross_arm_wrong},
        BrokenLayout{"ch9 at O", 9, {{0, 0, 0}, {1, 0, 0}}, AbinsRule::arm_too_short}),
    // ctest lists each case by what is broken ("ch6_at_O"), not by the bytes of its parameter.
    [](const ::testing::TestParamInfo<BrokenLayout>& p) {
      std::string name = p.param.what;
      for (char& c : name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
      }
      return name;
    });

TEST(AbinsGeometryCheck, FirstBrokenChannelWins) {
  AbinsGeometry g = seed_geometry(0.4);
  g.ch[7].e_b = {1, 0, 0};
  g.ch[3].e_b = {0, 1, 0};
  EXPECT_EQ(check_geometry(g).channel, 4);
}

TEST(AbinsCalibrationCheck, RulesNameTheChannel) {
  AbinsCalibration c;
  EXPECT_TRUE(check_calibration(c).ok());
  c.scale_factor[5] = 0.6;
  EXPECT_EQ(check_calibration(c).rule, AbinsRule::scale_factor_invalid);
  EXPECT_EQ(check_calibration(c).channel, 6);
  c.scale_factor[5] = 0;
  c.bias_mps2[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_calibration(c).rule, AbinsRule::non_finite);
  EXPECT_EQ(check_calibration(c).channel, 3);
}

TEST(AbinsCalibration, InvertsTheChannelModel) {
  AbinsCalibration c;
  ChannelArray truth, raw;
  for (int k = 0; k < kChannels; ++k) {
    c.bias_mps2[k] = 1e-3 * (k - 4);
    c.scale_factor[k] = 2e-4 * (k + 1);
    truth[k] = 3.0 - 0.7 * k;
    raw[k] = (1 + c.scale_factor[k]) * truth[k] + c.bias_mps2[k];
  }
  const ChannelArray a = calibrated(c, raw);
  for (int k = 0; k < kChannels; ++k) EXPECT_NEAR(a[k], truth[k], 1e-15);
}

TEST(AbinsConfigCheck, SwitchParametersAreCheckedBeforeTheGeometry) {
  AbinsConfig c;
  EXPECT_TRUE(check_config(c).ok());
  c.geometry.ch[0].e_b = {0, 1, 0};
  EXPECT_EQ(check_config(c).rule, AbinsRule::axis_not_body_axis);
  c.switch_dps = 0;
  EXPECT_EQ(check_config(c).rule, AbinsRule::switch_invalid);
  EXPECT_EQ(check_config(c).channel, 0);
  c = AbinsConfig{};
  c.hysteresis_dps = 100;
  EXPECT_EQ(check_config(c).rule, AbinsRule::hysteresis_invalid);
  c = AbinsConfig{};
  c.min_dwell_s = -1;
  EXPECT_EQ(check_config(c).rule, AbinsRule::dwell_invalid);
  c = AbinsConfig{};
  c.gyro_range_dps = 50;
  EXPECT_EQ(check_config(c).rule, AbinsRule::gyro_range_invalid);
  c = AbinsConfig{};
  c.calibration.scale_factor[8] = -0.9;
  EXPECT_EQ(check_config(c).rule, AbinsRule::scale_factor_invalid);
  EXPECT_EQ(check_config(c).channel, 9);
}

TEST(AbinsCheck, EveryRuleHasItsOwnSentence) {
  for (int r = 1; r <= static_cast<int>(AbinsRule::gyro_range_invalid); ++r) {
    const std::string s = to_string(static_cast<AbinsRule>(r));
    EXPECT_NE(s, "unknown rule");
    EXPECT_NE(s, to_string(static_cast<AbinsRule>(r - 1)));
  }
}

}  // namespace
}  // namespace hins::abins
