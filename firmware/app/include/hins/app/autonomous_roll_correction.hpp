#pragma once
// The roll-correction block wired to the autonomous channel (docs/roll-correction.md): the glue
// between the channel's strapdown step and hins::roll::RollCorrector, so the composition root
// gains two calls per cycle.
//
//   autonomous_.update(roll_.condition(increment));          // before the step
//   roll_.correct(sample, v_lift_ned_mps, lift_acceleration, autonomous_.mutable_state());  // after it
//
// condition() takes the estimated roll-rate scale error out of the x increment when the config
// asks for increment feedback, and keeps the spin rate the channel integrates (the hybrid
// switch's ω_x, after that feedback): the detector's spin gate and the refined fit's phase are
// the channel's own. correct() rotates the attitude about body x by what the block returns.
#include <cstdint>

#include <Eigen/Core>

#include "hins/nav/nav_state.hpp"
#include "hins/roll/kinematic_acceleration_estimate.hpp"
#include "hins/roll/roll_corrector.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::app {

class AutonomousRollCorrection {
 public:
  explicit AutonomousRollCorrection(const roll::RollCorrectionConfig& cfg) : corrector_(cfg) {}
  void reset();

  nav::ImuIncrement condition(const nav::ImuIncrement& inc);
  // v_lift_ned_mps and lift_acceleration: the velocity and kinematic acceleration the expected
  // lift is formed with (expected_specific_force_n: eq. (1) with the Coriolis and transport
  // terms); the channel's own velocity and 0 until a corrected channel provides better ones. The
  // acceleration is estimated here, for the channel's attitude, and only when a method runs.
  void correct(const sensing::CycleSample& s, const Eigen::Vector3d& v_lift_ned_mps,
               const roll::KinematicAccelerationEstimate& lift_acceleration, nav::NavState& state);

  // This cycle's result (records for roll_corrections.csv); cleared by condition().
  const roll::RollCorrectionResult& result() const { return result_; }
  std::uint32_t corrections() const { return corrector_.corrections(); }
  std::uint32_t rejected() const { return corrector_.rejected(); }

 private:
  roll::RollCorrector corrector_;
  roll::RollCorrectionResult result_;
  double scale_ = 0;  // ŝ of the last cycle
  double spin_rate_radps_ = 0;
};

}  // namespace hins::app
