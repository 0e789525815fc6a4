#pragma once
// A body spinning about its x axis under a given specific force, and the lateral channels it
// produces, for the roll-correction tests: everything exact (interval averages by Gauss-Legendre
// quadrature of closed-form signals), so any error the tests see is the method's.
//
// The "navigation solution" is the truth rotated by a roll error ε about body x that the test
// evolves: ε grows by s·Δφ per cycle (a roll-rate scale error s; with increment feedback
// ((1 + s)/(1 + ŝ) - 1)·Δφ) and takes every correction the RollCorrector returns.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hins/roll/lift_phase.hpp"
#include "hins/roll/roll_corrector.hpp"

namespace hins::roll::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kG = 9.80665;
inline constexpr std::int64_t kCycleUs = 10000;

struct SpinningBody {
  std::function<double(double)> roll_rad;            // true roll φ(t)
  std::function<double(double)> rate_radps;          // dφ/dt
  std::function<Eigen::Vector3d(double)> f_n_mps2 =  // specific force at O, NED
      [](double) { return Eigen::Vector3d(0.0, 0.0, -kG); };
  double pitch_rad = 0, yaw_rad = 0;
  double arm_m = 0;     // > 0: radial channels at this arm also read -arm·ω_x² (eq. 2)
  double delay_s = 0;   // output-filter group delay of the lateral channels
  double y_limit_mps2 = std::numeric_limits<double>::infinity();  // clip of the y channel

  Eigen::Quaterniond q_nb(double t) const {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll_rad(t), Eigen::Vector3d::UnitX()));
  }
  // Lateral specific force (y, z) the channels sense at time t (before the delay).
  Eigen::Vector2d lateral(double t) const {
    const Eigen::Vector3d f_b = q_nb(t).conjugate() * f_n_mps2(t);
    const double w = rate_radps(t);
    return {f_b.y() - arm_m * w * w, f_b.z() - arm_m * w * w};
  }
  // Interval average over (t0, t1] of the delayed signal: 8 sub-intervals x 5 Gauss-Legendre nodes.
  Eigen::Vector2d average(double t0, double t1) const {
    static constexpr std::array<double, 5> x = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                                0.9061798459386640};
    static constexpr std::array<double, 5> wt = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                 0.4786286704993665, 0.2369268850561891};
    constexpr int sub = 8;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    const double h = (t1 - t0) / sub;
    for (int s = 0; s < sub; ++s)
      for (int j = 0; j < 5; ++j) sum += 0.5 * wt[j] / sub * lateral(t0 - delay_s + h * (s + 0.5 + 0.5 * x[j]));
    return sum;
  }
};

// Constant angular acceleration from rate w0 at t = 0.
inline void constant_spin(SpinningBody& b, double phi0, double w0, double alpha = 0) {
  b.roll_rad = [=](double t) { return phi0 + w0 * t + 0.5 * alpha * t * t; };
  b.rate_radps = [=](double t) { return w0 + alpha * t; };
}

struct ClosedLoopStats {
  int cycles = 0;
  double mean_err_rad = 0, max_abs_err_rad = 0, rms_err_rad = 0;
  int accepted = 0, rejected = 0;
  double final_scale = 0;  // the corrector's ŝ at the end
  std::array<int, 16> rejected_by_reason{};
  std::vector<RollCorrectionRecord> records;
};

struct ClosedLoopOptions {
  double duration_s = 20;
  double stats_from_s = 10;       // error statistics from here
  double scale_error = 0;         // s of the navigation solution's roll rate
  double initial_error_rad = 0;   // ε at t = 0
  double noise_mps2 = 0;          // white noise per 10 ms sample on each lateral channel
  std::uint64_t seed = 1;
  bool nav_knows_lift = true;     // f_expected = the true f_n; else (0, 0, -g)
  std::function<bool(double)> lift_settled = nullptr;  // RollInputs::expected_lift_settled at t; none: always
  // Called each cycle with the time and ε after the correction (for test-specific checks).
  std::function<void(double, double, const RollCorrectionResult&)> observe = nullptr;
};

// Runs the corrector in closed loop on the body; ε is the solution's roll error (rad).
inline ClosedLoopStats run_closed_loop(const SpinningBody& body, const RollCorrectionConfig& cfg,
                                       const ClosedLoopOptions& o) {
  RollCorrector corr(cfg);
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  ClosedLoopStats st;
  double eps = o.initial_error_rad, sum = 0, sum2 = 0;
  // With increment feedback the solution integrates its rate divided by (1 + ŝ).
  const bool increment = cfg.fuser.scale_feedback == ScaleFeedback::increment;
  double rate_factor = 1.0 + o.scale_error;
  const int n = static_cast<int>(std::lround(o.duration_s / 0.01));
  for (int k = 1; k <= n; ++k) {
    const double t0 = (k - 1) * 0.01, t1 = k * 0.01;
    eps += (rate_factor - 1.0) * (body.roll_rad(t1) - body.roll_rad(t0));
    const Eigen::Vector2d f = body.average(t0, t1);
    RollInputs in;
    in.t_us = k * kCycleUs;
    in.dt_us = kCycleUs;
    const double fy = f.x() + o.noise_mps2 * noise(rng), fz = f.y() + o.noise_mps2 * noise(rng);
    in.f_y = {std::clamp(fy, -body.y_limit_mps2, body.y_limit_mps2), true, std::fabs(fy) >= body.y_limit_mps2};
    in.f_z = {fz, true, false};
    in.spin_rate_radps = rate_factor * body.rate_radps(t1);
    in.q_nb = rotated_about_body_x(body.q_nb(t1), eps);
    in.f_expected_n_mps2 = o.nav_knows_lift ? body.f_n_mps2(t1) : Eigen::Vector3d(0.0, 0.0, -kG);
    in.expected_lift_settled = o.lift_settled ? o.lift_settled(t1) : true;
    const RollCorrectionResult r = corr.update(in);
    if (r.apply) eps += r.delta_roll_rad;
    eps = wrap_pi(eps);
    if (increment) rate_factor = (1.0 + o.scale_error) / (1.0 + r.scale);
    st.final_scale = r.scale;
    for (int i = 0; i < r.record_count; ++i) {
      st.records.push_back(r.records[i]);
      if (r.records[i].accepted)
        ++st.accepted;
      else
        ++st.rejected, ++st.rejected_by_reason[static_cast<int>(r.records[i].reason)];
    }
    if (o.observe) o.observe(t1, eps, r);
    if (t1 >= o.stats_from_s - 1e-9) {
      ++st.cycles;
      sum += eps;
      sum2 += eps * eps;
      st.max_abs_err_rad = std::max(st.max_abs_err_rad, std::fabs(eps));
    }
  }
  if (st.cycles > 0) {
    st.mean_err_rad = sum / st.cycles;
    st.rms_err_rad = std::sqrt(sum2 / st.cycles);
  }
  return st;
}

}  // namespace hins::roll::test
