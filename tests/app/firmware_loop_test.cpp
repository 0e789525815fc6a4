// The whole firmware loop runs without touching the heap: N cycles through alignment and into
// navigation with operator new/malloc hooked (and Eigen's malloc trap armed in debug builds).
#include <gtest/gtest.h>

#include <cmath>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/sim_clock.hpp"
#include "hins/test/launcher_sample_source.hpp"
#include "hins/test/scoped_no_alloc.hpp"

namespace {

// Rest for the alignment, then a spinning body with lift, and a boost at 15 s: enough motion to
// exercise every branch of the mechanization and the hand-over to the autonomous channel.
hins::test::LauncherSampleSource spinning_source() {
  hins::test::LauncherSampleSource s;
  s.spin_from_s = 10.0;
  s.boost_from_s = 15.0;
  return s;
}

class EmptyGnss final : public hins::sensing::GnssFixSource {
 public:
  bool poll(std::int64_t, hins::sensing::GnssFix&) override { return false; }
};

TEST(FirmwareLoop, RunsThousandsOfCyclesWithoutHeapAllocation) {
  hins::sim::SimClock clock;
  hins::test::LauncherSampleSource source = spinning_source();
  EmptyGnss gnss;
  hins::app::FirmwareApp app(hins::test::launcher_config(), {clock, source, &gnss, nullptr, nullptr});
  app.report_built_in_test(hins::modes::all_tests_passed());
  ASSERT_TRUE(app.init().ok);
  {
    hins::test::ScopedNoAlloc guard;  // fails the test on any allocation in the scope
    for (int k = 1; k <= 3000; ++k) {
      clock.advance_to(k * 10000);
      app.run_cycle({clock.now_us(), 0});
    }
  }
  EXPECT_EQ(app.output().autonomous.mode, hins::app::ChannelMode::gyro);
  EXPECT_EQ(app.output().launch_t_us, 15010000);
  EXPECT_EQ(app.inputs().samples, 3000u);
  EXPECT_EQ(app.scheduler().cycle_stats().cycles, 3000u);
}

TEST(FirmwareLoop, CounterSeesAnAllocationInsideTheLoop) {
  // The check above can fail: the same counter sees an allocation made where the loop would be.
  hins::sim::AllocationCounter::start();
  int* volatile p = new int(3);  // volatile: the compiler may not elide the allocation
  const std::uint64_t allocations = hins::sim::AllocationCounter::stop();
  delete p;
  EXPECT_GE(allocations, 1u);
}

TEST(FirmwareLoop, RejectsAnInvalidConfiguration) {
  hins::sim::SimClock clock;
  hins::test::LauncherSampleSource source = spinning_source();
  hins::app::FirmwareConfig c = hins::test::launcher_config();
  c.alignment.duration_s = 0.0;
  hins::app::FirmwareApp app(c, {clock, source, nullptr, nullptr, nullptr});
  const hins::app::ConfigCheck check = app.init();
  EXPECT_FALSE(check.ok);
  EXPECT_STREQ(check.field, "alignment.duration_s");
}

}  // namespace
