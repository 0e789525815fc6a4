#include "hins/sim/sensor_suite.hpp"

#include <cmath>
#include <stdexcept>

#include "config_check.hpp"
#include "hins/sim/accelerometer_at_point.hpp"

namespace hins::sim {
namespace {

void check_interval(const TruthInterval& iv) {
  if (!(iv.t_end_s > iv.t_begin_s))
    throw std::invalid_argument("TruthInterval: t_end_s must be > t_begin_s");
  if (iv.nodes.empty() || iv.weights.size() != iv.nodes.size())
    throw std::invalid_argument("TruthInterval: needs nodes and exactly one weight per node");
}

// Eq. (1) of one channel, averaged over the interval: what an integrating channel outputs.
double average_along(const TruthInterval& iv, const RedundantChannel& c) {
  return interval_average(iv, [&](const TruthPoint& p) {
    return specific_force_along(c.rho_b_m, c.e_b, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
  });
}

const SensorSuiteConfig& validated(const SensorSuiteConfig& c) {
  validate(c);
  return c;
}

void errors_off(TriadErrors& e) {
  const double odr_hz = e.odr_hz;
  e = TriadErrors{};
  e.odr_hz = odr_hz;
}

SensorSuiteConfig as_applied(const SensorSuiteConfig& c) {
  SensorSuiteConfig a = c;
  if (!c.exact) return a;
  errors_off(a.gyro);
  errors_off(a.accel);
  a.redundant.placement_error_rel = 0;
  a.redundant.placement_error_m = 0;
  a.redundant.axis_error_rad = 0;
  a.redundant.fixed_errors = {};
  a.redundant.channel = ChannelErrors{.odr_hz = c.redundant.channel.odr_hz};
  a.alt = AltimeterConfig{.rate_hz = c.alt.rate_hz, .noise_std_m = 0, .bias_m = 0, .bias_std_m = 0, .lag_tau_s = 0};
  a.gnss.pos_white_std_ned_m.setZero();
  a.gnss.pos_gm_std_ned_m.setZero();
  a.gnss.vel_white_std_ned_mps.setZero();
  a.gnss.outlier_probability = 0;
  return a;
}

}  // namespace

void validate(const SensorSuiteConfig& c) {
  validate(c.gyro, "gyro");
  validate(c.accel, "accel");
  check::finite(c.accel.position_b_m, "accel", "position_b_m");
  validate(c.redundant, "redundant");
  validate(c.alt, "alt");
  validate(c.gnss, "gnss");
}

SensorSuite::SensorSuite(const SensorSuiteConfig& config, std::uint64_t seed)
    : config_(as_applied(validated(config))),
      alt_reported_std_m_(config.alt.noise_std_m),
      gnss_reported_pos_std_m_(reported_pos_std_m(config.gnss)),
      gnss_reported_vel_std_mps_(reported_vel_std_mps(config.gnss)),
      gyro_rng_(substream(seed, SensorStream::kGyro)),
      accel_rng_(substream(seed, SensorStream::kAccel)),
      geometry_rng_(substream(seed, SensorStream::kRedundantGeometry)),
      redundant_rng_(substream(seed, SensorStream::kRedundantChannels)),
      alt_rng_(substream(seed, SensorStream::kAltimeter)),
      gnss_rng_(substream(seed, SensorStream::kGnss)),
      gyro_(config_.gyro, gyro_rng_, "gyro"),
      accel_(config_.accel, accel_rng_, "accel"),
      redundant_(config_.redundant, geometry_rng_, redundant_rng_, "redundant"),
      alt_(config_.alt, alt_rng_, "alt"),
      gnss_(config_.gnss, gnss_rng_, "gnss") {}

sensing::CycleSample SensorSuite::measure(const TruthInterval& iv, std::int64_t t_end_us) {
  check_interval(iv);
  const double dt_s = iv.t_end_s - iv.t_begin_s;
  sensing::CycleSample s;
  s.t_us = t_end_us;
  s.dt_us = std::llround(dt_s * 1e6);
  const Eigen::Vector3d rate = interval_average(iv, [](const TruthPoint& p) { return p.omega_ib_b_radps; });
  const Eigen::Vector3d& at = config_.accel.position_b_m;
  const Eigen::Vector3d force = interval_average(iv, [&](const TruthPoint& p) {
    return specific_force_at(at, p.f_b_mps2, p.omega_ib_b_radps, p.domega_ib_b_radps2);
  });
  const RedundantGeometry& geometry = redundant_.true_geometry();
  if (config_.exact) {
    s.gyro_radps = rate;
    s.acc_mps2 = force;
    for (int i = 0; i < sensing::kRedundantChannels; ++i)
      s.a_mps2[i] = average_along(iv, geometry.channels[i]);
    return s;
  }
  const TriadSample gyro = gyro_.apply(rate, dt_s, gyro_rng_);
  const TriadSample acc = accel_.apply(force, dt_s, accel_rng_);
  s.gyro_radps = gyro.value;
  s.acc_mps2 = acc.value;
  for (int k = 0; k < 3; ++k) {
    if (gyro.saturated_axes & (1u << k)) s.saturated |= sensing::saturated_gyro(k);
    if (acc.saturated_axes & (1u << k)) s.saturated |= sensing::saturated_acc(k);
  }
  for (int i = 0; i < sensing::kRedundantChannels; ++i) {
    const ChannelSample a = redundant_.apply(i, average_along(iv, geometry.channels[i]), dt_s, redundant_rng_);
    s.a_mps2[i] = a.value;
    if (a.saturated) s.saturated |= sensing::saturated_channel(i);
  }
  if (s.saturated & sensing::kSaturatedImuMask) s.health |= sensing::kImuSaturated;
  if (s.saturated & sensing::kSaturatedRedundantMask) s.health |= sensing::kRedundantSaturated;
  return s;
}

bool SensorSuite::altimeter(const TruthPoint& truth_at_t, std::int64_t t_us, sensing::AltSample& out) {
  if (!alt_.sample(truth_at_t.h_m, t_us, alt_rng_, out)) return false;
  out.std_m = alt_reported_std_m_;
  return true;
}

bool SensorSuite::gnss(const TruthPoint& truth_at_t, std::int64_t t_us, sensing::GnssFix& out) {
  if (!gnss_.poll(truth_at_t, t_us, gnss_rng_, out)) return false;
  out.pos_std_m = gnss_reported_pos_std_m_;
  out.vel_std_mps = gnss_reported_vel_std_mps_;
  return true;
}

}  // namespace hins::sim
