#include "hins/roll/roll_corrector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hins/nav/attitude.hpp"
#include "hins/roll/extremum_fit.hpp"
#include "hins/roll/lift_phase.hpp"

namespace hins::roll {

namespace {

constexpr int kY = static_cast<int>(LateralAxis::y), kZ = static_cast<int>(LateralAxis::z);
// Below this expected lateral force the lift phase is undefined: the raw phase then follows the
// spin rate instead (continuity only: no correction is made without lift).
constexpr double kPhaseLiftFloor_mps2 = 1e-3;

LateralSample lateral(double f, bool missing, bool saturated) { return {f, !missing, !missing && saturated}; }

}  // namespace

void set_lateral_from_sample(const sensing::CycleSample& s, LateralSource source, RollInputs& in) {
  in.t_us = s.t_us;
  in.dt_us = s.dt_us;
  const auto& a = s.a_mps2;  // a1..a9 = a[0..8]
  const bool imu = source == LateralSource::imu;
  const bool missing = (s.health & (imu ? sensing::kImuMissing : sensing::kRedundantMissing)) != 0;
  using sensing::saturated_channel;
  Eigen::Vector2d f = Eigen::Vector2d::Zero();  // along +y, +z
  std::uint32_t bits_y = 0, bits_z = 0;         // the saturation bits of the channels each uses
  switch (source) {
    case LateralSource::redundant_radial:
      f = {a[1], a[2]};
      bits_y = saturated_channel(1);
      bits_z = saturated_channel(2);
      break;
    case LateralSource::redundant_opposite:
      f = {-a[4], -a[5]};
      bits_y = saturated_channel(4);
      bits_z = saturated_channel(5);
      break;
    case LateralSource::redundant_pairs:
      f = {0.5 * (a[1] - a[4]), 0.5 * (a[2] - a[5])};
      bits_y = saturated_channel(1) | saturated_channel(4);
      bits_z = saturated_channel(2) | saturated_channel(5);
      break;
    case LateralSource::imu:
      f = {s.acc_mps2.y(), s.acc_mps2.z()};
      bits_y = sensing::saturated_acc(1);
      bits_z = sensing::saturated_acc(2);
      break;
  }
  const std::uint32_t clipped = sensing::saturated_channels(s);
  in.f_y = lateral(f.x(), missing, (clipped & bits_y) != 0);
  in.f_z = lateral(f.y(), missing, (clipped & bits_z) != 0);
}

const char* to_string(RollRejectReason r) {
  switch (r) {
    case RollRejectReason::none: return "none";
    case RollRejectReason::method_off: return "method_off";
    case RollRejectReason::spin_rate_low: return "spin_rate_low";
    case RollRejectReason::spin_rate_high: return "spin_rate_high";
    case RollRejectReason::no_lift: return "no_lift";
    case RollRejectReason::modulation_unsteady: return "modulation_unsteady";
    case RollRejectReason::lift_unsteady: return "lift_unsteady";
    case RollRejectReason::no_expected_lift: return "no_expected_lift";
    case RollRejectReason::lift_mismatch: return "lift_mismatch";
    case RollRejectReason::saturated: return "saturated";
    case RollRejectReason::window_incomplete: return "window_incomplete";
    case RollRejectReason::poor_fit: return "poor_fit";
    case RollRejectReason::innovation_gate: return "innovation_gate";
  }
  return "?";
}

// What one update() call shares with the per-extremum handlers.
struct RollCorrector::CycleContext {
  const RollInputs& in;
  std::int64_t now = 0;       // history index of this cycle
  double roll_rad = 0;        // ZYX roll of in.q_nb
  double delta_rad = 0;       // seed: the resets made so far this cycle
  RollCorrectionResult& out;
};

RollCorrector::RollCorrector(const RollCorrectionConfig& cfg)
    : cfg_(cfg),
      detectors_{RollExtremumDetector(LateralAxis::y, cfg.hysteresis_mps2),
                 RollExtremumDetector(LateralAxis::z, cfg.hysteresis_mps2)},
      fuser_(cfg.fuser) {}

void RollCorrector::reset() {
  history_.clear();
  for (auto& d : detectors_) d.reset();
  pending_count_ = {};
  fuser_.reset();
  applied_rad_ = 0;
  corrections_ = rejected_ = 0;
}

bool RollCorrector::axis_enabled(LateralAxis axis) const {
  return cfg_.axes == LateralAxes::both || (cfg_.axes == LateralAxes::y) == (axis == LateralAxis::y);
}

RollRejectReason RollCorrector::spin_gate(double w) const {
  if (std::fabs(w) < cfg_.min_spin_rate_radps) return RollRejectReason::spin_rate_low;
  if (std::fabs(w) > cfg_.max_spin_rate_radps) return RollRejectReason::spin_rate_high;
  return RollRejectReason::none;
}

RollCorrectionResult RollCorrector::update(const RollInputs& in) {
  RollCorrectionResult out;
  if (cfg_.method == RollCorrectionMethod::off) {
    out.gate = RollRejectReason::method_off;
    return out;
  }
  const bool refined = cfg_.method == RollCorrectionMethod::refined;
  const double dt_s = static_cast<double>(in.dt_us) * 1e-6;

  // The lift phase this attitude predicts: refined against the expected specific force, seed
  // against the lift straight up (then β is the ZYX roll).
  const Eigen::Vector3d f_n = refined ? in.f_expected_n_mps2 : Eigen::Vector3d(0.0, 0.0, -1.0);
  const Eigen::Vector3d f_b = in.q_nb.conjugate() * f_n;
  const double expected_lift = refined ? lateral_magnitude_mps2(f_b) : 0.0;

  const std::int64_t last = history_.newest();
  const bool contiguous = last >= 0 && history_.at(last).t_us == in.t_us - in.dt_us;
  if (!contiguous) {
    for (auto& d : detectors_) d.reset();
    pending_count_ = {};
  }
  HistoryEntry e;
  e.t_us = in.t_us;
  e.dt_us = in.dt_us;
  e.spin_rate_radps = in.spin_rate_radps;
  e.expected_lift_mps2 = expected_lift;
  e.expected_lift_settled = in.expected_lift_settled;
  const double raw = wrap_pi(lift_phase_rad(f_b) - applied_rad_);
  if (!contiguous) {
    e.phase_rad = raw;
  } else if (!refined || expected_lift > kPhaseLiftFloor_mps2) {
    const double prev = history_.at(last).phase_rad;
    e.phase_rad = prev + wrap_pi(raw - prev);
  } else {
    e.phase_rad = history_.at(last).phase_rad + in.spin_rate_radps * dt_s;
  }
  const LateralSample* lat[2] = {&in.f_y, &in.f_z};
  for (int ax : {kY, kZ}) {
    e.f_mps2[ax] = lat[ax]->f_mps2;
    e.usable[ax] = lat[ax]->valid && !lat[ax]->saturated && std::fabs(lat[ax]->f_mps2) < cfg_.saturation_mps2;
  }
  CycleContext c{in, history_.push(e), nav::euler_from_dcm(in.q_nb.toRotationMatrix())(0), 0.0, out};

  out.gate = spin_gate(in.spin_rate_radps);
  if (out.gate == RollRejectReason::none && refined && expected_lift < cfg_.min_expected_lift_mps2)
    out.gate = RollRejectReason::no_expected_lift;
  if (refined) fuser_.propagate(in.spin_rate_radps * dt_s, dt_s);

  for (int ax : {kY, kZ}) {
    const auto axis = static_cast<LateralAxis>(ax);
    if (!axis_enabled(axis)) continue;
    if (!lat[ax]->valid) {
      detectors_[ax].reset();
      continue;
    }
    ExtremumEvent ev;
    if (detectors_[ax].update(c.now, lat[ax]->f_mps2, ev)) on_extremum(axis, ev, c);
  }

  if (refined) {
    for (int ax : {kY, kZ}) {
      int keep = 0;
      for (int i = 0; i < pending_count_[ax]; ++i) {
        const Pending& p = pending_[ax][i];
        if (c.now >= p.event.index + p.half_window)
          refined_measurement(static_cast<LateralAxis>(ax), p, c);
        else
          pending_[ax][keep++] = p;
      }
      pending_count_[ax] = keep;
    }
    out.delta_roll_rad = fuser_.take_correction();
    out.scale = fuser_.scale();
    out.roll_std_rad = fuser_.roll_std_rad();
  } else {
    out.delta_roll_rad = c.delta_rad;
  }
  out.apply = out.delta_roll_rad != 0.0;
  applied_rad_ = wrap_pi(applied_rad_ + out.delta_roll_rad);
  return out;
}

void RollCorrector::add_record(const RollCorrectionRecord& r, CycleContext& c) {
  if (r.accepted)
    ++corrections_;
  else
    ++rejected_;
  if (c.out.record_count < kMaxRecordsPerCycle) c.out.records[c.out.record_count++] = r;
}

void RollCorrector::on_extremum(LateralAxis axis, const ExtremumEvent& ev, CycleContext& c) {
  if (cfg_.method == RollCorrectionMethod::seed) {
    seed_reset(axis, ev, c);
    return;
  }
  // The fit needs half a revolution after the extremum: queue it.
  const double per_sample =
      std::fabs(history_.at(ev.index).spin_rate_radps) * static_cast<double>(history_.at(ev.index).dt_us) * 1e-6;
  const double max_half = cfg_.max_half_window;
  const double half_rev = per_sample * max_half > std::numbers::pi ? std::numbers::pi / per_sample : max_half;
  const int half = std::max(static_cast<int>(std::lround(half_rev)), kMinHalfWindow);
  const int ax = static_cast<int>(axis);
  if (pending_count_[ax] < static_cast<int>(pending_[ax].size())) {
    pending_[ax][pending_count_[ax]++] = {ev, half};
    return;
  }
  RollCorrectionRecord r;
  r.channel = axis;
  r.kind = ev.kind;
  r.t_applied_us = c.in.t_us;
  r.roll_before_rad = r.roll_after_rad = c.roll_rad;
  r.reason = RollRejectReason::window_incomplete;
  add_record(r, c);
}

void RollCorrector::seed_reset(LateralAxis axis, const ExtremumEvent& ev, CycleContext& c) {
  RollCorrectionRecord r;
  r.channel = axis;
  r.kind = ev.kind;
  r.t_applied_us = c.in.t_us;
  r.amplitude_mps2 = ev.amplitude_mps2;
  r.roll_before_rad = wrap_pi(c.roll_rad + c.delta_rad);
  r.roll_after_rad = r.roll_before_rad;
  const std::int64_t m = ev.index;
  const HistoryEntry& s = history_.at(m);
  r.t_extremum_us = s.t_us - s.dt_us / 2;
  const int ax = static_cast<int>(axis);
  r.reason = spin_gate(s.spin_rate_radps);
  if (r.reason == RollRejectReason::none && ev.amplitude_mps2 < cfg_.min_modulation_mps2)
    r.reason = RollRejectReason::no_lift;
  if (r.reason == RollRejectReason::none &&
      !(std::fabs(ev.amplitude_mps2 - ev.previous_amplitude_mps2) <= cfg_.max_modulation_change * ev.previous_amplitude_mps2))
    r.reason = RollRejectReason::modulation_unsteady;
  if (r.reason == RollRejectReason::none) {
    for (std::int64_t j = m - 1; j <= m + 1; ++j) {
      if (!history_.holds(j) || !history_.at(j).usable[ax]) r.reason = RollRejectReason::saturated;
    }
  }
  if (r.reason == RollRejectReason::none && history_.at(m - 1).t_us != s.t_us - s.dt_us)
    r.reason = RollRejectReason::window_incomplete;
  if (r.reason == RollRejectReason::none) {
    // γ := γ_e at the extreme sample: the sample is the average over its interval, so it stands
    // for the midpoint, where the (lift-up) phase is the mean of the two cycle-end phases.
    const double phase_then = 0.5 * (history_.at(m - 1).phase_rad + s.phase_rad) + applied_rad_ + c.delta_rad;
    const double reset = wrap_pi(marked_lift_phase_rad(axis, ev.kind) - phase_then);
    c.delta_rad += reset;
    r.innovation_rad = reset;
    r.roll_after_rad = wrap_pi(r.roll_before_rad + reset);
    r.accepted = true;
  }
  add_record(r, c);
}

// The fit reads one cycle before its window too (the expected lift at the first sample's midpoint).
bool RollCorrector::lift_settled_over(std::int64_t center, int half_window) const {
  for (std::int64_t i = center - half_window - 1; i <= center + half_window; ++i)
    if (!history_.at(i).expected_lift_settled) return false;
  return true;
}

void RollCorrector::refined_measurement(LateralAxis axis, const Pending& p, CycleContext& c) {
  const ExtremumEvent& ev = p.event;
  RollCorrectionRecord r;
  r.channel = axis;
  r.kind = ev.kind;
  r.t_applied_us = c.in.t_us;
  r.roll_before_rad = r.roll_after_rad = c.roll_rad;
  const HistoryEntry& centre = history_.at(ev.index);
  r.t_extremum_us = centre.t_us - centre.dt_us / 2;

  FitRequest q;
  q.axis = axis;
  q.kind = ev.kind;
  q.center = ev.index;
  q.half_window = p.half_window;
  // With increment feedback the channel's phase already advances at the compensated rate.
  q.scale = cfg_.fuser.scale_feedback == ScaleFeedback::attitude ? fuser_.scale() : 0.0;
  q.group_delay_us = cfg_.group_delay_s * 1e6;
  q.model_mean_drift = cfg_.model_mean_drift;
  ExtremumFit fit;
  const FitStatus status = history_.holds(ev.index) ? fit_extremum(history_, q, fit) : FitStatus::window_incomplete;
  switch (status) {
    case FitStatus::ok: r.reason = RollRejectReason::none; break;
    case FitStatus::window_incomplete: r.reason = RollRejectReason::window_incomplete; break;
    case FitStatus::unusable_sample: r.reason = RollRejectReason::saturated; break;
    case FitStatus::singular: r.reason = RollRejectReason::poor_fit; break;
  }
  if (status == FitStatus::ok) {
    r.t_extremum_us = std::llround(fit.t_extremum_us);
    r.amplitude_mps2 = fit.amplitude_mps2;
    r.reason = spin_gate(centre.spin_rate_radps);
    if (r.reason == RollRejectReason::none && fit.amplitude_mps2 < cfg_.min_modulation_mps2)
      r.reason = RollRejectReason::no_lift;
    if (r.reason == RollRejectReason::none && centre.expected_lift_mps2 < cfg_.min_expected_lift_mps2)
      r.reason = RollRejectReason::no_expected_lift;
    if (r.reason == RollRejectReason::none &&
        (fit.lift_variation > cfg_.max_lift_variation || !lift_settled_over(q.center, q.half_window)))
      r.reason = RollRejectReason::lift_unsteady;
    if (r.reason == RollRejectReason::none &&
        std::fabs(fit.amplitude_mps2 / centre.expected_lift_mps2 - 1.0) > cfg_.max_lift_mismatch)
      r.reason = RollRejectReason::lift_mismatch;
    if (r.reason == RollRejectReason::none && (fit.residual_rms_mps2 > cfg_.max_fit_residual_mps2 ||
                                               std::fabs(fit.offset_rad) > cfg_.max_extremum_offset_rad))
      r.reason = RollRejectReason::poor_fit;
  }
  if (r.reason == RollRejectReason::none) {
    // The raw phase has every correction taken out; adding them all back gives the present
    // solution's phase at the extremum, so z is its roll error there (eq. of the fuser's H).
    const double z = wrap_pi(fit.phase_error_rad + applied_rad_);
    const double dphi_since = history_.at(c.now).phase_rad - fit.raw_phase_rad;
    r.std_rad = std::fmax(fit.std_rad * std::sqrt(cfg_.measurement_variance_inflation), cfg_.min_measurement_std_rad);
    const FuseOutcome o = fuser_.update(z, r.std_rad, dphi_since);
    r.innovation_rad = o.innovation_rad;
    r.accepted = o.accepted;
    if (o.accepted)
      r.roll_after_rad = wrap_pi(r.roll_before_rad - o.roll_update_rad);
    else
      r.reason = RollRejectReason::innovation_gate;
  }
  add_record(r, c);
}

}  // namespace hins::roll
