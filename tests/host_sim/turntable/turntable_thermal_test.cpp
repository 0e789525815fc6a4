#include <gtest/gtest.h>

#include <cmath>

#include "hins/sim/calibration_session.hpp"
#include "hins/sim/turntable_simulator.hpp"
#include "turntable_test_setup.hpp"

namespace hins::sim {
namespace {

// A 10 K warm-up during a noise-free calibration, the arms of aluminium (23e-6/K).
TurntableSetup warming(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"program.duration_s=30", "imu.enabled=false", "temperature.warmup_c=10",
                           "temperature.warmup_tau_s=20"});
  TurntableSetup s = test::program_setup("tumble", sets);
  test::without_noise(s);
  return s;
}

TEST(TurntableThermal, AluminiumArmGrowsNineMicrometresPerKelvinAtFortyCentimetres) {
  const TurntableSetup s = warming({});
  EXPECT_NEAR(s.module.expansion_per_k * 0.4, 9.2e-6, 1e-7);
  // What an unmodelled expansion leaves: the placements come out as a mean over the warm-up,
  // ≈ 9.2 µm/K × (mean ΔT ≈ 4.8 K) ≈ 44 µm too long along each arm.
  TurntableSetup blind = warming({"estimator.expansion_per_k=0"});
  TurntableSimulator sim(blind);
  const CalibrationOutcome o = calibrate_records(blind, sim.record(), false);
  ASSERT_EQ(o.failed_channel, -1);
  for (int c = 0; c < 6; ++c) {
    const Eigen::Vector3d axis = s.module.block.nominal.channels[c].rho_b_m.normalized();
    const double along = axis.dot(o.result.channels[c].value.head<3>() - sim.truth().channels[c].value.head<3>());
    EXPECT_GT(along, 30e-6) << calib::channel_name(c);
    EXPECT_LT(along, 90e-6) << calib::channel_name(c);
  }
}

TEST(TurntableThermal, ModelledExpansionGivesThePlacementAtTheReferenceTemperature) {
  TurntableSetup s = warming({});
  TurntableSimulator sim(s);
  const CalibrationOutcome o = calibrate_records(s, sim.record(), false);
  ASSERT_EQ(o.failed_channel, -1);
  for (int c = 0; c < calib::kRedundant; ++c)
    EXPECT_LT((o.result.channels[c].value.head<3>() - sim.truth().channels[c].value.head<3>()).norm(), 1e-8)
        << calib::channel_name(c);
}

TEST(TurntableThermal, RecoversABiasTemperatureCoefficient) {
  TurntableSetup s = warming({"estimator.temp_coeff=true", "module.temp_coeff_std_mps2_per_k=1e-3"});
  TurntableSimulator sim(s);
  const CalibrationOutcome o = calibrate_records(s, sim.record(), false);
  ASSERT_EQ(o.failed_channel, -1) << o.failure();
  for (int c = 0; c < calib::kRedundant; ++c) {
    const double truth = sim.truth().channels[c].value[calib::kTempCoeff];
    EXPECT_GT(std::fabs(truth), 1e-6);
    EXPECT_NEAR(o.result.channels[c].value[calib::kTempCoeff], truth, 1e-9) << calib::channel_name(c);
  }
}

TEST(TurntableThermal, ACoefficientNeedsTheTemperatureToChange) {
  const ProgramObservability o =
      assess_program(test::program_setup("tumble", {"estimator.temp_coeff=true", "imu.enabled=false", "program.duration_s=20"}));
  EXPECT_NE(o.refusal.find("a1.temp_coeff"), std::string::npos) << o.refusal;
}

}  // namespace
}  // namespace hins::sim
