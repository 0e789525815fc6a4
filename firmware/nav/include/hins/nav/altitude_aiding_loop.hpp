#pragma once
// Altitude aiding of an inertial channel: the classic third-order vertical loop. Without it the
// vertical channel of any INS diverges (gravity's gradient feeds a height error back with
// +2g/R, e-folding every ~9 min, and an accelerometer bias of 50 ug grows 0.25 km in 930 s);
// the altimeter bounds height, vertical velocity and the vertical accelerometer error while the
// horizontal channels stay purely inertial (docs/navigation.md, "Altitude aiding").
//
// With e = h_ins - h_alt, the loop adds
//   dh/dt   += -k1 e       dv_d/dt += k2 e + a_d       da_d/dt = k3 e
// whose error dynamics have the characteristic polynomial s^3 + k1 s^2 + k2 s + k3 (the +2g/R
// term, 3e-6 /s^2, is negligible against k2). All three poles at -1/tau:
//   k1 = 3/tau, k2 = 3/tau^2, k3 = 1/tau^3.
#include <cstdint>

#include "hins/nav/nav_state.hpp"
#include "hins/sensing/aiding_samples.hpp"

namespace hins::nav {

struct AltitudeAidingConfig {
  bool enabled = true;
  // Time constant of the loop: long enough to average the altimeter's noise (0.5 m at 25 Hz
  // leaves ~0.03 m of height noise at 20 s), short enough that a 50 ug vertical bias is estimated
  // within a minute.
  double time_constant_s = 20.0;
  // A sample whose residual exceeds this is not used (a radar altimeter over a cliff, a
  // baro spike): the loop coasts on its bias estimate instead of jumping.
  double max_residual_m = 200.0;
  // No sample used for this long: the loop is stale and coasts on its accelerometer estimate
  // (no residual older than this is fed back).
  double stale_after_s = 1.0;
  // Samples refused this long in a row: the channel, not the altimeter, is wrong (an altimeter
  // spike is brief; an INS whose roll has run away leaves the loop's reach). The height is then
  // reset to the altimeter's and the loop starts over from there (counted as a reacquisition).
  double reacquire_after_s = 2.0;
};

struct AltitudeAidingCheck {
  bool ok = true;
  const char* field = "";
  const char* allowed = "";
};
AltitudeAidingCheck check_config(const AltitudeAidingConfig& cfg);

struct AltitudeAidingCounters {
  std::uint32_t used = 0;
  std::uint32_t rejected = 0;  // residual beyond max_residual_m, or a non-finite sample
  std::uint32_t reacquisitions = 0;  // height reset to the altimeter after reacquire_after_s of refusals
};

class AltitudeAidingLoop {
 public:
  void reset(const AltitudeAidingConfig& cfg);

  // One more altimeter sample (time of validity a.t_us), checked against the channel's height at
  // that time. now_us: the end of the channel's latest interval. Returns whether it is used;
  // after reacquire_after_s of refusals a finite sample resets the channel's height to it.
  bool add_sample(NavState& s, std::int64_t now_us, const sensing::AltSample& a);

  // Once per cycle after the strapdown step (now_us: the end of its interval): feeds the loop
  // back into height and vertical velocity over dt_s, on the residual against the latest used
  // sample (the altimeter runs slower than the cycle).
  void correct(NavState& s, std::int64_t now_us, double dt_s);

  bool active(std::int64_t now_us) const;  // a sample used within stale_after_s
  double residual_m() const { return residual_m_; }
  double accel_correction_down_mps2() const { return accel_down_mps2_; }
  const AltitudeAidingCounters& counters() const { return counters_; }

 private:
  AltitudeAidingConfig cfg_;
  double k1_ = 0, k2_ = 0, k3_ = 0;
  bool have_sample_ = false;
  sensing::AltSample sample_;   // the latest used sample
  double residual_m_ = 0;       // e = h_ins - h_alt at the latest correction
  double accel_down_mps2_ = 0;  // the loop's integral: the vertical acceleration it adds
  std::int64_t last_used_us_ = -1;
  std::int64_t refused_since_us_ = -1;  // first of the current run of refused samples
  AltitudeAidingCounters counters_;
};

}  // namespace hins::nav
