// Missed ticks and missing samples in the app (docs/navigation.md, "Missed ticks and missing
// samples"): after TickResult::missed = N the firmware integrates the N missed cycles'
// intervals from the source's backlog before the tick's own; an interval the source never
// delivers is bridged at the next sample. Either way a spin at 360 deg/s loses no roll.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/sim_clock.hpp"
#include "hins/test/launcher_sample_source.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;

// The launcher source (it answers for any interval: a backlog as deep as asked), except for the
// cycles listed in `gone`, which no read ever delivers.
class GappySource final : public hins::sensing::CycleSampleSource {
 public:
  hins::test::LauncherSampleSource launcher;
  std::set<std::int64_t> gone;
  std::set<std::int64_t> asked;
  bool read(std::int64_t t_us, hins::sensing::CycleSample& s) override {
    asked.insert(t_us);
    if (gone.count(t_us)) return false;
    return launcher.read(t_us, s);
  }
};

hins::app::FirmwareConfig config() {
  hins::app::FirmwareConfig c = hins::test::launcher_config();
  c.abins.enabled = false;  // the gyro's ω_x: the launcher source has no accelerometer pairs
  return c;
}

struct Rig {
  hins::sim::SimClock clock;
  GappySource source;
  hins::app::FirmwareApp app{config(), {clock, source, nullptr, nullptr, nullptr}};
  Rig() {
    source.launcher.spin_from_s = 11.0;
    source.launcher.spin_radps = 2 * M_PI;  // 360 deg/s
    app.report_built_in_test(hins::modes::all_tests_passed());
    EXPECT_TRUE(app.init().ok);
  }
  // Runs to t_s; the `missed` ticks from skip_at_s on go unserved.
  void run_to(double t_s, double skip_at_s = -1, std::uint32_t missed = 0) {
    std::uint32_t pending = 0;
    const auto skip_from = std::llround(skip_at_s * 1e6);
    while (clock.now_us() < std::llround(t_s * 1e6)) {
      clock.advance_by(10000);
      const std::int64_t t = clock.now_us();
      if (skip_at_s >= 0 && t >= skip_from && t < skip_from + 10000LL * missed) {
        ++pending;
        continue;
      }
      app.run_cycle({t, pending});
      pending = 0;
    }
  }
  double roll_deg() const { return app.output().autonomous.euler_rad.x() / kDeg; }
};

double roll_difference_deg(double a, double b) {
  double d = std::fabs(a - b);
  return d > 180 ? 360 - d : d;
}

class AppMissedTicks : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(AppMissedTicks, CatchUpFromTheBacklogLosesNoRoll) {
  const std::uint32_t n = GetParam();
  Rig clean, faulty;
  clean.run_to(12.0);
  faulty.run_to(12.0, 11.5, n);
  ASSERT_TRUE(hins::app::is_navigating(clean.app.output().autonomous.mode));
  EXPECT_EQ(faulty.app.scheduler().cycle_stats().missed_ticks, n);
  EXPECT_EQ(faulty.app.inputs().caught_up_samples, n);
  EXPECT_EQ(faulty.app.inputs().bridged_intervals, 0u);
  EXPECT_EQ(faulty.app.inputs().samples, clean.app.inputs().samples);
  // Every missed cycle's interval was asked for.
  for (std::uint32_t k = 0; k < n; ++k) EXPECT_TRUE(faulty.source.asked.count(11500000 + 10000LL * k));
  EXPECT_LT(roll_difference_deg(faulty.roll_deg(), clean.roll_deg()), 1e-9);
}

TEST_P(AppMissedTicks, DroppedSamplesAreBridgedAndLoseNoRoll) {
  const std::uint32_t n = GetParam();
  Rig clean, faulty;
  for (std::uint32_t k = 0; k < n; ++k) faulty.source.gone.insert(11500000 + 10000LL * k);
  clean.run_to(12.0);
  faulty.run_to(12.0);
  EXPECT_EQ(faulty.app.inputs().missing_samples, n);
  EXPECT_EQ(faulty.app.inputs().bridged_intervals, n);
  EXPECT_LT(roll_difference_deg(faulty.roll_deg(), clean.roll_deg()), 1e-9);
}

TEST_P(AppMissedTicks, MissedTicksPastTheBacklogAreBridged) {
  const std::uint32_t n = GetParam();
  Rig clean, faulty;
  for (std::uint32_t k = 0; k < n; ++k) faulty.source.gone.insert(11500000 + 10000LL * k);
  clean.run_to(12.0);
  faulty.run_to(12.0, 11.5, n);
  EXPECT_EQ(faulty.app.inputs().caught_up_samples, 0u);
  EXPECT_EQ(faulty.app.inputs().bridged_intervals, n);
  EXPECT_LT(roll_difference_deg(faulty.roll_deg(), clean.roll_deg()), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(InARow, AppMissedTicks, ::testing::Values(1u, 3u, 10u));

TEST(AppMissedTicks, NothingMissedNothingCaughtUp) {
  Rig r;
  r.run_to(12.0);
  EXPECT_EQ(r.app.inputs().caught_up_samples, 0u);
  EXPECT_EQ(r.app.inputs().bridged_intervals, 0u);
  EXPECT_EQ(r.app.inputs().missing_samples, 0u);
}

}  // namespace
