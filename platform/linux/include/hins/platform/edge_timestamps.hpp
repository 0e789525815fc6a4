#pragma once
// What a data-ready or PPS edge's kernel timestamp means. libgpiod 1.6 hands over the GPIO
// character device's event timestamp, which is CLOCK_MONOTONIC from Linux 5.7 on and
// CLOCK_REALTIME before (the change that made it monotonic is in 5.7). The firmware needs it on
// its monotonic clock. The mapper decides per event, from the time of reading: a timestamp
// within the plausibility window before the monotonic clock is monotonic; one within the
// window before the realtime clock is realtime and is moved onto the monotonic clock by the
// offset (realtime − monotonic) measured at the read. A realtime step (NTP, settimeofday)
// between the edge and its read shifts that one edge by the step; the drivers' sample-clock
// fit averages 32 edges and the read follows the edge by less than a cycle, so an NTP slew
// (≤ 500 ppm) costs < 5 µs. Anything else is rejected (counted, the edge dropped).
#include <cstdint>

namespace hins::platform {

enum class EdgeClock : std::uint8_t { unknown, monotonic, realtime };

const char* to_string(EdgeClock c);

// The GPIO event clock of a kernel by its release string ("5.10.0-23-arm64"): monotonic from
// 5.7 on, realtime before; unknown when the string does not parse.
EdgeClock kernel_edge_clock(const char* release);

class EdgeTimestampMapper {
 public:
  // window_ns: how old an edge may be when read (the kernel's queue holds 16 events).
  explicit EdgeTimestampMapper(std::int64_t window_ns = 2'000'000'000) : window_ns_(window_ns) {}
  // The kernel's clock when known from its release (kernel_edge_clock): a board without a
  // real-time clock may boot with CLOCK_REALTIME near CLOCK_MONOTONIC, where guessing from the
  // values alone would pick the wrong one. unknown: decide per edge as above.
  void assume(EdgeClock kernel_clock) { assumed_ = kernel_clock; }
  // The edge on CLOCK_MONOTONIC (ns), or false when its timestamp fits neither clock.
  bool to_monotonic(std::int64_t event_ns, std::int64_t monotonic_now_ns, std::int64_t realtime_now_ns,
                    std::int64_t& out_ns);
  EdgeClock clock() const { return clock_; }  // the last accepted edge's clock
  std::uint32_t realtime_edges() const { return realtime_; }
  std::uint32_t rejected_edges() const { return rejected_; }

 private:
  std::int64_t window_ns_;
  EdgeClock assumed_ = EdgeClock::unknown;
  EdgeClock clock_ = EdgeClock::unknown;
  std::uint32_t realtime_ = 0;
  std::uint32_t rejected_ = 0;
};

}  // namespace hins::platform
