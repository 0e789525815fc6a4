#include "hins/platform/gpiod_line.hpp"

#include <cerrno>
#include <cstring>
#include <gpiod.h>
#include <sys/utsname.h>
#include <time.h>

namespace hins::platform {

GpiodLine::~GpiodLine() {
  if (line_ != nullptr) gpiod_line_release(line_);
  if (chip_ != nullptr) gpiod_chip_close(chip_);
}

bool GpiodLine::open(const std::string& chip, unsigned line, bool both_edges, const char* consumer) {
  chip_ = gpiod_chip_open_lookup(chip.c_str());
  if (chip_ == nullptr) {
    error_ = std::strerror(errno);
    return false;
  }
  line_ = gpiod_chip_get_line(chip_, line);
  if (line_ == nullptr) {
    error_ = std::string("no line ") + std::to_string(line) + " (" + std::strerror(errno) + ")";
    return false;
  }
  const int rc = both_edges ? gpiod_line_request_both_edges_events(line_, consumer)
                            : gpiod_line_request_rising_edge_events(line_, consumer);
  if (rc != 0) {
    error_ = std::string("cannot request edge events (") + std::strerror(errno) + ")";
    gpiod_line_release(line_);
    line_ = nullptr;
    return false;
  }
  utsname u{};
  if (uname(&u) == 0) mapper_.assume(kernel_edge_clock(u.release));
  return true;
}

bool GpiodLine::level() const {
  if (line_ == nullptr) return false;
  return gpiod_line_get_value(line_) == 1;
}

hal::Status GpiodLine::read_edge(hal::EdgeEvent& out) {
  if (line_ == nullptr) return hal::Status::not_ready;
  for (;;) {
    const timespec zero{0, 0};
    const int ready = gpiod_line_event_wait(line_, &zero);
    if (ready < 0) return hal::Status::io_error;
    if (ready == 0) return hal::Status::not_ready;
    gpiod_line_event ev{};
    if (gpiod_line_event_read(line_, &ev) != 0) return hal::Status::io_error;
    const std::int64_t event_ns = static_cast<std::int64_t>(ev.ts.tv_sec) * 1'000'000'000 + ev.ts.tv_nsec;
    std::int64_t mono_ns = 0;
    if (!mapper_.to_monotonic(event_ns, LinuxMonotonicClock::monotonic_ns(), LinuxMonotonicClock::realtime_ns(),
                              mono_ns))
      continue;  // a timestamp on neither clock: counted by the mapper, the edge dropped
    out.time_us = clock_.to_firmware_us(mono_ns);
    out.edge = ev.event_type == GPIOD_LINE_EVENT_RISING_EDGE ? hal::Edge::rising : hal::Edge::falling;
    return hal::Status::ok;
  }
}

}  // namespace hins::platform
