#pragma once
// hal::MonotonicClock on CLOCK_MONOTONIC. The firmware's time starts at 0 when the clock is
// made (power-up of the firmware): every time tag (ticks, data-ready edges, PPS) is read
// relative to the same epoch, so a board's recording has the simulator's time base.
#include <cstdint>

#include "hins/hal/clock.hpp"

namespace hins::platform {

class LinuxMonotonicClock final : public hal::MonotonicClock {
 public:
  LinuxMonotonicClock();
  hal::TimeUs now_us() const override;
  // CLOCK_MONOTONIC in ns at the firmware's t = 0.
  std::int64_t epoch_ns() const { return epoch_ns_; }
  // Firmware time of a CLOCK_MONOTONIC instant.
  hal::TimeUs to_firmware_us(std::int64_t monotonic_ns) const;

  static std::int64_t monotonic_ns();
  static std::int64_t realtime_ns();
  // The clock's resolution in ns (clock_getres); the board's clock check wants <= 1000.
  static std::int64_t resolution_ns();

 private:
  std::int64_t epoch_ns_;
};

}  // namespace hins::platform
