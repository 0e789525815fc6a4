#include "hins/calib/channel_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "calib_test_inputs.hpp"

namespace hins::calib {
namespace {

using test::InputGenerator;

const ChannelModel kChannel1(Eigen::Vector3d(0.4, 0, 0), Eigen::Vector3d::UnitX(), 23e-6);

TEST(CalibChannelEstimator, RecoversKnownErrorsFromNoiseFreeDataToRounding) {
  ChannelEstimator est(kChannel1, kAllParams);
  const ParamVector truth = test::seed_example_truth();
  InputGenerator gen(1);
  for (int k = 0; k < 2000; ++k) {
    const ChannelInput in = gen.next();
    est.add(in, kChannel1.predict(truth, in));
  }
  ASSERT_EQ(est.solve(), SolveStatus::kOk);
  const ParamVector err = est.estimate() - truth;
  EXPECT_LT(err.head<3>().norm(), 1e-14) << err.transpose();  // m
  EXPECT_LT(std::hypot(err[kDlambda], err[kDmu]), 1e-14);       // rad
  EXPECT_LT(std::fabs(err[kBias]), 1e-13);
  EXPECT_LT(std::fabs(err[kScale]), 1e-14);
  EXPECT_LT(std::fabs(err[kTempCoeff]), 1e-15);
  // The residual comes from differences of the sums, which keep the estimate exact but not the
  // last digits of a zero residual.
  EXPECT_LT(est.residual_rms(), 1e-8);
}

// Batch nonlinear least squares by Gauss-Newton on the stacked residuals (QR), independent of
// the estimator's sums.
ParamVector batch_least_squares(const ChannelModel& m, ParamMask mask, const std::vector<ChannelInput>& in,
                                const std::vector<double>& y) {
  std::vector<int> active;
  for (int p = 0; p < kParamCount; ++p)
    if (mask & param_bit(p)) active.push_back(p);
  ParamVector x = ParamVector::Zero();
  for (int it = 0; it < 10; ++it) {
    Eigen::MatrixXd J(in.size(), active.size());
    Eigen::VectorXd r(in.size());
    const CoefficientJacobian Jphi = m.jacobian(x);
    for (std::size_t k = 0; k < in.size(); ++k) {
      const Regressor z = m.regressor(in[k]);
      r[k] = y[k] - m.coefficients(x).dot(z);
      const Eigen::Matrix<double, 1, kParamCount> row = z.transpose() * Jphi;
      for (std::size_t j = 0; j < active.size(); ++j) J(k, j) = row[active[j]];
    }
    const Eigen::VectorXd dx = J.householderQr().solve(r);
    for (std::size_t j = 0; j < active.size(); ++j) x[active[j]] += dx[j];
  }
  return x;
}

TEST(CalibChannelEstimator, EqualsBatchLeastSquaresOnTheSameData) {
  const ParamMask mask = kSeedParams | param_bit(kScale);
  ChannelEstimator est(kChannel1, mask);
  const ParamVector truth = test::seed_example_truth();
  InputGenerator gen(2);
  std::vector<ChannelInput> inputs;
  std::vector<double> y;
  for (int k = 0; k < 3000; ++k) {
    inputs.push_back(gen.next());
    y.push_back(kChannel1.predict(truth, inputs.back()) + 0.01 * gen.normal());
    est.add(inputs.back(), y.back());
  }
  ASSERT_EQ(est.solve(), SolveStatus::kOk);
  const ParamVector batch = batch_least_squares(kChannel1, mask, inputs, y);
  for (int p = 0; p < kParamCount; ++p) {
    if (!(mask & param_bit(p))) continue;
    EXPECT_NEAR(est.estimate()[p], batch[p], 1e-6 * est.stddev()[p]) << param_name(p);
  }
}

TEST(CalibChannelEstimator, ReportedStdMatchesTheScatterOverSeeds) {
  constexpr int kSeeds = 200;
  const ParamVector truth = test::seed_example_truth();
  ParamVector sum_sq = ParamVector::Zero(), sum_sd = ParamVector::Zero();
  for (int seed = 0; seed < kSeeds; ++seed) {
    ChannelEstimator est(kChannel1, kAllParams);
    InputGenerator gen(100 + seed);
    for (int k = 0; k < 300; ++k) {
      const ChannelInput in = gen.next();
      est.add(in, kChannel1.predict(truth, in) + 0.03 * gen.normal());
    }
    ASSERT_EQ(est.solve(), SolveStatus::kOk);
    sum_sq += (est.estimate() - truth).cwiseAbs2();
    sum_sd += est.stddev();
  }
  for (int p = 0; p < kParamCount; ++p) {
    const double scatter = std::sqrt(sum_sq[p] / kSeeds), reported = sum_sd[p] / kSeeds;
    EXPECT_NEAR(scatter / reported, 1.0, 0.12) << param_name(p) << ": scatter " << scatter << ", reported " << reported;
  }
}

TEST(CalibChannelEstimator, NamesTheParameterTheDataCannotSeparate) {
  // Constant temperature: its coefficient is indistinguishable from the bias.
  ChannelEstimator est(kChannel1, kSeedParams | param_bit(kTempCoeff));
  InputGenerator gen(4);
  for (int k = 0; k < 500; ++k) {
    ChannelInput in = gen.next();
    in.dtemp_k = 3.0;
    est.add(in, kChannel1.predict(ParamVector::Zero(), in));
  }
  EXPECT_EQ(est.solve(), SolveStatus::kSingular);
  EXPECT_TRUE(est.weakest_param() == kTempCoeff || est.weakest_param() == kBias) << est.weakest_param();
  EXPECT_EQ(est.estimate(), ParamVector::Zero());  // left as it was
}

TEST(CalibChannelEstimator, NeedsMoreSamplesThanParameters) {
  ChannelEstimator est(kChannel1, kSeedParams);
  InputGenerator gen(6);
  for (int k = 0; k < 6; ++k) est.add(gen.next(), 0.0);
  EXPECT_EQ(est.solve(), SolveStatus::kTooFewSamples);
}

TEST(CalibChannelEstimator, ConvergesFromTheNominalWhateverTheOrderOfSolves) {
  // Re-linearising every 100 samples or once at the end gives the same estimate: the sums keep
  // every sample exactly, so the order of solves cannot matter.
  ChannelEstimator often(kChannel1, kAllParams), once(kChannel1, kAllParams);
  InputGenerator gen(7);
  const ParamVector truth = test::seed_example_truth();
  for (int k = 0; k < 1000; ++k) {
    const ChannelInput in = gen.next();
    const double y = kChannel1.predict(truth, in) + 0.003 * gen.normal();
    often.add(in, y);
    once.add(in, y);
    if (k % 100 == 99) often.solve();
  }
  ASSERT_EQ(once.solve(), SolveStatus::kOk);
  for (int p = 0; p < kParamCount; ++p) EXPECT_NEAR(often.estimate()[p], once.estimate()[p], 1e-9 * once.stddev()[p]);
}

}  // namespace
}  // namespace hins::calib
