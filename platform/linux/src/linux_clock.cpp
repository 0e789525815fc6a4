#include "hins/platform/linux_clock.hpp"

#include <time.h>

namespace hins::platform {
namespace {

std::int64_t read_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Floor division: an instant before the epoch stays before it.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

LinuxMonotonicClock::LinuxMonotonicClock() : epoch_ns_(read_ns(CLOCK_MONOTONIC)) {}

hal::TimeUs LinuxMonotonicClock::now_us() const { return to_firmware_us(read_ns(CLOCK_MONOTONIC)); }

hal::TimeUs LinuxMonotonicClock::to_firmware_us(std::int64_t monotonic_ns) const {
  return floor_div(monotonic_ns - epoch_ns_, 1000);
}

std::int64_t LinuxMonotonicClock::monotonic_ns() { return read_ns(CLOCK_MONOTONIC); }
std::int64_t LinuxMonotonicClock::realtime_ns() { return read_ns(CLOCK_REALTIME); }

std::int64_t LinuxMonotonicClock::resolution_ns() {
  timespec ts{};
  if (clock_getres(CLOCK_MONOTONIC, &ts) != 0) return -1;
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace hins::platform
