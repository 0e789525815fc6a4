#include "hins/abins/hybrid_rate_switch.hpp"

#include <cmath>
#include <numbers>

#include "hins/abins/interval_moments.hpp"
#include "hins/abins/squared_rates.hpp"

namespace hins::abins {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

AbinsCheck check_config(const AbinsConfig& c) {
  if (!finite_positive(c.switch_dps)) return {AbinsRule::switch_invalid, 0};
  if (!std::isfinite(c.hysteresis_dps) || c.hysteresis_dps < 0 || c.hysteresis_dps >= c.switch_dps)
    return {AbinsRule::hysteresis_invalid, 0};
  if (!std::isfinite(c.min_dwell_s) || c.min_dwell_s < 0) return {AbinsRule::dwell_invalid, 0};
  if (!std::isfinite(c.gyro_range_dps) || c.gyro_range_dps <= c.switch_dps) return {AbinsRule::gyro_range_invalid, 0};
  const AbinsCheck g = check_geometry(c.geometry);
  return g.ok() ? check_calibration(c.calibration) : g;
}

AbinsCheck HybridRateSwitch::init(const AbinsConfig& config) {
  const AbinsCheck check = check_config(config);
  if (!check.ok()) return check;
  config_ = config;
  intake_ = {};
  if (config.has_module_calibration)
    intake_ = take_calibration(config.module_calibration, config_.geometry, config_.calibration);
  arms_ = arms_of(config_.geometry);
  switch_radps_ = config.switch_dps * kRadPerDeg;
  release_radps_ = (config.switch_dps - config.hysteresis_dps) * kRadPerDeg;
  range_radps_ = config.gyro_range_dps * kRadPerDeg;
  dwell_us_ = std::llround(config.min_dwell_s * 1e6);
  const double by = arms_.r_m[1] + arms_.r_m[4], bz = arms_.r_m[2] + arms_.r_m[5];
  weight_y_ = by * by / (by * by + bz * bz);
  source_ = RateSource::gyro;
  has_previous_ = false;
  previous_gyro_.setZero();
  previous_t_us_ = 0;
  previous_dt_us_ = 0;
  dropped_out_ = false;
  track_ = {};
  since_switch_us_ = dwell_us_;
  switch_count_ = 0;
  time_in_abins_us_ = 0;
  return check;
}

// The time between the centres of the previous interval and this one: the step of every
// difference and of the eq.-(5) prediction. dt for back-to-back intervals of one length (the
// same double as dt_s, so contiguous samples fly exactly as before); longer across a missing
// sample or after a longer interval, where the nominal dt would overstate the derivatives.
double HybridRateSwitch::spacing(const sensing::CycleSample& s, double dt_s) const {
  if (!has_previous_) return dt_s;
  const std::int64_t between_us = s.t_us - previous_t_us_;
  if (between_us == s.dt_us && s.dt_us == previous_dt_us_) return dt_s;
  const double centres_us =
      static_cast<double>(between_us) - 0.5 * static_cast<double>(s.dt_us - previous_dt_us_);
  return centres_us > 0 ? centres_us * 1e-6 : dt_s;
}

HybridRateSwitch::XRate HybridRateSwitch::abins_x_rate(const sensing::CycleSample& s, Eigen::Vector3d& f_O,
                                                       double dt_s, double weight_y) const {
  const ChannelArray a = calibrated(config_.calibration, s.a_mps2);
  const SquaredRates q = squared_rates(a, arms_);
  f_O = q.f_O_b_mps2;
  const Eigen::Vector3d& g = s.gyro_radps;
  // The lateral rates' own interval variance, from the gyros' change over the last cycle.
  const double spacing_s = spacing(s, dt_s);
  const Eigen::Vector3d alpha_g = has_previous_ ? Eigen::Vector3d((g - previous_gyro_) / spacing_s) : Eigen::Vector3d::Zero();
  const double wy2 = g.y() * g.y() + interval_variance(alpha_g.y(), dt_s);
  const double wz2 = g.z() * g.z() + interval_variance(alpha_g.z(), dt_s);
  const double wx2 = weight_y * (q.pair_sum_radps2.y() - wz2) + (1.0 - weight_y) * (q.pair_sum_radps2.z() - wy2);
  // Eq. (4), channel 8, with the lateral product from the gyros.
  const double yz = g.y() * g.z() + dt_s * dt_s / 12.0 * alpha_g.y() * alpha_g.z();
  const double domega_x = (a[7] - f_O.z()) / arms_.r_m[7] - yz;
  const double m = mean_rate_magnitude(wx2, domega_x, dt_s);
  const double predicted = has_previous_ ? track_.omega + 0.5 * (track_.domega + domega_x) * spacing_s : g.x();
  return {predicted < 0 ? -m : m, domega_x};
}

RateSourceResult HybridRateSwitch::update(const sensing::CycleSample& s) {
  RateSourceResult r;
  r.omega_b_radps = s.gyro_radps;
  if (!config_.enabled) return r;

  const double dt_s = static_cast<double>(s.dt_us) * 1e-6;
  const Eigen::Vector3d& g = s.gyro_radps;
  using sensing::saturated_channel;
  const std::uint32_t clipped = sensing::saturated_channels(s);
  const bool gyro_out = (s.health & sensing::kImuMissing) != 0 || (clipped & sensing::saturated_gyro(0)) != 0 ||
                        std::abs(g.x()) >= range_radps_;
  // ω_x needs the z pair (a3, a6, also f_O,z of eq. 4) and a8; the y pair (a2, a5) only halves
  // the variance: a clipped y pair leaves the z pair's estimate alone, at weight 1.
  const bool y_pair_clipped = (clipped & (saturated_channel(1) | saturated_channel(4))) != 0;
  r.abins_valid = (s.health & sensing::kRedundantMissing) == 0 &&
                  (clipped & (saturated_channel(2) | saturated_channel(5) | saturated_channel(7))) == 0;
  XRate x;
  if (r.abins_valid) x = abins_x_rate(s, r.f_O_b_mps2, dt_s, y_pair_clipped ? 0.0 : weight_y_);
  r.abins_omega_x_radps = x.omega;
  r.degraded = gyro_out && !r.abins_valid;

  since_switch_us_ += s.dt_us;
  RateSource next = source_;
  if (!r.abins_valid) next = RateSource::gyro;
  else if (gyro_out) next = RateSource::abins;
  else if (dropped_out_ && std::abs(g.x()) >= release_radps_) next = RateSource::abins;  // the pairs are back
  else if (since_switch_us_ >= dwell_us_) {
    if (source_ == RateSource::gyro && std::abs(g.x()) >= switch_radps_) next = RateSource::abins;
    if (source_ == RateSource::abins && std::abs(x.omega) < release_radps_) next = RateSource::gyro;
  }
  // Forced off ABINS only because the redundant block delivered nothing (a FIFO overflow after
  // missed ticks, a chip restarting): no chatter to damp, so ABINS resumes as soon as its pairs
  // are back, without the dwell, while the spin still calls for it.
  if ((s.health & sensing::kRedundantMissing) != 0 && source_ == RateSource::abins) dropped_out_ = true;
  if (next == RateSource::abins || (r.abins_valid && !dropped_out_)) dropped_out_ = false;
  if (r.abins_valid && dropped_out_ && next == RateSource::gyro) dropped_out_ = false;
  if (next != source_) {
    source_ = next;
    ++switch_count_;
    since_switch_us_ = 0;
    r.switched = true;
  }
  r.source = source_;
  if (source_ == RateSource::abins) {
    r.omega_b_radps.x() = x.omega;
    time_in_abins_us_ += s.dt_us;
  }
  const double domega_x =
      r.abins_valid ? x.domega : (has_previous_ ? (g.x() - previous_gyro_.x()) / spacing(s, dt_s) : 0.0);
  track_ = {r.omega_b_radps.x(), domega_x};
  previous_gyro_ = g;
  previous_t_us_ = s.t_us;
  previous_dt_us_ = s.dt_us;
  has_previous_ = true;
  return r;
}

}  // namespace hins::abins
