#pragma once
// The roll-correction block of the autonomous channel, one call per 100 Hz cycle after the
// channel's strapdown step. It returns the rotation about body x to apply to the channel's
// attitude now (rotated_about_body_x) and a record per extremum for roll_corrections.csv.
//
//   seed:    each trustworthy extremum resets the roll: the lift phase at the extreme sample's
//            midpoint becomes the marked one (roll_extremum_detector.hpp), lift assumed straight
//            up, carried to the present by the channel's own increments since then.
//   refined: each extremum is fitted (extremum_fit.hpp) half a revolution later, against the
//            lift direction the navigation solution expects, and fused (roll_measurement_fuser.hpp);
//            the estimated roll-rate scale error is removed every cycle (ScaleFeedback).
//
// The caller must apply every returned delta_roll_rad to the attitude it passes next cycle: the
// block keeps the sum of what it asked for and takes it out of its phase history again.
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hins/roll/lateral_history.hpp"
#include "hins/roll/roll_correction_config.hpp"
#include "hins/roll/roll_extremum_detector.hpp"
#include "hins/roll/roll_measurement_fuser.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::roll {

struct LateralSample {
  double f_mps2 = 0;  // specific force along the body axis (+y or +z), interval average
  bool valid = false;
  bool saturated = false;
};

struct RollInputs {
  std::int64_t t_us = 0, dt_us = 0;  // the interval (t_us - dt_us, t_us] of the samples
  LateralSample f_y, f_z;
  double spin_rate_radps = 0;  // ω_x the channel integrates (gyro, or ABINS above its switch rate)
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  // the channel's attitude at t_us
  // The specific force the navigation solution expects, NED (expected_specific_force_n); refined only.
  Eigen::Vector3d f_expected_n_mps2 = Eigen::Vector3d::Zero();
  // false while the kinematic acceleration in it is still changing (its estimate lags, e.g.
  // KinematicAccelerationEstimate): no fit window holding such a cycle is measured (lift_unsteady).
  bool expected_lift_settled = true;
};

// Sets t_us, dt_us, f_y and f_z from the cycle sample (LateralSource has the channels). Valid
// unless the source is missing; each saturated when a channel it is made of is
// (sensing::saturated_channels): a clipped y channel costs the y extrema only, z keeps correcting.
void set_lateral_from_sample(const sensing::CycleSample& s, LateralSource source, RollInputs& in);

enum class RollRejectReason : std::uint8_t {
  none,
  method_off,
  spin_rate_low,
  spin_rate_high,
  no_lift,            // modulation below min_modulation_mps2 (or unknown: the first extremum)
  modulation_unsteady,  // seed: the half-swing changed by more than max_modulation_change
  lift_unsteady,      // refined: the expected lift varies over the window beyond max_lift_variation,
                      // or the caller flagged it unsettled there (RollInputs::expected_lift_settled)
  no_expected_lift,   // the navigation solution expects no lateral lift (refined)
  lift_mismatch,      // the fitted amplitude is not the lateral lift the solution expects (refined)
  saturated,          // a sample used is saturated or missing
  window_incomplete,  // the fit window is not in the history (start, gap)
  poor_fit,           // residual or fitted extremum offset out of bounds, or a singular fit
  innovation_gate,    // the fuser rejected the measurement
};
const char* to_string(RollRejectReason r);  // the enumerator name

struct RollCorrectionRecord {
  std::int64_t t_extremum_us = 0;  // the extremum: extreme sample's midpoint (seed), fitted (refined)
  std::int64_t t_applied_us = 0;
  LateralAxis channel = LateralAxis::z;
  ExtremumKind kind = ExtremumKind::min;
  double roll_before_rad = 0;  // ZYX roll of the attitude passed in
  double roll_after_rad = 0;   // after this record's correction (= before when rejected)
  double innovation_rad = 0;   // seed: the reset itself; refined: the fuser's innovation
  double std_rad = 0;          // refined: the measurement's 1-σ
  double amplitude_mps2 = 0;
  bool accepted = false;
  RollRejectReason reason = RollRejectReason::none;
};

inline constexpr int kMaxRecordsPerCycle = 4;

struct RollCorrectionResult {
  bool apply = false;
  double delta_roll_rad = 0;  // rotation about body x to apply now
  RollRejectReason gate = RollRejectReason::none;  // why this cycle could not correct, none if it could
  int record_count = 0;
  std::array<RollCorrectionRecord, kMaxRecordsPerCycle> records{};
  // Refined: the estimated roll-rate scale error ŝ. With ScaleFeedback::increment the caller
  // divides the x component of the next gyro increments by (1 + scale).
  double scale = 0;
  double roll_std_rad = 0;  // refined: 1-σ of the roll error after this cycle
};

class RollCorrector {
 public:
  explicit RollCorrector(const RollCorrectionConfig& cfg);  // cfg must pass check_config
  void reset();
  RollCorrectionResult update(const RollInputs& in);

  const RollCorrectionConfig& config() const { return cfg_; }
  std::uint32_t corrections() const { return corrections_; }  // accepted records
  std::uint32_t rejected() const { return rejected_; }        // rejected records

 private:
  struct Pending {
    ExtremumEvent event;
    int half_window = 0;
  };
  struct CycleContext;

  void on_extremum(LateralAxis axis, const ExtremumEvent& ev, CycleContext& c);
  void seed_reset(LateralAxis axis, const ExtremumEvent& ev, CycleContext& c);
  void refined_measurement(LateralAxis axis, const Pending& p, CycleContext& c);
  bool lift_settled_over(std::int64_t center, int half_window) const;
  RollRejectReason spin_gate(double spin_rate_radps) const;
  bool axis_enabled(LateralAxis axis) const;
  void add_record(const RollCorrectionRecord& r, CycleContext& c);

  RollCorrectionConfig cfg_;
  LateralHistory history_;
  std::array<RollExtremumDetector, 2> detectors_;
  std::array<std::array<Pending, 4>, 2> pending_{};
  std::array<int, 2> pending_count_{};
  RollMeasurementFuser fuser_;
  double applied_rad_ = 0;  // every delta handed out so far, wrapped
  std::uint32_t corrections_ = 0, rejected_ = 0;
};

}  // namespace hins::roll
