#pragma once
// The kinematic acceleration a_n of expected_specific_force_n, from a GNSS-corrected velocity:
// the velocity difference over the last kWindow_s (a fixed ring of velocities pushed every
// 100 ms), used only when its part across the spin axis exceeds a deadband.
//
// Why a deadband: the refined roll's mean is good to 1e-4 deg in straight flight, and a lateral
// acceleration error δa tilts the expected lift by δa/g (0.06 deg per 0.01 m/s²). Across the
// spin axis, the corrected channel's velocity difference over 4 s errs by 0.0056 m/s² rms in the
// seed flight's cruise (max 0.021, from its 1 Hz fix updates); during the 20 m/s² boost its
// heading error (0.4 deg just after the launch) turns the thrust sideways, up to 0.060 m/s². The
// deadband is therefore 0.05 m/s² + 1 % of |a| (0.25 m/s² in the boost; the largest error is 0.42
// of it): below it a_n is 0 exactly and straight flight keeps the numbers it had. Above it, the whole estimate is used: a manoeuvre of
// 3 m/s² tilts the lift by 17 deg, which the roll would otherwise carry. Only the part across
// the spin axis moves the lateral lift; the part along it (thrust) changes nothing there. A real
// lateral acceleration below the deadband goes unseen (0.05 m/s²: 0.29 deg of tilt).
//
// Why "settled": the estimate is the mean acceleration over the window, so after a step in a it
// is wrong for a whole window (a 3 m/s² onset: 17 deg of expected lift at first). While the
// window's two halves disagree across the spin axis by more than twice the deadband the lift is
// flagged unsettled and the roll block measures nothing (RollInputs::expected_lift_settled); the
// roll then runs on its fused rate for about a window. Why 4 s: the error falls as the window
// grows (2 s: 0.008 m/s² rms, a 0.13 deg roll error in a 3 m/s² manoeuvre; 4 s: 0.057 deg) while
// each change of acceleration blanks the measurements for longer (6 s: mean error 0.002 deg).
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hins::roll {

struct LiftAcceleration {
  Eigen::Vector3d a_n_mps2 = Eigen::Vector3d::Zero();
  bool settled = true;
};

class KinematicAccelerationEstimate {
 public:
  static constexpr double kWindow_s = 4.0;
  static constexpr double kDeadband_mps2 = 0.05;
  static constexpr double kDeadbandPerAccel = 0.01;  // of |a|: the corrected channel's heading error
  static constexpr std::int64_t kPushPeriod_us = 100000;
  static constexpr std::int64_t kPushSlack_us = 5000;  // half a 10 ms cycle: sample-time jitter
  // An update later than this after the previous one is a gap: the window starts again.
  static constexpr std::int64_t kMaxGap_us = 50000;
  static constexpr int kSlots = static_cast<int>(kWindow_s * 1e6 / kPushPeriod_us + 0.5) + 1;  // odd

  void reset() { count_ = 0; }
  // v_ned_mps at t_us, when valid (GNSS valid); invalid clears the window.
  void update(std::int64_t t_us, const Eigen::Vector3d& v_ned_mps, bool valid);
  // For the attitude q_nb: the velocity difference over the window if its part across body x
  // reaches the deadband (kDeadband_mps2 + kDeadbandPerAccel |a|), else 0 and settled (also
  // until the window has filled); unsettled when used and the two halves of the window disagree.
  LiftAcceleration estimate(const Eigen::Quaterniond& q_nb) const;

 private:
  struct Entry {
    std::int64_t t_us = 0;
    Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  };
  const Entry& pushed(int age) const {  // 0: the newest push
    return ring_[static_cast<std::size_t>((newest_ - age + kSlots) % kSlots)];
  }
  std::array<Entry, kSlots> ring_{};
  int count_ = 0;                   // entries pushed since the reset (capped at kSlots)
  int newest_ = -1;                 // slot of the newest push
  Entry latest_;                    // the velocity of the last update
  std::int64_t last_update_us_ = 0;
};

}  // namespace hins::roll
