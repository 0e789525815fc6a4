// The whole firmware loop runs without touching the heap: N cycles through alignment and into
// navigation with operator new/malloc hooked (and Eigen's malloc trap armed in debug builds).
#include <gtest/gtest.h>

#include <cmath>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/sim_clock.hpp"
#include "hins/test/scoped_no_alloc.hpp"

namespace {

// Rest for the alignment, then a spinning body with lift, and a boost at 15 s: enough motion to
// exercise every branch of the mechanization and the hand-over to the autonomous channel.
class SpinningSource final : public hins::sensing::CycleSampleSource {
 public:
  bool read(std::int64_t t_us, hins::sensing::CycleSample& s) override {
    s = hins::sensing::CycleSample{};
    s.t_us = t_us;
    s.dt_us = 10000;
    const double t = static_cast<double>(t_us) * 1e-6;
    s.acc_mps2 = {0.0, 0.0, -9.81};
    if (t > 10.0) s.gyro_radps = {2 * M_PI, 0.0, 0.0};
    if (t > 15.0) s.acc_mps2.x() = 20.0;
    return true;
  }
};

class EmptyGnss final : public hins::sensing::GnssFixSource {
 public:
  bool poll(std::int64_t, hins::sensing::GnssFix&) override { return false; }
};

hins::app::FirmwareConfig config() {
  hins::app::FirmwareConfig c;
  c.alignment.duration_s = 10.0;
  c.alignment.lat_rad = 50.0 * M_PI / 180.0;
  c.alignment.lon_rad = 36.2 * M_PI / 180.0;
  c.alignment.h_m = 1000.0;
  return c;
}

TEST(FirmwareLoop, RunsThousandsOfCyclesWithoutHeapAllocation) {
  hins::sim::SimClock clock;
  SpinningSource source;
  EmptyGnss gnss;
  hins::app::FirmwareApp app(config(), {clock, source, &gnss, nullptr, nullptr});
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
  SpinningSource source;
  hins::app::FirmwareConfig c = config();
  c.alignment.duration_s = 0.0;
  hins::app::FirmwareApp app(c, {clock, source, nullptr, nullptr, nullptr});
  const hins::app::ConfigCheck check = app.init();
  EXPECT_FALSE(check.ok);
  EXPECT_STREQ(check.field, "alignment.duration_s");
}

}  // namespace
