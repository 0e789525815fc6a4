#pragma once
// The hybrid source of the body rate (seed chapter 4): ω_y, ω_z always from the gyros; ω_x
// from the x-gyro below switch_dps and from the accelerometer pairs above it, where the gyro's
// scale-factor error times the spin rate is what loses roll.
//
// Accelerometer ω_x: the y-pair gives P_y = ⟨ω_x²⟩ + ⟨ω_z²⟩ and the z-pair P_z = ⟨ω_x²⟩ + ⟨ω_y²⟩
// (eq. 3), so ⟨ω_x²⟩ = P_y - ⟨ω_z²⟩ = P_z - ⟨ω_y²⟩ with the small lateral rates from the gyros.
// The two estimates are combined with weights ∝ baseline² (r2+r5)², (r3+r6)²: each pair's error
// is (δA_j + δA_(j+3))/baseline over independent channels of one grade, so these are the
// inverse-variance weights (½, ½ in the seed's layout: half the variance of one pair and 2/3 of
// the full eq. (3), which also spends the x-pair). The gyro terms' error 2|ω_z|·δω_z is
// negligible on a spinning body whose lateral rates are small. Then |⟨ω_x⟩| follows by removing
// the interval variance (interval_moments.hpp) with dω_x/dt from channel 8 (eq. 4), and the
// sign is the sign of the eq.-(5) prediction Ω_x = ω_x,k + ½(dω_x,k + dω_x,k+1)·Δt, whose track
// is the gyro itself while the gyro is selected: the gyro seeds it at every switch.
//
// Switching: to ABINS when the selected |ω_x| >= switch_dps, back below switch_dps -
// hysteresis_dps, and neither sooner than min_dwell_s after the previous switch. Forced, dwell
// or not: ABINS when the x-gyro is saturated (its bit in sensing::saturated_channels, or
// |ω_x| >= gyro_range_dps) or the IMU is missing; the gyro when the redundant block is missing
// or a channel the z-pair estimate needs (a3, a6, a8) is saturated; forced off ABINS by a
// missing redundant block, back to ABINS at its first cycle with the block again, no dwell,
// while |ω_x| >= switch_dps - hysteresis_dps (a dropout is no chatter). A saturated y-pair channel
// (a2, a5) drops that pair only: ω_x then comes from the z pair alone (weight 1), twice the
// variance for that cycle, no switch. a1, a4, a7, a9 do not enter ω_x; f_O_b_mps2 carries
// whatever its channels read (saturated_channels says which clipped). enabled = false: the
// gyro always, and nothing of ABINS is computed.
#include <cstdint>

#include <Eigen/Core>

#include "hins/abins/abins_calibration.hpp"
#include "hins/abins/abins_check.hpp"
#include "hins/abins/abins_geometry.hpp"
#include "hins/abins/calibration_intake.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::abins {

struct AbinsConfig {
  bool enabled = true;
  double switch_dps = 100;  // the seed's final experiment
  // 10 deg/s: ~100x the step between the two sources at the switch (x-gyro scale factor 0.1 %
  // = 0.1 deg/s at 100 deg/s; per-cycle noise ≈0.03 deg/s gyro, ≈0.05 deg/s ABINS), so neither
  // noise nor the hand-over itself bounces the switch back; the seed's spin-up (36 deg/s²)
  // crosses it in 0.28 s.
  double hysteresis_dps = 10;
  // 0.5 s: at most one voluntary switch each way per second even if the rate dithers around
  // the threshold; each switch costs nothing but a log line, so the dwell only limits chatter.
  double min_dwell_s = 0.5;
  double gyro_range_dps = 2000;  // ICM-42688-P full scale
  AbinsGeometry geometry = seed_geometry(0.4);  // nominal
  AbinsCalibration calibration;
  // The module's turntable calibration, sealed with its CRC: when given, init() flies its arms,
  // biases and scale factors instead of the two above (take_calibration); when it fails its
  // check, the nominal values fly and calibration_intake() says so.
  bool has_module_calibration = false;
  calib::ModuleCalibration module_calibration;
};

// Switch parameters, then geometry, then calibration.
AbinsCheck check_config(const AbinsConfig& config);

enum class RateSource : std::uint8_t { gyro = 0, abins = 1 };
constexpr const char* to_string(RateSource s) { return s == RateSource::abins ? "abins" : "gyro"; }

struct RateSourceResult {
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();  // selected ω_ib, interval average
  RateSource source = RateSource::gyro;
  bool switched = false;      // the source changed this cycle
  bool abins_valid = false;   // the accelerometer ω_x and f_O below were computed this cycle
  double abins_omega_x_radps = 0;
  Eigen::Vector3d f_O_b_mps2 = Eigen::Vector3d::Zero();  // eq. (3): specific force at O
  bool degraded = false;      // x-gyro saturated or missing and ABINS invalid: ω_x is the gyro's
};

class HybridRateSwitch {
 public:
  // Checks the configuration (check_config), takes the module calibration in; update() may only
  // run after an ok. Resets state.
  AbinsCheck init(const AbinsConfig& config);
  RateSourceResult update(const sensing::CycleSample& s);

  RateSource source() const { return source_; }
  std::uint32_t switch_count() const { return switch_count_; }
  double time_in_abins_s() const { return static_cast<double>(time_in_abins_us_) * 1e-6; }
  const CalibrationIntake& calibration_intake() const { return intake_; }

 private:
  struct XRate {
    double omega = 0, domega = 0;
  };
  XRate abins_x_rate(const sensing::CycleSample& s, Eigen::Vector3d& f_O, double dt_s, double weight_y) const;
  double spacing(const sensing::CycleSample& s, double dt_s) const;

  AbinsConfig config_;  // as flown: geometry and calibration after the intake
  CalibrationIntake intake_;
  AbinsArms arms_;
  double switch_radps_ = 0, release_radps_ = 0, range_radps_ = 0, weight_y_ = 0.5;
  std::int64_t dwell_us_ = 0;

  RateSource source_ = RateSource::gyro;
  bool has_previous_ = false;
  Eigen::Vector3d previous_gyro_ = Eigen::Vector3d::Zero();
  std::int64_t previous_t_us_ = 0, previous_dt_us_ = 0;  // the previous interval (t - dt, t]
  bool dropped_out_ = false;  // in ABINS until the redundant block went missing
  XRate track_;  // eq. (5) track of the selected ω_x
  std::int64_t since_switch_us_ = 0;
  std::uint32_t switch_count_ = 0;
  std::int64_t time_in_abins_us_ = 0;
};

}  // namespace hins::abins
