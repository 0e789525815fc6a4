#pragma once
// A simulated flight for the filter tests: truth (hins_sim_truth) -> sensor models
// (hins_sim_sensors) -> levelling at rest -> the corrected channel (fusion::CorrectedChannel, the
// wiring the app uses). Host test code.
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "hins/fusion/corrected_channel.hpp"
#include "hins/fusion/ned_offset.hpp"
#include "hins/nav/attitude.hpp"
#include "hins/nav/static_alignment.hpp"
#include "hins/sim/sensor_suite.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::fusion::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline nav::NavState nav_state(const sim::TruthPoint& p) {
  nav::NavState s;
  s.lat_rad = p.lat_rad;
  s.lon_rad = p.lon_rad;
  s.h_m = p.h_m;
  s.v_ned_mps = p.v_ned_mps;
  s.q_nb = p.q_nb;
  return s;
}

// The seed's chapter-4 motion: rest, 20 s boost at 20 m/s^2 with the spin brought to 360 deg/s
// over its first 10 s, then level cruise at constant height (SEED-METHOD.md, chapter 4).
inline sim::TrajectorySpec seed_trajectory(double cruise_s, double spin_dps = 360.0) {
  sim::TrajectorySpec t;
  t.start.lat_deg = 50.0;
  t.start.lon_deg = 36.2;
  t.start.h_m = 1000.0;
  t.segments.push_back({.name = "rest", .duration_s = 10.0});
  t.segments.push_back({.name = "boost + spin-up",
                        .duration_s = 10.0,
                        .accel_body_mps2 = Eigen::Vector3d(20, 0, 0),
                        .euler_accel_dps2 = Eigen::Vector3d(spin_dps / 10.0, 0, 0)});
  t.segments.push_back({.name = "boost", .duration_s = 10.0, .accel_body_mps2 = Eigen::Vector3d(20, 0, 0)});
  t.segments.push_back({.name = "cruise", .duration_s = cruise_s, .hold_height = true});
  t.duration_s = 30.0 + cruise_s;
  // A coarser truth grid than the reference's 10 RK4 steps and 20 x 3 averaging nodes per cycle:
  // the data generation, not the filter, dominates these tests (5x faster; a debug build is
  // slow enough). 4 x 3 Gauss nodes still average the 0.9 deg of roll per sub-interval exactly
  // to far below the sensor noise.
  t.steps_per_cycle = 2;
  t.average_subintervals = 4;
  return t;
}

struct FixRecord {
  double t_s = 0;  // arrival
  sensing::GnssFix fix;
  UpdateResult result;
};

struct FlightSetup {
  sim::TrajectorySpec trajectory = seed_trajectory(60.0);
  sim::SensorSuiteConfig sensors;  // the reference board (x-gyro scale factor 0.1 %)
  FusionConfig filter;
  std::uint64_t seed = 1;
  double align_s = 10.0;
};

class FusionFlight {
 public:
  // A hook sees every fix that arrives once the filter runs; false drops it.
  using FixHook = std::function<bool(sensing::GnssFix&)>;

  explicit FusionFlight(const FlightSetup& s) : setup_(s), truth_(s.trajectory), sensors_(s.sensors, s.seed) {}

  // Flies cycles until the truth reaches t_s (or ends); false when the trajectory is done.
  bool run_until(double t_s, const FixHook& hook = {}) {
    while (!truth_.done() && now_.t_s < t_s - 1e-9) step(hook);
    return !truth_.done();
  }

  const sim::TruthPoint& truth() const { return now_; }
  const nav::NavState& nav() const { return channel_.state(); }
  const GnssInsFilter& filter() const { return channel_.filter(); }
  const ImuCompensation& compensation() const { return channel_.compensation(); }
  const sim::SensorSuite& sensors() const { return sensors_; }
  const std::vector<FixRecord>& fixes() const { return fixes_; }
  bool filter_running() const { return channel_.running(); }

  // Errors "estimate minus truth", the filter's conventions (error_state.hpp).
  Eigen::Vector3d position_error_ned_m() const {
    return ned_offset_m(nav().lat_rad, nav().lon_rad, nav().h_m, now_.lat_rad, now_.lon_rad, now_.h_m);
  }
  Eigen::Vector3d velocity_error_mps() const { return nav().v_ned_mps - now_.v_ned_mps; }
  Eigen::Vector3d attitude_error_rad() const {
    return -nav::rotation_vector_from_quat(nav().q_nb * now_.q_nb.conjugate());
  }
  // The x-gyro scale factor the channel now believes in (compensation plus pending estimate).
  double scale_factor_estimate() const {
    return channel_.compensation().gyro_scale_x + channel_.filter().error_state()(kGyroScaleX);
  }
  double scale_factor_truth() const { return setup_.sensors.gyro.scale_factor.x(); }

 private:
  void step(const FixHook& hook) {
    const sim::TruthInterval& iv = truth_.next_interval();
    const std::int64_t t_us = std::llround(iv.t_end_s * 1e6);
    const sensing::CycleSample sample = sensors_.measure(iv, t_us);
    now_ = iv.end;
    nav::ImuIncrement inc{1e-6 * static_cast<double>(sample.dt_us), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    inc.dtheta_rad = sample.gyro_radps * inc.dt_s;
    inc.dv_mps = sample.acc_mps2 * inc.dt_s;
    sensing::GnssFix fix;
    const bool have_fix = sensors_.gnss(iv.end, t_us, fix);
    if (!channel_.running()) {
      align_.add(inc);
      if (iv.t_end_s >= setup_.align_s - 1e-9) {
        const sim::TruthPoint& p0 = truth_.initial();
        nav::NavState s;
        if (align_.solve(p0.lat_rad, p0.lon_rad, p0.h_m, p0.yaw_rad, s)) (void)channel_.start(s, t_us, setup_.filter);
      }
      return;
    }
    channel_.step(inc, t_us);
    if (have_fix && (!hook || hook(fix))) fixes_.push_back({iv.t_end_s, fix, channel_.fuse(fix)});
  }

  FlightSetup setup_;
  sim::TruthGenerator truth_;
  sim::SensorSuite sensors_;
  sim::TruthPoint now_;
  nav::StaticAlignment align_;
  CorrectedChannel channel_;
  std::vector<FixRecord> fixes_;
};

}  // namespace hins::fusion::test
