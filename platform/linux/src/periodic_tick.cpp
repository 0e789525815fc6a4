#include "hins/platform/periodic_tick.hpp"

#include <cerrno>
#include <time.h>

namespace hins::platform {

LinuxPeriodicTick::LinuxPeriodicTick(const LinuxMonotonicClock& clock, std::uint32_t period_us)
    : clock_(clock), period_us_(period_us == 0 ? 1 : period_us) {}

LinuxPeriodicTick::Served LinuxPeriodicTick::serve(hal::TimeUs deadline_us, hal::TimeUs now_us,
                                                   std::uint32_t period_us) {
  const hal::TimeUs p = period_us;
  std::uint32_t missed = 0;
  hal::TimeUs tick = deadline_us;
  if (now_us >= deadline_us + p) {
    const hal::TimeUs behind = (now_us - deadline_us) / p;  // ticks elapsed after this one
    missed = static_cast<std::uint32_t>(behind);
    tick = deadline_us + behind * p;
  }
  return {tick, missed, tick + p};
}

hal::TickResult LinuxPeriodicTick::wait_next() {
  interrupted_ = false;
  const hal::TimeUs p = period_us_;
  if (next_us_ < 0) {
    // The first tick: the next grid point after now.
    const hal::TimeUs now = clock_.now_us();
    next_us_ = (now / p + 1) * p;
  }
  const std::int64_t deadline_ns = clock_.epoch_ns() + next_us_ * 1000;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  if (rc == EINTR) {
    interrupted_ = true;
    return {next_us_ - p, 0};
  }
  const hal::TimeUs now = clock_.now_us();
  stats_.last_late_us = now - next_us_;  // after the deadline slept for (missed ticks included)
  const Served s = serve(next_us_, now, period_us_);
  next_us_ = s.next_deadline_us;
  ++stats_.ticks;
  stats_.missed += s.missed;
  if (stats_.last_late_us > stats_.max_late_us) {
    stats_.max_late_us = stats_.last_late_us;
    stats_.max_late_at_us = s.tick_us;
  }
  return {s.tick_us, s.missed};
}

}  // namespace hins::platform
