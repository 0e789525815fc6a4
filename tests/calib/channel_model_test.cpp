#include "hins/calib/channel_model.hpp"

#include <gtest/gtest.h>

#include "calib_test_inputs.hpp"
#include "hins/sim/accelerometer_at_point.hpp"
#include "hins/sim/redundant_geometry.hpp"

namespace hins::calib {
namespace {

using test::InputGenerator;

// Eq. (11) written out: eq. (1) at rho*(T) = (rho + δrho)(1 + αΔT) along e* (host_sim's perturbed),
// then scale factor, temperature drift and bias — through host_sim's own eq. (1).
double equation_11(const Eigen::Vector3d& rho, const Eigen::Vector3d& e, double alpha, const ParamVector& x,
                   const Eigen::Vector3d& f, const Eigen::Vector3d& w, const Eigen::Vector3d& dw, double dT) {
  const sim::RedundantChannel t = sim::perturbed({rho, e}, {x.head<3>(), x[kDlambda], x[kDmu]});
  return (1 + x[kScale]) * (sim::specific_force_along(t.rho_b_m * (1 + alpha * dT), t.e_b, f, w, dw) +
                            x[kTempCoeff] * dT) + x[kBias];
}

TEST(CalibChannelModel, PredictsEquation11AtTheTrueGeometry) {
  const sim::RedundantGeometry g = sim::seed_nominal_geometry(0.4);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const sim::RedundantChannel& ch : g.channels) {
    const ChannelModel model(ch.rho_b_m, ch.e_b, 23e-6);
    const ParamVector x = test::seed_example_truth();
    const Eigen::Vector3d f(n(rng) * 5, n(rng) * 5, -9.8), w(n(rng) * 3, n(rng) * 3, n(rng) * 3),
        dw(n(rng) * 5, n(rng) * 5, n(rng) * 5);
    ChannelInput in{f, lever_arm_matrix(w, dw), 7.5};
    EXPECT_NEAR(model.predict(x, in), equation_11(ch.rho_b_m, ch.e_b, 23e-6, x, f, w, dw, 7.5), 1e-13);
  }
}

TEST(CalibChannelModel, LinearisedModelMatchesFiniteDifferencesOfEquation11) {
  // Eq. (12): the output's partial derivatives by parameter, at the nominal point and at a
  // re-linearisation point, against central differences of eq. (11).
  const ChannelModel model(Eigen::Vector3d(0, 0.4, 0), Eigen::Vector3d::UnitZ(), 23e-6);  // channel 8
  InputGenerator gen(5);
  for (const ParamVector& at : {ParamVector(ParamVector::Zero()), test::seed_example_truth()}) {
    const ChannelInput in = gen.next();
    const Eigen::Matrix<double, 1, kParamCount> analytic = model.regressor(in).transpose() * model.jacobian(at);
    for (int p = 0; p < kParamCount; ++p) {
      const double h = 1e-6;
      ParamVector up = at, down = at;
      up[p] += h;
      down[p] -= h;
      const double numeric = (model.predict(up, in) - model.predict(down, in)) / (2 * h);
      EXPECT_NEAR(analytic[p], numeric, 1e-7 * (1 + std::fabs(numeric))) << param_name(p);
    }
  }
}

TEST(CalibChannelModel, NamesEveryParameter) {
  EXPECT_STREQ(param_name(kDrhoX), "drho_x");
  EXPECT_STREQ(param_name(kDlambda), "dlambda");
  EXPECT_STREQ(param_name(kTempCoeff), "temp_coeff");
  EXPECT_STREQ(param_name(kParamCount), "?");
}

}  // namespace
}  // namespace hins::calib
