// Launch detection on the seed's motion through the reference board's sensor models: the IMU's
// noise at rest never looks like a launch, the boost at t = 10 s does, dated to its first sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hins/modes/flight_mode.hpp"
#include "hins/sim/sensor_suite.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::modes {
namespace {

TEST(FlightModeSeedLaunch, BoostIsDetectedFromItsFirstSample) {
  sim::TrajectorySpec t;
  t.start = {.lat_deg = 50.0, .lon_deg = 36.2, .h_m = 1000.0};
  t.segments.push_back({.name = "rest", .duration_s = 10.0});
  t.segments.push_back({.name = "boost + spin-up",
                        .duration_s = 10.0,
                        .accel_body_mps2 = Eigen::Vector3d(20, 0, 0),
                        .euler_accel_dps2 = Eigen::Vector3d(36, 0, 0)});
  t.duration_s = 20.0;
  sim::TruthGenerator truth(t);
  sim::SensorSuite sensors(sim::SensorSuiteConfig{}, 1);
  FlightModeMachine m;
  m.reset(FlightModeConfig{}, 0);
  FlightModeInputs in;
  in.bit = all_tests_passed();
  double max_fx_at_rest = -1e9;
  std::int64_t flight_at_us = -1;
  while (!truth.done()) {
    const sim::TruthInterval& iv = truth.next_interval();
    in.t_us = std::llround(iv.t_end_s * 1e6);
    const sensing::CycleSample s = sensors.measure(iv, in.t_us);
    in.imu_sample = true;
    in.f_b_mps2 = s.acc_mps2;
    in.alignment_done = in.t_us >= 10000000;  // the app's levelling over the 10 s of rest
    if (in.t_us <= 10000000) max_fx_at_rest = std::max(max_fx_at_rest, s.acc_mps2.x());
    if (m.update(in) == FlightMode::flight && flight_at_us < 0) flight_at_us = in.t_us;
  }
  std::printf("seed motion: largest f_x at rest %.3f m/s^2; launch dated %.2f s, flight mode from %.2f s\n",
              max_fx_at_rest, 1e-6 * static_cast<double>(m.launch_time_us()), 1e-6 * static_cast<double>(flight_at_us));
  EXPECT_LT(max_fx_at_rest, 1.0);
  EXPECT_EQ(m.launch_time_us(), 10010000);
  EXPECT_EQ(flight_at_us, 10210000);
  EXPECT_EQ(m.mode(), FlightMode::gnss_lost);  // no receiver in this test: lost 3 s into the flight
}

}  // namespace
}  // namespace hins::modes
