#include "hins/m7/systick_tick.hpp"

#include "hins/m7/cortex_m7.hpp"

namespace {
volatile std::uint32_t g_tick_count = 0;
}

extern "C" void hins_systick_handler() { g_tick_count = g_tick_count + 1; }

namespace hins::m7 {

bool SysTickTick::start(std::uint32_t cpu_hz, std::uint32_t period_us) {
  const std::uint64_t reload = static_cast<std::uint64_t>(cpu_hz) * period_us / 1'000'000u;
  if (reload == 0 || reload > (1u << 24)) return false;
  period_us_ = period_us;
  reg32(systick::kCsr) = 0;
  reg32(systick::kRvr) = static_cast<std::uint32_t>(reload - 1);
  reg32(systick::kCvr) = 0;
  served_ = g_tick_count;
  reg32(systick::kCsr) = systick::kEnable | systick::kTickInt | systick::kClkSourceCpu;
  return true;
}

hal::TickResult SysTickTick::wait_next() {
  std::uint32_t now;
  while ((now = g_tick_count) == served_) wait_for_interrupt();
  const std::uint32_t missed = now - served_ - 1;
  served_ = now;
  return {static_cast<hal::TimeUs>(now) * period_us_, missed};
}

}  // namespace hins::m7
