#include "hins/sim/sensor_suite.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hins/sim/accelerometer_at_point.hpp"
#include "synthetic_interval.hpp"

namespace hins::sim {
namespace {

constexpr double kSpin = 2 * std::numbers::pi;  // 360 deg/s

SensorSuiteConfig exact_config() {
  SensorSuiteConfig c;
  c.exact = true;
  return c;
}

TEST(SensorSuite, ExactModeGivesTheIntervalAverageOfTheTruth) {
  SensorSuite suite(exact_config(), 1);
  const TruthInterval iv = test::arbitrary_interval();
  const sensing::CycleSample s = suite.measure(iv, 1'010'000);
  Eigen::Vector3d rate = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    rate += iv.weights[k] * iv.nodes[k].omega_ib_b_radps;
    force += iv.weights[k] * iv.nodes[k].f_b_mps2;
  }
  EXPECT_EQ(s.t_us, 1'010'000);
  EXPECT_EQ(s.dt_us, 10'000);
  EXPECT_EQ(s.health, 0u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(s.gyro_radps[j], rate[j]);
    EXPECT_DOUBLE_EQ(s.acc_mps2[j], force[j]);
  }
  for (int i = 0; i < 9; ++i) {
    const RedundantChannel& c = suite.nominal_geometry().channels[i];
    double a = 0;
    for (int k = 0; k < 3; ++k) {
      const TruthPoint& p = iv.nodes[k];
      a += iv.weights[k] * specific_force_along(c.rho_b_m, c.e_b, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
    }
    EXPECT_DOUBLE_EQ(s.a_mps2[i], a) << "channel " << i + 1;
    EXPECT_EQ(suite.true_geometry().channels[i].e_b, c.e_b);
    EXPECT_EQ(suite.true_geometry().channels[i].rho_b_m, c.rho_b_m);
  }
}

TEST(SensorSuite, ExactModeAveragesTheTriadAtItsPosition) {
  SensorSuiteConfig c = exact_config();
  c.accel.position_b_m = {0.05, -0.02, 0.1};
  SensorSuite suite(c, 1);
  const TruthInterval iv = test::arbitrary_interval();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const TruthPoint& p = iv.nodes[k];
    force += iv.weights[k] * specific_force_at(c.accel.position_b_m, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
  }
  EXPECT_LT((suite.measure(iv, 0).acc_mps2 - force).norm(), 1e-13);
}

TEST(SensorSuite, RedundantChannelsSenseEq1AtTheTrueGeometry) {
  SensorSuiteConfig c;
  c.redundant.channel = ChannelErrors{};
  c.redundant.placement_error_rel = 0;
  c.redundant.axis_error_rad = 0;
  c.redundant.fixed_errors[6] = {{0, 1e-4, 0}, 1e-3, 0};  // ch7: 0.1 mm and 1 mrad
  SensorSuite suite(c, 2);
  const TruthInterval iv = test::arbitrary_interval();
  const RedundantChannel& t = suite.true_geometry().channels[6];
  const RedundantChannel& n = suite.nominal_geometry().channels[6];
  double at_true = 0, at_nominal = 0;
  for (int k = 0; k < 3; ++k) {
    const TruthPoint& p = iv.nodes[k];
    at_true += iv.weights[k] * specific_force_along(t.rho_b_m, t.e_b, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
    at_nominal += iv.weights[k] * specific_force_along(n.rho_b_m, n.e_b, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
  }
  const double a7 = suite.measure(iv, 0).a_mps2[6];
  EXPECT_DOUBLE_EQ(a7, at_true);
  EXPECT_GT(std::abs(a7 - at_nominal), 1e-3);
}

TEST(SensorSuite, ReferenceBoardRedundantChannelsSaturateAbove800DegPerSecond) {
  // ±8 g at 0.4 m (HIGH-SPIN item 7): ch2 sees -rho ω².
  SensorSuite suite(SensorSuiteConfig{}, 3);
  const sensing::CycleSample at360 = suite.measure(test::steady_interval(0, {kSpin, 0, 0}, {0, 0, 0}), 10'000);
  EXPECT_EQ(at360.health & sensing::kRedundantSaturated, 0u);
  EXPECT_NEAR(at360.a_mps2[1], -0.4 * kSpin * kSpin, 0.02);
  const double w900 = 900 * std::numbers::pi / 180;
  const sensing::CycleSample at900 = suite.measure(test::steady_interval(0.01, {w900, 0, 0}, {0, 0, 0}), 20'000);
  EXPECT_NE(at900.health & sensing::kRedundantSaturated, 0u);
  EXPECT_EQ(at900.health & sensing::kImuSaturated, 0u);
  EXPECT_NEAR(at900.a_mps2[1], -8 * 9.80665, 1e-3);
}

TEST(SensorSuite, GyroBeyondItsRangeFlagsTheImuAndThatAxis) {
  SensorSuite suite(SensorSuiteConfig{}, 3);
  const double w = 2100 * std::numbers::pi / 180;
  const sensing::CycleSample s = suite.measure(test::steady_interval(0, {0, 0, w}, {0, 0, -9.8}), 10'000);
  EXPECT_NE(s.health & sensing::kImuSaturated, 0u);
  EXPECT_EQ(s.saturated & sensing::kSaturatedImuMask, sensing::saturated_gyro(2));  // (a1, a2, a4, a5 clip too)
}

TEST(SensorSuite, OneChannelsRangeOverrideSaturatesThatChannelOnly) {
  // a2 as a ±1 g part: at 360 deg/s it reads -rho ω² = -1.6 g and clips; a3 (same |rho ω²|
  // along z) stays at ±8 g and does not.
  SensorSuiteConfig c;
  c.redundant.range_override_mps2[1] = 9.80665;
  SensorSuite suite(c, 3);
  const sensing::CycleSample s = suite.measure(test::steady_interval(0, {kSpin, 0, 0}, {0, 0, 0}), 10'000);
  EXPECT_EQ(s.saturated, sensing::saturated_channel(1));
  EXPECT_NE(s.health & sensing::kRedundantSaturated, 0u);
  EXPECT_NEAR(s.a_mps2[1], -9.80665, 1e-4);
  EXPECT_NEAR(s.a_mps2[2], -0.4 * kSpin * kSpin, 0.02);
}

TEST(SensorSuite, ReferenceXGyroReadsTheSpinWithItsScaleFactor) {
  // 0.1 % of 360 deg/s = 0.36 deg/s: the error that makes a standard INS lose roll.
  SensorSuite suite(SensorSuiteConfig{}, 5);
  double sum = 0;
  for (int k = 0; k < 1000; ++k)
    sum += suite.measure(test::steady_interval(0.01 * k, {kSpin, 0, 0}, {0, 0, -9.8}), 10'000 * (k + 1)).gyro_radps.x();
  EXPECT_NEAR((sum / 1000 - kSpin) * 180 / std::numbers::pi, 0.36, 0.01);
}

TEST(SensorSuite, ExposesTheTrueBiasesItApplies) {
  SensorSuiteConfig c;
  c.gyro = GyroErrors{};
  c.gyro.bias = {1e-4, -2e-4, 0};
  c.gyro.noise_density = 0;
  c.gyro.instability_std = 0;
  c.gyro.bits = 0;
  c.gyro.scale_factor.setZero();
  SensorSuite suite(c, 11);
  const Eigen::Vector3d w(0.1, 0.2, -0.3);
  const sensing::CycleSample s = suite.measure(test::steady_interval(0, w, {0, 0, -9.8}), 10'000);
  EXPECT_LT((s.gyro_radps - w - suite.gyro_bias_radps()).norm(), 1e-15);  // mean of 10 chip samples
  EXPECT_EQ(suite.gyro_bias_radps(), c.gyro.bias);
  EXPECT_NE(suite.redundant_bias_mps2(0), suite.redundant_bias_mps2(1));  // 5 µg turn-on, per channel
  EXPECT_LT(std::abs(suite.redundant_bias_mps2(0)), 5 * 5 * 9.80665e-6);
  SensorSuite exact(exact_config(), 11);
  EXPECT_EQ(exact.accel_bias_mps2(), Eigen::Vector3d::Zero());
  EXPECT_EQ(exact.redundant_bias_mps2(8), 0.0);
}

// One run of cycles with the truth at rest, then spinning; every output recorded.
struct Recording {
  std::vector<sensing::CycleSample> samples;
  std::vector<sensing::AltSample> alt;
  std::vector<sensing::GnssFix> gnss;
};

Recording record(const SensorSuiteConfig& c, std::uint64_t seed, int cycles = 300) {
  SensorSuite suite(c, seed);
  Recording r;
  for (int k = 0; k < cycles; ++k) {
    TruthInterval iv = test::arbitrary_interval(0.01 * k);
    r.samples.push_back(suite.measure(iv, 10'000 * (k + 1)));
    TruthPoint p = iv.end;
    p.lat_rad = 0.8;
    p.h_m = 100 + k;
    sensing::AltSample a;
    if (suite.altimeter(p, 10'000 * (k + 1), a)) r.alt.push_back(a);
    sensing::GnssFix g;
    if (suite.gnss(p, 10'000 * (k + 1), g)) r.gnss.push_back(g);
  }
  return r;
}

bool same_imu(const sensing::CycleSample& a, const sensing::CycleSample& b) {
  return a.gyro_radps == b.gyro_radps && a.acc_mps2 == b.acc_mps2;
}

TEST(SensorSuite, SameSeedRepeatsEveryOutputBitExactly) {
  const Recording a = record(SensorSuiteConfig{}, 42), b = record(SensorSuiteConfig{}, 42);
  ASSERT_EQ(a.alt.size(), b.alt.size());
  ASSERT_EQ(a.gnss.size(), b.gnss.size());
  ASSERT_EQ(a.gnss.size(), 3u);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_TRUE(same_imu(a.samples[k], b.samples[k]));
    ASSERT_EQ(a.samples[k].a_mps2, b.samples[k].a_mps2);
    ASSERT_EQ(a.samples[k].health, b.samples[k].health);
  }
  for (std::size_t k = 0; k < a.alt.size(); ++k) ASSERT_EQ(a.alt[k].h_m, b.alt[k].h_m);
  for (std::size_t k = 0; k < a.gnss.size(); ++k) {
    ASSERT_EQ(a.gnss[k].lat_rad, b.gnss[k].lat_rad);
    ASSERT_EQ(a.gnss[k].v_ned_mps, b.gnss[k].v_ned_mps);
  }
}

TEST(SensorSuite, DifferentSeedGivesDifferentNoiseAndGeometry) {
  const Recording a = record(SensorSuiteConfig{}, 42, 10), b = record(SensorSuiteConfig{}, 43, 10);
  EXPECT_FALSE(same_imu(a.samples[5], b.samples[5]));
  EXPECT_NE(a.samples[5].a_mps2, b.samples[5].a_mps2);
  EXPECT_NE(a.alt[0].h_m, b.alt[0].h_m);
  EXPECT_NE(SensorSuite(SensorSuiteConfig{}, 42).true_geometry().channels[0].rho_b_m,
            SensorSuite(SensorSuiteConfig{}, 43).true_geometry().channels[0].rho_b_m);
}

TEST(SensorSuite, ChangingOneModelLeavesTheOthersNoiseUnchanged) {
  SensorSuiteConfig changed;
  changed.gnss.pos_white_std_ned_m *= 3;
  changed.gnss.outlier_probability = 0.5;
  changed.alt.noise_std_m = 2;
  changed.redundant.channel.noise_density *= 2;
  const Recording a = record(SensorSuiteConfig{}, 7), b = record(changed, 7);
  for (std::size_t k = 0; k < a.samples.size(); ++k) ASSERT_TRUE(same_imu(a.samples[k], b.samples[k]));
  EXPECT_NE(a.samples[0].a_mps2, b.samples[0].a_mps2);
  EXPECT_EQ(SensorSuite(SensorSuiteConfig{}, 7).true_geometry().channels[3].e_b,
            SensorSuite(changed, 7).true_geometry().channels[3].e_b);
}

TEST(SensorSuite, ExactAidingIsTruthWithTheConfiguredReportedStd) {
  const Recording r = record(exact_config(), 1, 150);
  ASSERT_EQ(r.gnss.size(), 2u);  // valid at 0.01 s and 1 s, delivered 50 ms later
  EXPECT_EQ(r.gnss[1].t_us, 1'000'000);
  EXPECT_EQ(r.gnss[1].t_rx_us, 1'050'000);
  EXPECT_EQ(r.gnss[1].lat_rad, 0.8);
  EXPECT_EQ(r.gnss[1].h_m, 100 + 99);  // truth at 1 s (cycle 99)
  EXPECT_DOUBLE_EQ(r.gnss[1].pos_std_m, std::sqrt(0.36 + 4.0));
  ASSERT_FALSE(r.alt.empty());
  EXPECT_EQ(r.alt[2].t_us, 80'000);
  EXPECT_EQ(r.alt[2].h_m, 100 + 7);  // no lag: truth of cycle 7 (t = 80 ms)
  EXPECT_EQ(r.alt[2].std_m, 0.5);
}

TEST(SensorSuite, RejectsInvalidConfigNamingTheField) {
  const auto message = [](const SensorSuiteConfig& c) {
    try {
      SensorSuite suite(c, 1);
    } catch (const std::invalid_argument& ex) {
      return std::string(ex.what());
    }
    return std::string("accepted");
  };
  using ::testing::HasSubstr;
  SensorSuiteConfig c;
  c.gyro.noise_density = -1;
  EXPECT_THAT(message(c), HasSubstr("gyro.noise_density = -1"));
  c = {};
  c.accel.range = 0;
  EXPECT_THAT(message(c), HasSubstr("accel.range"));
  c = {};
  c.accel.position_b_m.x() = std::nan("");
  EXPECT_THAT(message(c), HasSubstr("accel.position_b_m"));
  c = {};
  c.redundant.channel.noise_density = std::numeric_limits<double>::infinity();
  EXPECT_THAT(message(c), HasSubstr("redundant.channel.noise_density"));
  c = {};
  c.redundant.nominal.channels[8].e_b = {0, 0, 0};
  EXPECT_THAT(message(c), HasSubstr("redundant.nominal.channels[8].e_b"));
  c = {};
  c.alt.rate_hz = 0;
  EXPECT_THAT(message(c), HasSubstr("alt.rate_hz"));
  c = {};
  c.gnss.pos_gm_tau_s = -5;
  EXPECT_THAT(message(c), HasSubstr("gnss.pos_gm_tau_s"));
  c = exact_config();  // exact mode still rejects a bad config
  c.gyro.bits = 64;
  EXPECT_THAT(message(c), HasSubstr("gyro.bits"));
}

TEST(SensorSuite, RejectsAMalformedInterval) {
  SensorSuite suite(SensorSuiteConfig{}, 1);
  TruthInterval iv = test::arbitrary_interval();
  iv.weights.pop_back();
  EXPECT_THROW(suite.measure(iv, 0), std::invalid_argument);
  iv = test::arbitrary_interval();
  iv.t_end_s = iv.t_begin_s;
  EXPECT_THROW(suite.measure(iv, 0), std::invalid_argument);
}

}  // namespace
}  // namespace hins::sim
