#include "hins/modes/flight_mode.hpp"

#include <algorithm>
#include <cmath>

namespace hins::modes {
namespace {

std::int64_t to_us(double s) { return std::llround(s * 1e6); }

// The first failed test names the fault; none failed: bit_passed.
TransitionReason bit_verdict(const BuiltInTestResult& b) {
  if (!b.imu_id_ok) return TransitionReason::bit_imu_id;
  if (!b.accel_ids_ok) return TransitionReason::bit_accel_id;
  if (!b.imu_self_test_ok) return TransitionReason::bit_imu_self_test;
  if (!b.accel_self_test_ok) return TransitionReason::bit_accel_self_test;
  if (!b.calibration_ok) return TransitionReason::bit_calibration;
  if (!b.clocks_ok) return TransitionReason::bit_clock;
  return TransitionReason::bit_passed;
}

}  // namespace

void FlightModeMachine::reset(const FlightModeConfig& cfg, std::int64_t t_us) {
  cfg_ = cfg;
  mode_ = FlightMode::bit;
  last_ = FlightModeTransition{t_us, FlightMode::bit, FlightMode::bit, TransitionReason::none};
  bit_start_us_ = t_us;
  run_start_us_ = last_sample_us_ = last_fix_us_ = launch_us_ = -1;
}

void FlightModeMachine::enter(FlightMode to, TransitionReason why, std::int64_t t_us) {
  last_ = FlightModeTransition{t_us, mode_, to, why};
  mode_ = to;
}

bool FlightModeMachine::launch_run(const FlightModeInputs& in) {
  // A missing sample breaks the run: the persistence must be seen, not assumed.
  if (!in.imu_sample || !(in.f_b_mps2.x() > cfg_.launch_accel_x_mps2)) {
    run_start_us_ = -1;
    return false;
  }
  if (run_start_us_ < 0) run_start_us_ = in.t_us;
  return in.t_us - run_start_us_ >= to_us(cfg_.launch_persistence_s);
}

FlightMode FlightModeMachine::update(const FlightModeInputs& in) {
  if (mode_ == FlightMode::fault) return mode_;
  if (in.imu_sample) last_sample_us_ = in.t_us;
  if (in.gnss_fix_used) last_fix_us_ = in.t_us;
  if (mode_ == FlightMode::bit) {
    if (in.bit.complete) {
      const TransitionReason v = bit_verdict(in.bit);
      enter(v == TransitionReason::bit_passed ? FlightMode::align : FlightMode::fault, v, in.t_us);
    } else if (in.t_us - bit_start_us_ >= to_us(cfg_.bit_timeout_s)) {
      enter(FlightMode::fault, TransitionReason::bit_timeout, in.t_us);
    }
    return mode_;
  }
  // The IMU's silence is timed from its first sample: the chips' start-up (self-tests, filter
  // settling, 1.8 s on the reference board) may outlast the built-in test, and a levelling that
  // gets too few samples refuses on its own (align_failed).
  if (last_sample_us_ >= 0 && in.t_us - last_sample_us_ >= to_us(cfg_.imu_lost_after_s)) {
    enter(FlightMode::fault, TransitionReason::imu_lost, in.t_us);
    return mode_;
  }
  const bool launch = launch_run(in);
  switch (mode_) {
    case FlightMode::align:
      if (launch) {
        enter(FlightMode::fault, TransitionReason::launch_during_alignment, in.t_us);
      } else if (in.alignment_done) {
        enter(FlightMode::ready, TransitionReason::alignment_complete, in.t_us);
      }
      break;
    case FlightMode::ready:
      if (launch) {
        launch_us_ = run_start_us_;
        enter(FlightMode::flight, TransitionReason::launch_detected, in.t_us);
      }
      break;
    case FlightMode::flight:
      // Timed from the later of the last used fix and the launch: a receiver that never had a
      // fix is reported lost gnss_lost_after_s into the flight.
      if (in.t_us - std::max(last_fix_us_, last_.t_us) >= to_us(cfg_.gnss_lost_after_s))
        enter(FlightMode::gnss_lost, TransitionReason::gnss_timeout, in.t_us);
      break;
    case FlightMode::gnss_lost:
      if (in.gnss_fix_used) enter(FlightMode::flight, TransitionReason::gnss_recovered, in.t_us);
      break;
    case FlightMode::bit:
    case FlightMode::fault:
      break;
  }
  return mode_;
}

}  // namespace hins::modes
