#include "hins/platform/cycle_loop.hpp"

#include <csignal>

namespace hins::platform {
namespace {
std::atomic<bool>* g_stop = nullptr;
extern "C" void on_stop_signal(int) {
  if (g_stop != nullptr) g_stop->store(true);
}
}  // namespace

static_assert(std::atomic<bool>::is_always_lock_free, "the stop flag is set from a signal handler");

void install_stop_signals(std::atomic<bool>& flag) {
  g_stop = &flag;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

LoopStats run_cycle_loop(LinuxPeriodicTick& tick, const LinuxMonotonicClock& clock, CycleGate* gate,
                         const std::atomic<bool>& stop, std::uint64_t max_cycles,
                         const std::function<void(const hal::TickResult&)>& cycle) {
  LoopStats s;
  while (!stop.load(std::memory_order_relaxed) && (max_cycles == 0 || s.cycles < max_cycles)) {
    const hal::TickResult t = tick.wait_next();
    if (tick.interrupted()) continue;  // a signal: look at the stop flag again
    cycle(t);
    const std::int64_t took = clock.now_us() - t.tick_time_us;
    ++s.cycles;
    s.last_tick_us = t.tick_time_us;
    s.missed_ticks += t.missed;
    if (took > s.max_cycle_us) s.max_cycle_us = took;
    if (gate != nullptr) {
      if (gate->end_cycle(took, t.missed)) ++s.kicked;
      else ++s.withheld;
    }
  }
  return s;
}

}  // namespace hins::platform
