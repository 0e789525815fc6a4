#pragma once
// The 100 Hz tick on the core's SysTick (processor clock): every board's hal::PeriodicTick.
#include <cstdint>

#include "hins/hal/tick.hpp"

namespace hins::m7 {

class SysTickTick final : public hal::PeriodicTick {
 public:
  // period_us * cpu_hz / 1e6 must fit SysTick's 24 bits (480 MHz: 34 ms at most).
  bool start(std::uint32_t cpu_hz, std::uint32_t period_us);
  std::uint32_t period_us() const override { return period_us_; }
  hal::TickResult wait_next() override;  // sleeps (WFI) until the next tick; counts the ones missed

 private:
  std::uint32_t period_us_ = 10000;
  std::uint32_t served_ = 0;
};

}  // namespace hins::m7
