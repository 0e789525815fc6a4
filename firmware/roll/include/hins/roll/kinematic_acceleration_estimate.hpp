#pragma once
// The kinematic acceleration a_n of expected_specific_force_n, from a GNSS-corrected velocity:
// the velocity difference over the last window_s (a fixed ring of velocities pushed every
// 100 ms), used only when its part across the spin axis exceeds a deadband.
//
// Why a deadband: the refined roll's mean is good to 1e-4 deg in straight flight, and a lateral
// acceleration error δa tilts the expected lift by δa/g (0.06 deg per 0.01 m/s²). The corrected
// channel's velocity difference over 2 s scatters by 0.008 m/s² east in cruise (max 0.035 over
// the 930 s seed flight, from its 1 Hz fix updates); during the 20 m/s² boost its heading error
// (0.4 deg just after the launch) turns the thrust sideways, up to 0.09 m/s². The deadband is
// therefore 0.05 m/s² + 1 % of |a| (0.25 m/s² in the boost): below it a_n is 0 exactly and
// straight flight keeps the numbers it had. Above it, the whole estimate is used: a manoeuvre of
// 3 m/s² tilts the lift by 17 deg, which the roll would otherwise carry. Only the part across
// the spin axis moves the lateral lift; the part along it (thrust) changes nothing there.
// The estimate is the mean acceleration over the window, so it lags a step in a by window_s/2,
// and a real lateral acceleration below the deadband goes unseen (0.05 m/s²: 0.29 deg of tilt).
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hins::roll {

class KinematicAccelerationEstimate {
 public:
  static constexpr double kWindow_s = 2.0;
  static constexpr double kDeadband_mps2 = 0.05;
  static constexpr double kDeadbandPerAccel = 0.01;  // of |a|: the corrected channel's heading error
  static constexpr std::int64_t kPushPeriod_us = 100000;
  static constexpr std::int64_t kPushSlack_us = 5000;  // half a 10 ms cycle: sample-time jitter
  // An update later than this after the previous one is a gap: the window starts again.
  static constexpr std::int64_t kMaxGap_us = 50000;
  static constexpr int kSlots = static_cast<int>(kWindow_s * 1e6 / kPushPeriod_us + 0.5) + 1;

  void reset() { count_ = 0; }
  // v_ned_mps at t_us, when valid (GNSS valid); invalid clears the window.
  void update(std::int64_t t_us, const Eigen::Vector3d& v_ned_mps, bool valid);
  // a_n for the attitude q_nb: the velocity difference over the window if its part across body x
  // reaches the deadband (kDeadband_mps2 + kDeadbandPerAccel |a|), else 0 (also until the window
  // has filled).
  Eigen::Vector3d a_n_mps2(const Eigen::Quaterniond& q_nb) const;

 private:
  struct Entry {
    std::int64_t t_us = 0;
    Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  };
  std::array<Entry, kSlots> ring_{};
  int count_ = 0;                   // entries pushed since the reset (capped at kSlots)
  int newest_ = -1;                 // slot of the newest push
  Entry latest_;                    // the velocity of the last update
  std::int64_t last_update_us_ = 0;
};

}  // namespace hins::roll
