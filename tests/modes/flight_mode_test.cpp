// The flight-mode state machine, cycle by cycle at 100 Hz.
#include <gtest/gtest.h>

#include <string_view>

#include "hins/modes/flight_mode.hpp"

namespace hins::modes {
namespace {

constexpr std::int64_t kCycleUs = 10000;
constexpr double kG = 9.81;

BuiltInTestResult all_passed() { return all_tests_passed(); }

// Drives the machine at 100 Hz; each cycle's inputs come from the fields below.
class Rig {
 public:
  explicit Rig(const FlightModeConfig& cfg = {}) { m.reset(cfg, 0); }
  FlightMode cycle() {
    t_us += kCycleUs;
    in.t_us = t_us;
    const FlightMode mode = m.update(in);
    in.gnss_fix_used = false;  // a fix is an event of one cycle
    return mode;
  }
  FlightMode run(double s) {
    FlightMode mode = m.mode();
    for (int k = 0; k < static_cast<int>(s * 100 + 0.5); ++k) mode = cycle();
    return mode;
  }
  // Through bit and align to ready, at rest (f = -g along z).
  void to_ready() {
    in.bit = all_passed();
    in.imu_sample = true;
    in.f_b_mps2 = Eigen::Vector3d(0, 0, -kG);
    cycle();
    in.alignment_done = true;
    cycle();
  }

  FlightModeMachine m;
  FlightModeInputs in;
  std::int64_t t_us = 0;
};

TEST(FlightModeNames, AreTheLogNames) {
  EXPECT_EQ(std::string_view(to_string(FlightMode::bit)), "bit");
  EXPECT_EQ(std::string_view(to_string(FlightMode::align)), "align");
  EXPECT_EQ(std::string_view(to_string(FlightMode::ready)), "ready");
  EXPECT_EQ(std::string_view(to_string(FlightMode::flight)), "flight");
  EXPECT_EQ(std::string_view(to_string(FlightMode::gnss_lost)), "gnss_lost");
  EXPECT_EQ(std::string_view(to_string(FlightMode::fault)), "fault");
  EXPECT_EQ(std::string_view(to_string(TransitionReason::launch_detected)), "launch_detected");
}

TEST(FlightModeBit, PassingTestsStartTheAlignment) {
  Rig r;
  EXPECT_EQ(r.cycle(), FlightMode::bit);  // not complete yet
  r.in.bit = all_passed();
  EXPECT_EQ(r.cycle(), FlightMode::align);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::bit_passed);
  EXPECT_EQ(r.m.last_transition().from, FlightMode::bit);
  EXPECT_EQ(r.m.last_transition().t_us, 2 * kCycleUs);
}

TEST(FlightModeBit, EachFailedTestIsTheFaultReason) {
  struct Case {
    bool BuiltInTestResult::*item;
    TransitionReason reason;
  };
  const Case cases[] = {{&BuiltInTestResult::imu_id_ok, TransitionReason::bit_imu_id},
                        {&BuiltInTestResult::accel_ids_ok, TransitionReason::bit_accel_id},
                        {&BuiltInTestResult::imu_self_test_ok, TransitionReason::bit_imu_self_test},
                        {&BuiltInTestResult::accel_self_test_ok, TransitionReason::bit_accel_self_test},
                        {&BuiltInTestResult::calibration_ok, TransitionReason::bit_calibration},
                        {&BuiltInTestResult::clocks_ok, TransitionReason::bit_clock}};
  for (const Case& c : cases) {
    Rig r;
    r.in.bit = all_passed();
    r.in.bit.*c.item = false;
    EXPECT_EQ(r.cycle(), FlightMode::fault) << to_string(c.reason);
    EXPECT_EQ(r.m.last_transition().reason, c.reason);
    r.in.bit = all_passed();  // fault is latched
    EXPECT_EQ(r.run(1.0), FlightMode::fault);
  }
}

TEST(FlightModeBit, TestsThatNeverReportTimeOut) {
  Rig r;
  EXPECT_EQ(r.run(4.98), FlightMode::bit);
  EXPECT_EQ(r.run(0.03), FlightMode::fault);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::bit_timeout);
}

TEST(FlightModeAlign, LevellingDoneMakesReady) {
  Rig r;
  r.in.bit = all_passed();
  r.in.imu_sample = true;
  r.in.f_b_mps2 = Eigen::Vector3d(0, 0, -kG);
  EXPECT_EQ(r.run(10.0), FlightMode::align);
  r.in.alignment_done = true;
  EXPECT_EQ(r.cycle(), FlightMode::ready);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::alignment_complete);
}

TEST(FlightModeLaunch, PersistentThrustStartsFlightAtItsFirstSample) {
  Rig r;
  r.to_ready();
  const std::int64_t boost_start = r.t_us + kCycleUs;
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);  // the seed's 20 m/s^2 boost
  EXPECT_EQ(r.run(0.19), FlightMode::ready);   // 19 samples: 180 ms since the first
  EXPECT_EQ(r.run(0.02), FlightMode::flight);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::launch_detected);
  EXPECT_EQ(r.m.last_transition().t_us, boost_start + 200000);
  EXPECT_TRUE(r.m.launched());
  EXPECT_EQ(r.m.launch_time_us(), boost_start);
}

TEST(FlightModeLaunch, KnockAtRestDoesNotStartFlight) {
  Rig r;
  r.to_ready();
  for (int knock = 0; knock < 20; ++knock) {
    r.in.f_b_mps2 = Eigen::Vector3d(150, 20, -kG);  // 15 g for 50 ms: a knock on the rail
    r.run(0.05);
    r.in.f_b_mps2 = Eigen::Vector3d(-40, 0, -kG);   // the rebound
    r.run(0.02);
    r.in.f_b_mps2 = Eigen::Vector3d(0, 0, -kG);
    EXPECT_EQ(r.run(0.2), FlightMode::ready) << knock;
  }
  // Thrust broken by one sample below the threshold restarts the persistence.
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  r.run(0.15);
  r.in.f_b_mps2 = Eigen::Vector3d(14, 0, -kG);
  r.cycle();
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  EXPECT_EQ(r.run(0.15), FlightMode::ready);
  EXPECT_FALSE(r.m.launched());
  EXPECT_EQ(r.run(0.1), FlightMode::flight);
}

TEST(FlightModeLaunch, MissingSampleBreaksThePersistence) {
  Rig r;
  r.to_ready();
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  r.run(0.15);
  r.in.imu_sample = false;
  r.cycle();
  r.in.imu_sample = true;
  EXPECT_EQ(r.run(0.15), FlightMode::ready);
  EXPECT_EQ(r.run(0.1), FlightMode::flight);
}

TEST(FlightModeLaunch, LaunchBeforeLevellingEndsIsAFault) {
  Rig r;
  r.in.bit = all_passed();
  r.in.imu_sample = true;
  r.cycle();
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  EXPECT_EQ(r.run(0.3), FlightMode::fault);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::launch_during_alignment);
}

TEST(FlightModeGnss, NoFixForTheTimeoutIsGnssLostAndAFixRecovers) {
  Rig r;
  r.to_ready();
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  r.run(0.3);
  ASSERT_EQ(r.m.mode(), FlightMode::flight);
  for (int s = 0; s < 5; ++s) {  // fixes at 1 Hz keep flight
    r.in.gnss_fix_used = true;
    EXPECT_EQ(r.run(1.0), FlightMode::flight);
  }
  r.in.gnss_fix_used = true;
  r.cycle();
  EXPECT_EQ(r.run(2.98), FlightMode::flight);
  EXPECT_EQ(r.run(0.02), FlightMode::gnss_lost);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::gnss_timeout);
  EXPECT_EQ(r.run(30.0), FlightMode::gnss_lost);
  r.in.gnss_fix_used = true;
  EXPECT_EQ(r.cycle(), FlightMode::flight);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::gnss_recovered);
  EXPECT_EQ(r.run(2.9), FlightMode::flight);  // timed again from the recovering fix
  EXPECT_EQ(r.run(0.2), FlightMode::gnss_lost);
}

TEST(FlightModeGnss, ReceiverWithoutAnyFixIsLostAfterTheTimeoutIntoFlight) {
  Rig r;
  r.to_ready();
  r.in.f_b_mps2 = Eigen::Vector3d(20, 0, -kG);
  r.run(0.2);
  ASSERT_EQ(r.run(0.01), FlightMode::flight);
  EXPECT_EQ(r.run(2.98), FlightMode::flight);
  EXPECT_EQ(r.run(0.03), FlightMode::gnss_lost);
}

TEST(FlightModeImu, SilentImuIsAFaultInAnyModeAfterBit) {
  Rig r;
  r.to_ready();
  r.in.imu_sample = false;
  EXPECT_EQ(r.run(0.09), FlightMode::ready);  // 9 missing cycles: 90 ms since the last sample
  EXPECT_EQ(r.cycle(), FlightMode::fault);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::imu_lost);
  Rig before;  // in bit the sensors may not run yet: no fault
  EXPECT_EQ(before.run(1.0), FlightMode::bit);
}

TEST(FlightModeImu, SilenceIsTimedFromTheFirstSample) {
  // The reference board's chips deliver their first sample 1.8 s after power-up, after the
  // built-in test has passed: that wait is not an IMU loss.
  Rig r;
  r.in.bit = all_passed();
  r.in.imu_sample = false;
  EXPECT_EQ(r.run(2.0), FlightMode::align);
  r.in.imu_sample = true;
  EXPECT_EQ(r.run(0.5), FlightMode::align);
  r.in.imu_sample = false;
  EXPECT_EQ(r.run(0.09), FlightMode::align);
  EXPECT_EQ(r.cycle(), FlightMode::fault);
  EXPECT_EQ(r.m.last_transition().reason, TransitionReason::imu_lost);
}

}  // namespace
}  // namespace hins::modes
