// The hybrid gyro/ABINS source of ω_x: thresholds, hysteresis, dwell, saturation, faults, and
// what it buys on the seed's spin-up.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "abins_rig.hpp"
#include "hins/abins/hybrid_rate_switch.hpp"
#include "hins/sim/redundant_block.hpp"
#include "hins/sim/sensor_suite.hpp"
#include "hins/sim/truth_generator.hpp"
#include "hins/test/scoped_no_alloc.hpp"

namespace hins::abins {
namespace {

using test::kRadPerDeg;

HybridRateSwitch started(const AbinsConfig& c = {}) {
  HybridRateSwitch h;
  EXPECT_TRUE(h.init(c).ok());
  return h;
}

// A spin about x only, ω_x(t) in deg/s with its derivative in deg/s², under 1 g.
sim::MotionLaw x_rate(double (*w_dps)(double), double (*dw_dps2)(double)) {
  return [=](double t) {
    const double w = w_dps(t) * kRadPerDeg;
    return sim::RigidMotion{{w, 0, 0}, {dw_dps2(t) * kRadPerDeg, 0, 0}, {0, 0, -9.80665}};
  };
}

struct Trace {
  std::vector<RateSource> source;
  std::vector<double> gyro_x_dps, out_x_radps, truth_x_radps;
};

Trace fly(HybridRateSwitch& h, const sim::MotionLaw& m, int cycles, double gyro_scale = 1.0) {
  Trace tr;
  for (int k = 0; k < cycles; ++k) {
    sensing::CycleSample s = test::exact_sample(m, k);
    tr.truth_x_radps.push_back(s.gyro_radps.x());
    s.gyro_radps.x() *= gyro_scale;
    const RateSourceResult r = h.update(s);
    tr.source.push_back(r.source);
    tr.gyro_x_dps.push_back(s.gyro_radps.x() / kRadPerDeg);
    tr.out_x_radps.push_back(r.omega_b_radps.x());
  }
  return tr;
}

TEST(AbinsHybrid, DisabledIsTheGyroEvenAboveItsRange) {
  AbinsConfig c;
  c.enabled = false;
  HybridRateSwitch h = started(c);
  sensing::CycleSample s = test::exact_sample(test::spin(3000 * kRadPerDeg), 3);
  s.health = sensing::kImuSaturated;
  const RateSourceResult r = h.update(s);
  EXPECT_EQ(r.source, RateSource::gyro);
  EXPECT_EQ(r.omega_b_radps, s.gyro_radps);
  EXPECT_FALSE(r.abins_valid);
  EXPECT_EQ(h.switch_count(), 0u);
}

TEST(AbinsHybrid, SwitchesUpAtSwitchDpsAndDownBelowTheHysteresis) {
  // 0 -> 200 deg/s in 2 s, then back to 0 in 2 s.
  const sim::MotionLaw m = x_rate([](double t) { return t < 2 ? 100 * t : 400 - 100 * t; },
                                  [](double t) { return t < 2 ? 100.0 : -100.0; });
  HybridRateSwitch h = started();
  const Trace tr = fly(h, m, 400, 1.001);  // the gyro reads 0.1 % high: ABINS must not care
  int up = -1, down = -1;
  for (int k = 1; k < 400; ++k) {
    if (tr.source[k] != tr.source[k - 1]) (up < 0 ? up : down) = k;
  }
  ASSERT_GE(up, 0);
  ASSERT_GE(down, 0);
  EXPECT_GE(tr.gyro_x_dps[up], 100);
  EXPECT_LT(tr.gyro_x_dps[up - 1], 100);
  EXPECT_LT(std::abs(tr.truth_x_radps[down]) / kRadPerDeg, 90);
  EXPECT_GE(std::abs(tr.truth_x_radps[down - 1]) / kRadPerDeg, 90 - 1e-9);
  EXPECT_EQ(h.switch_count(), 2u);
  EXPECT_NEAR(h.time_in_abins_s(), (down - up) * test::kDt, 1e-12);
  for (int k = up; k < down; ++k) EXPECT_NEAR(tr.out_x_radps[k], tr.truth_x_radps[k], 1e-9) << "cycle " << k;
}

TEST(AbinsHybrid, MinimumDwellLimitsChatterAroundTheThreshold) {
  // 100 ± 15 deg/s at 5 Hz crosses both thresholds ten times a second.
  const sim::MotionLaw m = x_rate([](double t) { return 100 + 15 * std::sin(2 * test::kPi * 5 * t); },
                                  [](double t) { return 15 * 2 * test::kPi * 5 * std::cos(2 * test::kPi * 5 * t); });
  AbinsConfig c;
  c.min_dwell_s = 0.5;
  HybridRateSwitch h = started(c);
  const Trace tr = fly(h, m, 500);
  int last = -1000;
  for (int k = 1; k < 500; ++k) {
    if (tr.source[k] == tr.source[k - 1]) continue;
    EXPECT_GE(k - last, 50) << "switch at cycle " << k << " only " << k - last << " cycles after the previous";
    last = k;
  }
  EXPECT_GE(h.switch_count(), 5u);   // it still follows the rate
  EXPECT_LE(h.switch_count(), 10u);  // at most one switch per dwell in 5 s
  c.min_dwell_s = 0;
  HybridRateSwitch eager = started(c);
  fly(eager, m, 500);
  EXPECT_GE(eager.switch_count(), 40u);  // hysteresis alone: two switches per 5 Hz period
}

TEST(AbinsHybrid, ARedundantDropoutReturnsToAbinsAtItsFirstCycleBackNotAfterTheDwell) {
  // 360 deg/s, the gyro 0.1 % high: ABINS from the start; cycles 20..23 without the redundant
  // block (an arm chip's FIFO overflowed after missed ticks).
  HybridRateSwitch h = started();
  std::vector<RateSource> src;
  for (int k = 0; k < 40; ++k) {
    sensing::CycleSample s = test::exact_sample(test::spin(360 * kRadPerDeg), k);
    s.gyro_radps.x() *= 1.001;
    if (k >= 20 && k < 24) s.health |= sensing::kRedundantMissing;
    const RateSourceResult r = h.update(s);
    src.push_back(r.source);
    if (k >= 24) {
      EXPECT_NEAR(r.omega_b_radps.x(), 360 * kRadPerDeg, 1e-9) << "cycle " << k;
    }
  }
  EXPECT_EQ(src[19], RateSource::abins);
  for (int k = 20; k < 24; ++k) EXPECT_EQ(src[k], RateSource::gyro) << "cycle " << k;
  EXPECT_EQ(src[24], RateSource::abins);
  EXPECT_EQ(h.switch_count(), 3u);  // up at the start, down at the dropout, up at its end
}

TEST(AbinsHybrid, GyroSaturationForcesAbinsInsideTheDwellAndAboveTheRange) {
  AbinsConfig c;
  c.geometry = seed_geometry(0.1);
  HybridRateSwitch h = started(c);
  const sim::MotionLaw m = test::spin(-2500 * kRadPerDeg);
  for (int k = 0; k < 3; ++k) {
    sensing::CycleSample s = sim::sample_motion(m, sim::seed_nominal_geometry(0.1), (k + 1) * test::kCycleUs, test::kCycleUs);
    const double truth = s.gyro_radps.x();
    s.gyro_radps.x() = -2000 * kRadPerDeg;  // clipped at full scale
    const RateSourceResult r = h.update(s);
    EXPECT_EQ(r.source, RateSource::abins) << "cycle " << k;
    EXPECT_NEAR(r.omega_b_radps.x(), truth, 1e-9) << "sign from the (saturated) gyro and the predictor";
    EXPECT_FALSE(r.degraded);
  }
  EXPECT_EQ(h.switch_count(), 1u);
}

TEST(AbinsHybrid, SaturationFlagForcesAbinsEvenBelowTheThreshold) {
  HybridRateSwitch h = started();
  const sim::MotionLaw m = test::spin(150 * kRadPerDeg);
  h.update(test::exact_sample(m, 0));  // -> abins (150 >= 100): dwell starts
  sensing::CycleSample s = test::exact_sample(m, 1);
  s.health = sensing::kRedundantSaturated;
  EXPECT_EQ(h.update(s).source, RateSource::gyro);  // block fault: back to the gyro inside the dwell
  s = test::exact_sample(m, 2);
  s.health = sensing::kImuSaturated;
  const RateSourceResult r = h.update(s);
  EXPECT_EQ(r.source, RateSource::abins);
  EXPECT_EQ(h.switch_count(), 3u);
}

TEST(AbinsHybrid, AClippedYPairChannelLeavesTheZPairsRateAndAClippedZPairChannelTheGyro) {
  HybridRateSwitch h = started();
  const sim::MotionLaw m = test::spin(360 * kRadPerDeg);
  h.update(test::exact_sample(m, 0));  // -> abins
  sensing::CycleSample s = test::exact_sample(m, 1);
  const double both_pairs = HybridRateSwitch(h).update(s).omega_b_radps.x();
  s.health = sensing::kRedundantSaturated;
  s.saturated = sensing::saturated_channel(1);  // a2
  RateSourceResult r = h.update(s);
  EXPECT_TRUE(r.abins_valid);
  EXPECT_EQ(r.source, RateSource::abins);
  EXPECT_NEAR(r.omega_b_radps.x(), both_pairs, 1e-9);  // exact samples: the z pair alone is as right
  s = test::exact_sample(m, 2);
  s.health = sensing::kRedundantSaturated;
  s.saturated = sensing::saturated_channel(5);  // a6
  r = h.update(s);
  EXPECT_FALSE(r.abins_valid);
  EXPECT_EQ(r.source, RateSource::gyro);
  s = test::exact_sample(m, 3);
  s.health = sensing::kImuSaturated;
  s.saturated = sensing::saturated_acc(1);  // an IMU accelerometer axis: the x-gyro is fine
  EXPECT_EQ(h.update(s).source, RateSource::gyro);
}

TEST(AbinsHybrid, BothSourcesOutIsReportedAsDegraded) {
  HybridRateSwitch h = started();
  sensing::CycleSample s = test::exact_sample(test::spin(2100 * kRadPerDeg, 0), 0, 0.4);
  s.health = sensing::kImuSaturated | sensing::kRedundantSaturated;
  const RateSourceResult r = h.update(s);
  EXPECT_TRUE(r.degraded);
  EXPECT_EQ(r.source, RateSource::gyro);
  EXPECT_FALSE(r.abins_valid);
}

TEST(AbinsHybrid, SpecificForceAtOComesWithTheAbinsRate) {
  HybridRateSwitch h = started();
  const sensing::CycleSample s = test::exact_sample(test::tumbling, 40);
  const RateSourceResult r = h.update(s);
  ASSERT_TRUE(r.abins_valid);
  EXPECT_LT((r.f_O_b_mps2 - s.acc_mps2).norm(), 1e-12);
}

TEST(AbinsHybrid, UpdateAllocatesNothing) {
  HybridRateSwitch h = started();
  const sensing::CycleSample s = test::exact_sample(test::spin(360 * kRadPerDeg), 5);
  h.update(s);
  {
    hins::test::ScopedNoAlloc no_alloc;
    for (int k = 0; k < 10; ++k) h.update(s);
  }
}

TEST(AbinsHybrid, AbinsRateNoiseIsWhatTwoPairsOfTheChipGive) {
  // ADXL355 channels (25 µg/√Hz: σ_A = 2.45e-3 m/s² per cycle) at 0.4 m, 360 deg/s: each pair
  // gives ⟨ω_x²⟩ with σ_A·√2/(2R), the two pairs together σ_A/(2R), so σ_ω = σ_A/(4Rω) =
  // 2.44e-4 rad/s. One pair alone would be √2 noisier, the full eq. (3) √1.5.
  sim::RedundantBlockConfig block;
  block.placement_error_rel = 0;
  block.axis_error_rad = 0;
  block.channel.bias_std = 0;
  sim::Rng geometry_rng(1), channel_rng(2);
  sim::RedundantBlockModel model(block, geometry_rng, channel_rng);
  HybridRateSwitch h = started();
  const double w = 360 * kRadPerDeg;
  const sim::MotionLaw m = test::spin(w);
  double sum_sq = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    sensing::CycleSample s = test::exact_sample(m, k);
    const double truth = s.gyro_radps.x();
    for (int c = 0; c < kChannels; ++c) s.a_mps2[c] = model.apply(c, s.a_mps2[c], test::kDt, channel_rng).value;
    const double e = h.update(s).abins_omega_x_radps - truth;
    sum_sq += e * e;
  }
  const double predicted = block.channel.noise_density / std::sqrt(test::kDt) / (4 * 0.4 * w);
  std::printf("ABINS omega_x noise at 360 deg/s: %.3e rad/s rms, predicted %.3e\n", std::sqrt(sum_sq / n), predicted);
  EXPECT_NEAR(std::sqrt(sum_sq / n) / predicted, 1.0, 0.05);
}

// The seed's first 150 s (rest, boost with spin-up to 360 deg/s, boost, cruise) on the reference
// board: the roll the selected ω_x integrates, against the x-gyro's (scale factor 0.1 %).
sim::TrajectorySpec seed_first_minutes() {
  sim::TrajectorySpec spec;
  spec.start.lat_deg = 50;
  spec.start.lon_deg = 36.2;
  spec.start.h_m = 1000;
  spec.segments = {{.name = "rest", .duration_s = 10},
                   {.name = "boost + spin-up", .duration_s = 10, .accel_body_mps2 = {20, 0, 0}, .euler_accel_dps2 = {36, 0, 0}},
                   {.name = "boost", .duration_s = 10, .accel_body_mps2 = {20, 0, 0}},
                   {.name = "cruise", .duration_s = 120, .hold_height = true}};
  spec.duration_s = 150;
  return spec;
}

TEST(AbinsHybrid, RollFromTheHybridRateDriftsOverHundredTimesLessThanFromTheGyroOnTheSeedFlight) {
  sim::TruthGenerator truth(seed_first_minutes());
  sim::SensorSuiteConfig sensors;  // the reference board: x-gyro 0.1 %, ADXL355 channels, 5 µg
  sim::SensorSuite suite(sensors, 1);
  HybridRateSwitch h = started();
  double roll_hybrid = 0, roll_gyro = 0, roll_abins_phase = 0, roll_gyro_abins_phase = 0, abins_entry_s = -1;
  std::int64_t t_us = 0;
  while (!truth.done()) {
    const sim::TruthInterval& iv = truth.next_interval();
    t_us += test::kCycleUs;
    const double w = sim::interval_average(iv, [](const sim::TruthPoint& p) { return p.omega_ib_b_radps.x(); });
    const sensing::CycleSample s = suite.measure(iv, t_us);
    const RateSourceResult r = h.update(s);
    if (r.switched && abins_entry_s < 0) abins_entry_s = iv.t_end_s;
    roll_hybrid += (r.omega_b_radps.x() - w) * test::kDt;
    roll_gyro += (s.gyro_radps.x() - w) * test::kDt;
    if (r.source == RateSource::abins) {
      roll_abins_phase += (r.omega_b_radps.x() - w) * test::kDt;
      roll_gyro_abins_phase += (s.gyro_radps.x() - w) * test::kDt;
    }
  }
  std::printf("seed 150 s: ABINS from t = %.2f s (%.2f s in ABINS, %u switch); roll drift from the x-rate: gyro %.3f deg, "
              "hybrid %.4f deg (ratio %.0f); of which while in ABINS: gyro %.3f deg, ABINS %.4f deg\n",
              abins_entry_s, h.time_in_abins_s(), h.switch_count(), roll_gyro / kRadPerDeg, roll_hybrid / kRadPerDeg,
              std::abs(roll_gyro / roll_hybrid), roll_gyro_abins_phase / kRadPerDeg, roll_abins_phase / kRadPerDeg);
  EXPECT_NEAR(abins_entry_s, 10 + 100.0 / 36, 0.02);
  EXPECT_EQ(h.switch_count(), 1u);
  EXPECT_GT(std::abs(roll_gyro), 100 * std::abs(roll_hybrid));
  // Below 100 deg/s the hybrid is the gyro: 0.1 % of the 139 deg turned by then, 0.14 deg.
  EXPECT_NEAR(roll_hybrid - roll_abins_phase, 1e-3 * 0.5 * 100 * (100.0 / 36) * kRadPerDeg, 0.01 * kRadPerDeg);
}

}  // namespace
}  // namespace hins::abins
