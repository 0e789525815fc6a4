// The corrected and autonomous channels in the app: on the ground the autonomous channel is the
// corrected one; a knock hands it back; the launch hands it over at its first boost sample
// (docs/navigation.md, "Channels").
#include <gtest/gtest.h>

#include <cmath>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/sim_clock.hpp"
#include "hins/test/launcher_sample_source.hpp"
#include "hins/nav/strapdown.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kLat = hins::test::kLauncherLatRad, kLon = hins::test::kLauncherLonRad, kH = hins::test::kLauncherHeightM;

// A receiver on the launcher: one fix a second at the true position, 50 ms late.
class LauncherGnss final : public hins::sensing::GnssFixSource {
 public:
  bool poll(std::int64_t now_us, hins::sensing::GnssFix& f) override {
    const std::int64_t due = next_us_ + 50000;
    if (now_us < due) return false;
    f = hins::sensing::GnssFix{};
    f.t_us = next_us_;
    f.t_rx_us = now_us;
    f.lat_rad = kLat;
    f.lon_rad = kLon;
    f.h_m = kH;
    f.pos_std_m = 1.0;
    f.vel_std_mps = 0.05;
    next_us_ += 1000000;
    return true;
  }

 private:
  std::int64_t next_us_ = 1000000;
};

hins::app::FirmwareConfig config() {
  hins::app::FirmwareConfig c;
  c.alignment = {10.0, kLat, kLon, kH, 0.0};
  c.abins.enabled = false;
  return c;
}

struct Rig {
  hins::sim::SimClock clock;
  hins::test::LauncherSampleSource source;
  LauncherGnss gnss;
  hins::app::FirmwareApp app{config(), {clock, source, &gnss, nullptr, nullptr}};
  Rig() {
    app.report_built_in_test(hins::modes::all_tests_passed());
    EXPECT_TRUE(app.init().ok);
  }
  void cycle() {
    clock.advance_by(10000);
    app.run_cycle({clock.now_us(), 0});
  }
  void run_to(double t_s) {
    while (clock.now_us() < std::llround(t_s * 1e6)) cycle();
  }
  bool channels_equal() const {
    const hins::nav::NavState& a = app.output().autonomous.state;
    const hins::nav::NavState& c = app.output().corrected.state;
    return a.lat_rad == c.lat_rad && a.lon_rad == c.lon_rad && a.h_m == c.h_m && a.v_ned_mps == c.v_ned_mps &&
           a.q_nb.coeffs() == c.q_nb.coeffs();
  }
};

TEST(AppTwoChannels, AutonomousIsTheCorrectedChannelOnTheGround) {
  Rig r;
  r.run_to(9.99);
  EXPECT_EQ(r.app.output().flight_mode, hins::modes::FlightMode::align);
  r.run_to(30.0);
  const hins::app::NavOutput& o = r.app.output();
  EXPECT_EQ(o.flight_mode, hins::modes::FlightMode::ready);
  EXPECT_EQ(o.corrected.mode, hins::app::ChannelMode::gyro);
  EXPECT_GE(r.app.inputs().gnss_fixes_used, 18u);
  EXPECT_TRUE(o.gnss_valid);
  EXPECT_EQ(o.selected_position, hins::app::PositionSource::corrected);
  EXPECT_TRUE(r.channels_equal());
  EXPECT_EQ(o.launch_t_us, -1);
}

TEST(AppTwoChannels, AKnockOnTheLauncherHandsTheChannelBack) {
  Rig r;
  r.source.knock_from_s = 20.0;
  r.run_to(20.03);
  EXPECT_FALSE(r.channels_equal());  // the knock's samples are integrated by the channel itself
  r.run_to(21.0);
  EXPECT_EQ(r.app.output().flight_mode, hins::modes::FlightMode::ready);
  EXPECT_EQ(r.app.output().launch_t_us, -1);
  EXPECT_TRUE(r.channels_equal());
}

TEST(AppTwoChannels, LaunchHandsOverTheCorrectedStateAtTheFirstBoostSample) {
  Rig r;
  r.source.boost_from_s = 20.0;
  r.run_to(20.0);
  ASSERT_TRUE(r.channels_equal());
  // What the hand-over must do: the corrected state at the launch, integrated inertially.
  hins::nav::Strapdown expected;
  expected.reset(r.app.corrected().state());
  while (r.clock.now_us() < 21000000) {
    r.cycle();
    const hins::sensing::CycleSample& s = r.app.sample();
    const double dt = 1e-6 * static_cast<double>(s.dt_us);
    expected.update({dt, s.gyro_radps * dt, s.acc_mps2 * dt});
  }
  const hins::app::NavOutput& o = r.app.output();
  EXPECT_EQ(o.launch_t_us, 20010000);
  EXPECT_EQ(o.flight_mode, hins::modes::FlightMode::flight);
  const hins::nav::NavState& a = o.autonomous.state;
  EXPECT_NEAR(a.lat_rad, expected.state().lat_rad, 1e-14);
  EXPECT_NEAR(a.lon_rad, expected.state().lon_rad, 1e-14);
  EXPECT_NEAR(a.h_m, expected.state().h_m, 1e-9);
  EXPECT_LT((a.v_ned_mps - expected.state().v_ned_mps).norm(), 1e-12);
  // The corrected channel keeps fusing the launcher's fixes; the autonomous one no longer sees them.
  EXPECT_FALSE(r.channels_equal());
}

TEST(AppTwoChannels, SelectedPositionFallsBackToAutonomousWithoutGnss) {
  hins::sim::SimClock clock;
  hins::test::LauncherSampleSource source;
  hins::app::FirmwareApp app(config(), {clock, source, nullptr, nullptr, nullptr});
  app.report_built_in_test(hins::modes::all_tests_passed());
  ASSERT_TRUE(app.init().ok);
  for (int k = 1; k <= 1500; ++k) {
    clock.advance_to(k * 10000);
    app.run_cycle({clock.now_us(), 0});
  }
  EXPECT_FALSE(app.output().gnss_valid);
  EXPECT_EQ(app.output().selected_position, hins::app::PositionSource::autonomous);
}

TEST(AppTwoChannels, WithoutBuiltInTestTheFirmwareFaultsAndDoesNotNavigate) {
  hins::sim::SimClock clock;
  hins::test::LauncherSampleSource source;
  hins::app::FirmwareApp app(config(), {clock, source, nullptr, nullptr, nullptr});
  ASSERT_TRUE(app.init().ok);
  for (int k = 1; k <= 1500; ++k) {
    clock.advance_to(k * 10000);
    app.run_cycle({clock.now_us(), 0});
  }
  EXPECT_EQ(app.output().flight_mode, hins::modes::FlightMode::fault);
  EXPECT_EQ(app.flight_modes().last_transition().reason, hins::modes::TransitionReason::bit_timeout);
  EXPECT_EQ(app.output().autonomous.mode, hins::app::ChannelMode::align_failed);
}

}  // namespace
