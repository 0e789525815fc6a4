#include "hins/sim/turntable_simulator.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "hins/sim/accelerometer_at_point.hpp"
#include "hins/sim/truth/interval_quadrature.hpp"
#include "turntable_test_setup.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(TurntableSimulator, ErrorFreeOutputsAreEquation1OfTheTrueGeometryOverTheInterval) {
  TurntableSetup s = test::program_setup("tumble", {"module.bias_std_mps2=0", "table.offset_m=[0.01, -0.02, 0.03]",
                                                    "table.offset_error_m=[1e-4, 0, -2e-4]"});
  test::without_noise(s);
  TurntableSimulator sim(s);
  const truth::UnitQuadrature fine = truth::composite_gauss_legendre3(40);
  const calib::TableSite site{s.table.lat_rad, s.table.gravity_mps2};
  const Eigen::Vector3d offset = s.table.offset_b_m + s.table.offset_error_b_m;
  for (std::int64_t k = 0; k <= 300; ++k) {
    const TurntableRecord r = sim.sample(k);
    if (k % 100 != 37) continue;
    for (int i = 0; i < 9; ++i) {
      double expected = 0;
      for (std::size_t n = 0; n < fine.nodes.size(); ++n) {
        const calib::ModuleKinematics m = calib::module_kinematics(s.program.at(r.t_s - 0.01 + 0.01 * fine.nodes[n]), site, offset);
        const RedundantChannel& c = sim.true_geometry().channels[i];
        expected += fine.weights[n] * specific_force_along(c.rho_b_m, c.e_b, m.f_O_b_mps2, m.omega_ib_b_radps, m.domega_ib_b_radps2);
      }
      EXPECT_NEAR(r.a_mps2[i], expected, 1e-11) << "a" << i + 1 << " at t = " << r.t_s;
    }
  }
}

TEST(TurntableSimulator, EncodersReadTheProgramWithTheirErrors) {
  TurntableSetup s = test::program_setup("seed-simple", {"program.duration_s=13", "table.encoder.angle_scale_ppm=[10, -20, 30]",
                                                         "table.encoder.angle_zero_deg=[0.01, 0.02, -0.03]",
                                                         "table.encoder.rate_scale_ppm=[100, 0, 0]"});
  TurntableSimulator sim(s);
  const std::vector<TurntableRecord> rec = sim.record();
  ASSERT_EQ(rec.size(), 1301u);
  const TurntableRecord& r = rec[1234];
  EXPECT_DOUBLE_EQ(r.t_s, 12.34);
  const calib::TableMotion m = s.program.at(r.t_s);
  const double scale[3] = {10e-6, -20e-6, 30e-6}, zero[3] = {0.01, 0.02, -0.03};
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(r.angle_deg[a], ((1 + scale[a]) * m.angle_rad[a]) / kDeg + zero[a], 1e-9) << a;
  EXPECT_NEAR(r.rate_dps[0], (1 + 100e-6) * m.rate_radps[0] / kDeg, 1e-9);
}

TEST(TurntableSimulator, TruthIsTheDrawnGeometryInTheEstimatorsParameters) {
  const TurntableSetup s = test::program_setup("seed-simple", {"module.placement_error_mm=2", "module.axis_error_deg=0.1"});
  TurntableSimulator sim(s);
  const RedundantGeometry& nominal = s.module.block.nominal;
  double largest_tilt = 0;
  for (int i = 0; i < 9; ++i) {
    const calib::ParamVector& x = sim.truth().channels[i].value;
    const RedundantChannel t = perturbed(nominal.channels[i], {x.head<3>(), x[calib::kDlambda], x[calib::kDmu]});
    EXPECT_LT((t.rho_b_m - sim.true_geometry().channels[i].rho_b_m).norm(), 1e-17);
    EXPECT_LT((t.e_b - sim.true_geometry().channels[i].e_b).norm(), 1e-15);
    largest_tilt = std::max(largest_tilt, std::hypot(x[calib::kDlambda], x[calib::kDmu]));
  }
  EXPECT_GT(largest_tilt, 0.02 * kDeg);  // the draw happened
  EXPECT_EQ(calib::check(sim.truth()), calib::CalibrationCheck::kOk);
}

}  // namespace
}  // namespace hins::sim
