#pragma once
// The 100 Hz loop of a Linux board: wait for the tick, run the cycle, then kick the watchdog
// only when the cycle ended within its budget after its tick and no tick was missed
// (CycleGate). A stop request (SIGTERM/SIGINT) ends the loop after the cycle that is running,
// never inside it.
#include <atomic>
#include <cstdint>
#include <functional>

#include "hins/hal/tick.hpp"
#include "hins/platform/linux_clock.hpp"
#include "hins/platform/periodic_tick.hpp"
#include "hins/platform/watchdog.hpp"

namespace hins::platform {

struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t missed_ticks = 0;
  std::uint64_t kicked = 0;
  std::uint64_t withheld = 0;      // cycles not followed by a kick
  std::int64_t max_cycle_us = 0;   // tick to end of cycle, worst
  hal::TimeUs last_tick_us = 0;    // the last cycle's tick
};

// cycle: the work of one cycle. max_cycles 0: until stop. gate may be null (no watchdog).
LoopStats run_cycle_loop(LinuxPeriodicTick& tick, const LinuxMonotonicClock& clock, CycleGate* gate,
                         const std::atomic<bool>& stop, std::uint64_t max_cycles,
                         const std::function<void(const hal::TickResult&)>& cycle);

// SIGTERM and SIGINT set flag (without SA_RESTART: the tick's sleep returns at once).
void install_stop_signals(std::atomic<bool>& flag);

}  // namespace hins::platform
