#include "hins/nav/altitude_aiding_loop.hpp"

#include <cmath>

namespace hins::nav {

AltitudeAidingCheck check_config(const AltitudeAidingConfig& cfg) {
  if (!(cfg.time_constant_s >= 1.0 && cfg.time_constant_s <= 1000.0))
    return {false, "time_constant_s", "[1, 1000] s"};
  if (!(cfg.max_residual_m > 0.0 && cfg.max_residual_m <= 1e5)) return {false, "max_residual_m", "(0, 100000] m"};
  if (!(cfg.stale_after_s > 0.0 && cfg.stale_after_s <= 600.0)) return {false, "stale_after_s", "(0, 600] s"};
  if (!(cfg.reacquire_after_s > 0.0 && cfg.reacquire_after_s <= 600.0))
    return {false, "reacquire_after_s", "(0, 600] s"};
  return {};
}

namespace {

// e = h_ins - h_alt at the sample's time: the sample is older than the channel's state by up to
// a sample period (40 ms at 25 Hz: 4 m of height in a 100 m/s climb), so the height is carried
// back along the vertical velocity.
double residual(const NavState& s, std::int64_t now_us, const sensing::AltSample& a) {
  const double age_s = static_cast<double>(now_us - a.t_us) * 1e-6;
  return s.h_m + s.v_ned_mps.z() * age_s - a.h_m;
}

}  // namespace

void AltitudeAidingLoop::reset(const AltitudeAidingConfig& cfg) {
  cfg_ = cfg;
  const double tau = cfg.time_constant_s;
  k1_ = 3.0 / tau;
  k2_ = 3.0 / (tau * tau);
  k3_ = 1.0 / (tau * tau * tau);
  have_sample_ = false;
  sample_ = {};
  residual_m_ = accel_down_mps2_ = 0;
  last_used_us_ = refused_since_us_ = -1;
  counters_ = {};
}

bool AltitudeAidingLoop::add_sample(NavState& s, std::int64_t now_us, const sensing::AltSample& a) {
  if (!cfg_.enabled) return false;
  const double e = residual(s, now_us, a);
  if (!std::isfinite(e) || a.t_us > now_us) {
    ++counters_.rejected;
    return false;
  }
  if (std::fabs(e) > cfg_.max_residual_m) {
    ++counters_.rejected;
    if (refused_since_us_ < 0) refused_since_us_ = now_us;
    if (static_cast<double>(now_us - refused_since_us_) * 1e-6 < cfg_.reacquire_after_s) return false;
    // Reacquire: the channel's height jumps to the altimeter's, the loop starts over from it.
    s.h_m -= e;
    accel_down_mps2_ = 0;
    ++counters_.reacquisitions;
  }
  refused_since_us_ = -1;
  sample_ = a;
  have_sample_ = true;
  last_used_us_ = now_us;
  ++counters_.used;
  return true;
}

void AltitudeAidingLoop::correct(NavState& s, std::int64_t now_us, double dt_s) {
  if (!cfg_.enabled || !have_sample_ || !(dt_s > 0.0)) return;
  if (!active(now_us)) {  // stale: coast on the learnt vertical acceleration only
    s.v_ned_mps.z() += accel_down_mps2_ * dt_s;
    return;
  }
  // Between samples the residual is re-evaluated against the held sample: the height the loop
  // has just fed back is in it, so nothing is fed back twice.
  const double e = residual(s, now_us, sample_);
  residual_m_ = e;
  accel_down_mps2_ += k3_ * e * dt_s;
  s.h_m -= k1_ * e * dt_s;
  s.v_ned_mps.z() += (k2_ * e + accel_down_mps2_) * dt_s;
}
bool AltitudeAidingLoop::active(std::int64_t now_us) const {
  return cfg_.enabled && last_used_us_ >= 0 &&
         static_cast<double>(now_us - last_used_us_) * 1e-6 <= cfg_.stale_after_s;
}

}  // namespace hins::nav
