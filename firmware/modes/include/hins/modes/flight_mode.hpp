#pragma once
// Flight modes of the firmware and why it changes between them (docs/fusion.md, "Flight modes"):
//   bit --(all power-up tests pass)--> align --(levelling solved)--> ready
//   ready --(specific force along x above threshold for the persistence time)--> flight
//   flight <--(no accepted GNSS fix for gnss_lost_after_s / an accepted fix)--> gnss_lost
//   any failed test, BIT timeout, launch during alignment, lost IMU (no sample for imu_lost_after_s
//   once samples have started) --> fault (latched)
#include <cstdint>

#include <Eigen/Core>

namespace hins::modes {

enum class FlightMode : std::uint8_t { bit, align, ready, flight, gnss_lost, fault };

constexpr const char* to_string(FlightMode m) {
  switch (m) {
    case FlightMode::bit: return "bit";
    case FlightMode::align: return "align";
    case FlightMode::ready: return "ready";
    case FlightMode::flight: return "flight";
    case FlightMode::gnss_lost: return "gnss_lost";
    case FlightMode::fault: return "fault";
  }
  return "unknown";
}

enum class TransitionReason : std::uint8_t {
  none,
  bit_passed,
  bit_imu_id,            // the IMU's identity register did not match
  bit_accel_id,          // an accelerometer chip's identity did not match
  bit_imu_self_test,
  bit_accel_self_test,
  bit_calibration,       // calibration file missing or invalid
  bit_clock,             // clocks (tick, sample time tags) not running as configured
  bit_timeout,           // the tests did not report within bit_timeout_s
  alignment_complete,
  launch_detected,
  launch_during_alignment,  // the vehicle moved before levelling finished: the attitude is unknown
  gnss_timeout,
  gnss_recovered,
  imu_lost,              // no IMU sample for imu_lost_after_s
};

constexpr const char* to_string(TransitionReason r) {
  switch (r) {
    case TransitionReason::none: return "none";
    case TransitionReason::bit_passed: return "bit_passed";
    case TransitionReason::bit_imu_id: return "bit_imu_id";
    case TransitionReason::bit_accel_id: return "bit_accel_id";
    case TransitionReason::bit_imu_self_test: return "bit_imu_self_test";
    case TransitionReason::bit_accel_self_test: return "bit_accel_self_test";
    case TransitionReason::bit_calibration: return "bit_calibration";
    case TransitionReason::bit_clock: return "bit_clock";
    case TransitionReason::bit_timeout: return "bit_timeout";
    case TransitionReason::alignment_complete: return "alignment_complete";
    case TransitionReason::launch_detected: return "launch_detected";
    case TransitionReason::launch_during_alignment: return "launch_during_alignment";
    case TransitionReason::gnss_timeout: return "gnss_timeout";
    case TransitionReason::gnss_recovered: return "gnss_recovered";
    case TransitionReason::imu_lost: return "imu_lost";
  }
  return "unknown";
}

// Power-up built-in test as the app reports it; complete = every test has run.
struct BuiltInTestResult {
  bool complete = false;
  bool imu_id_ok = false;
  bool accel_ids_ok = false;
  bool imu_self_test_ok = false;
  bool accel_self_test_ok = false;
  bool calibration_ok = false;
  bool clocks_ok = false;
};

// Every test run and passed: what a platform without sensors of its own to test reports (samples
// injected after the drivers), and where a board's report starts before its failures.
constexpr BuiltInTestResult all_tests_passed() { return {true, true, true, true, true, true, true}; }

struct FlightModeInputs {
  std::int64_t t_us = 0;  // cycle time, firmware clock
  BuiltInTestResult bit;
  bool imu_sample = false;                               // the cycle had an IMU sample
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();    // its mean specific force, body FRD
  bool alignment_done = false;                           // the levelling has solved
  bool gnss_fix_used = false;                            // the filter accepted a fix in this cycle
};

struct FlightModeConfig {
  // Launch: f_x above the threshold in every sample for the persistence time. The seed's boost
  // is 20 m/s^2; a knock on the rail is a spike of tens of ms.
  double launch_accel_x_mps2 = 15.0;
  double launch_persistence_s = 0.2;
  double gnss_lost_after_s = 3.0;
  double imu_lost_after_s = 0.1;
  double bit_timeout_s = 5.0;
};

struct FlightModeTransition {
  std::int64_t t_us = 0;
  FlightMode from = FlightMode::bit, to = FlightMode::bit;
  TransitionReason reason = TransitionReason::none;
};

class FlightModeMachine {
 public:
  void reset(const FlightModeConfig& cfg, std::int64_t t_us);  // enters bit at t_us
  FlightMode update(const FlightModeInputs& in);              // once per cycle
  FlightMode mode() const { return mode_; }
  const FlightModeTransition& last_transition() const { return last_; }
  bool launched() const { return launch_us_ >= 0; }
  // A launch-like run of samples has begun but not yet persisted (it may still be a knock).
  bool launch_pending() const { return !launched() && run_start_us_ >= 0; }
  // First sample of the persistent run that detected the launch (-1 before): the hand-over time.
  std::int64_t launch_time_us() const { return launch_us_; }

 private:
  void enter(FlightMode to, TransitionReason why, std::int64_t t_us);
  bool launch_run(const FlightModeInputs& in);  // updates the run; true once it has persisted

  FlightModeConfig cfg_;
  FlightMode mode_ = FlightMode::bit;
  FlightModeTransition last_;
  std::int64_t bit_start_us_ = 0;
  std::int64_t run_start_us_ = -1;   // first sample of the current above-threshold run
  std::int64_t last_sample_us_ = -1;
  std::int64_t last_fix_us_ = -1;    // arrival cycle of the latest used fix
  std::int64_t launch_us_ = -1;
};

}  // namespace hins::modes
