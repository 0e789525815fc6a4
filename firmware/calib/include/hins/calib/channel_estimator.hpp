#pragma once
// Recursive least squares for one channel's parameters (eq. (12)), with re-linearisation.
//
// Because the output is φ(x)·z (channel_model.hpp), the sum of squared residuals at ANY x is a
// quadratic form in the sums S = Σ z zᵀ, g = Σ z·r0 and Σ r0², where r0 = A − φ(0)·z is the
// residual about the nominal values. add() updates these sums (a rank-one update per sample,
// fixed memory); solve() runs Gauss-Newton on them from the current estimate, i.e. re-linearises
// (12) about it over ALL data so far. The result is the exact nonlinear least-squares estimate
// after every sample count, so convergence can be watched as data accumulates (as the seed
// does) and noise-free data give the true errors to rounding. Residuals about the nominal are
// small, which keeps the sums free of cancellation.
#include <cstdint>

#include "hins/calib/channel_model.hpp"

namespace hins::calib {

enum class SolveStatus : std::uint8_t {
  kOk,
  kTooFewSamples,  // no more samples than estimated parameters
  kSingular,       // the data do not separate the parameter weakest_param() from the others
};

class ChannelEstimator {
 public:
  ChannelEstimator() : ChannelEstimator(ChannelModel(), 0) {}
  ChannelEstimator(const ChannelModel& model, ParamMask estimated);

  void add(const ChannelInput& in, double measured);
  // Gauss-Newton from the current estimate (at most max_iterations steps); on success also
  // updates the standard deviations. On failure the estimate is left as it was.
  SolveStatus solve(int max_iterations = 10);

  ParamMask estimated() const { return estimated_; }
  std::int64_t samples() const { return samples_; }
  const ParamVector& estimate() const { return x_; }
  // A-posteriori 1-σ of each estimated parameter (residual variance × (JᵀSJ)⁻¹), 0 for the
  // others; valid after a successful solve().
  const ParamVector& stddev() const { return sd_; }
  double residual_rms() const { return residual_rms_; }
  int weakest_param() const { return weakest_; }
  // JᵀSJ at x over the estimated parameters: the information per unit noise variance (divide
  // by σ² for the Fisher information). Zero rows/columns for parameters not estimated.
  ParamMatrix information(const ParamVector& x) const;
  double residual_sum_of_squares(const ParamVector& x) const;

 private:
  ChannelModel model_;
  ParamMask estimated_;
  Regressor phi_nominal_;
  RegressorMatrix S_ = RegressorMatrix::Zero();
  Regressor g_ = Regressor::Zero();
  double r0_squares_ = 0;
  std::int64_t samples_ = 0;
  ParamVector x_ = ParamVector::Zero();
  ParamVector sd_ = ParamVector::Zero();
  double residual_rms_ = 0;
  int weakest_ = -1;
};

// Solves N·dx = rhs over the parameters in mask (unit-diagonal scaling, then LDLT). False, with
// weakest set to the parameter of the smallest pivot, when N restricted to mask is singular to
// within relative_pivot. Parameters outside mask get dx = 0. Shared by the estimator and the
// observability report.
bool solve_masked(const ParamMatrix& N, const ParamVector& rhs, ParamMask mask, ParamVector& dx,
                  int& weakest, ParamMatrix* inverse = nullptr, double relative_pivot = 1e-12);

}  // namespace hins::calib
