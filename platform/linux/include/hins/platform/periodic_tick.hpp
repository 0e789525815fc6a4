#pragma once
// hal::PeriodicTick at a fixed period on absolute CLOCK_MONOTONIC deadlines (clock_nanosleep
// TIMER_ABSTIME): the tick grid is k · period after the clock's epoch and never drifts with the
// time the cycles take. A wake-up later than one period after its deadline (an overrunning
// cycle, a preempted thread) serves the newest elapsed tick and reports the ones in between as
// missed; nothing is absorbed silently.
#include <cstdint>

#include "hins/hal/tick.hpp"
#include "hins/platform/linux_clock.hpp"

namespace hins::platform {

struct TickStats {
  std::uint64_t ticks = 0;         // ticks served
  std::uint64_t missed = 0;        // ticks that elapsed unserved
  std::int64_t max_late_us = 0;    // worst wake-up after the deadline slept for
  std::int64_t last_late_us = 0;
  hal::TimeUs max_late_at_us = 0;  // the tick served after the worst wake-up
};

class LinuxPeriodicTick final : public hal::PeriodicTick {
 public:
  LinuxPeriodicTick(const LinuxMonotonicClock& clock, std::uint32_t period_us);
  std::uint32_t period_us() const override { return period_us_; }
  // Blocks until the next deadline (returns early, with interrupted() true, on a signal so
  // that the caller can stop; the tick is then not consumed).
  hal::TickResult wait_next() override;
  bool interrupted() const { return interrupted_; }
  const TickStats& stats() const { return stats_; }

  // The arithmetic, without the sleep: given the next deadline and the time of the wake-up
  // (both firmware µs), the tick served, the missed count and the deadline after it.
  struct Served {
    hal::TimeUs tick_us;
    std::uint32_t missed;
    hal::TimeUs next_deadline_us;
  };
  static Served serve(hal::TimeUs deadline_us, hal::TimeUs now_us, std::uint32_t period_us);

 private:
  const LinuxMonotonicClock& clock_;
  std::uint32_t period_us_;
  hal::TimeUs next_us_ = -1;  // the next deadline (firmware µs); -1 before the first wait
  bool interrupted_ = false;
  TickStats stats_;
};

}  // namespace hins::platform
