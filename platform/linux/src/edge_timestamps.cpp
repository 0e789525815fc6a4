#include "hins/platform/edge_timestamps.hpp"

namespace hins::platform {

const char* to_string(EdgeClock c) {
  switch (c) {
    case EdgeClock::unknown: return "unknown";
    case EdgeClock::monotonic: return "monotonic";
    case EdgeClock::realtime: return "realtime";
  }
  return "unknown";
}

EdgeClock kernel_edge_clock(const char* release) {
  int major = 0, minor = 0;
  const char* p = release;
  if (p == nullptr || *p < '0' || *p > '9') return EdgeClock::unknown;
  while (*p >= '0' && *p <= '9') major = major * 10 + (*p++ - '0');
  if (*p++ != '.' || *p < '0' || *p > '9') return EdgeClock::unknown;
  while (*p >= '0' && *p <= '9') minor = minor * 10 + (*p++ - '0');
  return major > 5 || (major == 5 && minor >= 7) ? EdgeClock::monotonic : EdgeClock::realtime;
}

bool EdgeTimestampMapper::to_monotonic(std::int64_t event_ns, std::int64_t monotonic_now_ns,
                                       std::int64_t realtime_now_ns, std::int64_t& out_ns) {
  // A small tolerance after "now": the two clocks are read one after the other.
  constexpr std::int64_t kAfterNs = 1'000'000;
  const std::int64_t age_mono = monotonic_now_ns - event_ns;
  const bool mono_ok = age_mono >= -kAfterNs && age_mono <= window_ns_;
  if (assumed_ == EdgeClock::realtime) {
    const std::int64_t age = realtime_now_ns - event_ns;
    if (age < -kAfterNs || age > window_ns_) {
      ++rejected_;
      return false;
    }
    clock_ = EdgeClock::realtime;
    ++realtime_;
    out_ns = monotonic_now_ns - age;
    return true;
  }
  if (assumed_ == EdgeClock::monotonic) {
    if (!mono_ok) {
      ++rejected_;
      return false;
    }
    clock_ = EdgeClock::monotonic;
    out_ns = event_ns;
    return true;
  }
  if (mono_ok) {
    clock_ = EdgeClock::monotonic;
    out_ns = event_ns;
    return true;
  }
  const std::int64_t age_real = realtime_now_ns - event_ns;
  if (age_real >= -kAfterNs && age_real <= window_ns_) {
    clock_ = EdgeClock::realtime;
    ++realtime_;
    out_ns = monotonic_now_ns - age_real;
    return true;
  }
  ++rejected_;
  return false;
}

}  // namespace hins::platform
