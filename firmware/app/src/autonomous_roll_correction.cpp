#include "hins/app/autonomous_roll_correction.hpp"

#include "hins/roll/lift_phase.hpp"

namespace hins::app {

void AutonomousRollCorrection::reset() {
  corrector_.reset();
  result_ = {};
  scale_ = 0;
  spin_rate_radps_ = 0;
}

nav::ImuIncrement AutonomousRollCorrection::condition(const nav::ImuIncrement& inc) {
  result_ = {};
  nav::ImuIncrement out = inc;
  if (corrector_.config().fuser.scale_feedback == roll::ScaleFeedback::increment) out.dtheta_rad.x() /= 1.0 + scale_;
  spin_rate_radps_ = out.dt_s > 0 ? out.dtheta_rad.x() / out.dt_s : 0.0;
  return out;
}

void AutonomousRollCorrection::correct(const sensing::CycleSample& s, const Eigen::Vector3d& v_lift_ned_mps,
                                       const roll::KinematicAccelerationEstimate& lift_acceleration,
                                       nav::NavState& state) {
  if (corrector_.config().method == roll::RollCorrectionMethod::off) return;
  const roll::LiftAcceleration a_lift = lift_acceleration.estimate(state.q_nb);
  roll::RollInputs in;
  roll::set_lateral_from_sample(s, corrector_.config().source, in);
  in.spin_rate_radps = spin_rate_radps_;
  in.q_nb = state.q_nb;
  in.f_expected_n_mps2 = roll::expected_specific_force_n(state.lat_rad, state.h_m, v_lift_ned_mps, a_lift.a_n_mps2);
  in.expected_lift_settled = a_lift.settled;
  result_ = corrector_.update(in);
  if (result_.apply) state.q_nb = roll::rotated_about_body_x(state.q_nb, result_.delta_roll_rad);
  scale_ = result_.scale;
}

}  // namespace hins::app
