#pragma once
// hal::GpioInput on a GPIO character-device line through libgpiod 1.6 (Debian 12's
// libgpiod-dev): the line requested for edge events (rising for the chips' INT1 and the PPS;
// both when asked), each event's kernel timestamp moved onto the firmware clock
// (EdgeTimestampMapper: realtime timestamps on kernels before 5.7).
//
// A port to libgpiod 2.x changes this file only: gpiod_chip_open(path) instead of
// gpiod_chip_open_lookup, a gpiod_line_settings + gpiod_line_config + gpiod_request_config
// triple and gpiod_chip_request_lines instead of gpiod_line_request_*_events, events read in
// batches into a gpiod_edge_event_buffer, and the event clock chosen per request
// (gpiod_line_settings_set_event_clock: MONOTONIC, REALTIME or HTE) instead of the kernel's
// fixed one; 2.x also reports per-line sequence numbers, which would let read_edge() return
// Status::overflow when the kernel's 16-event queue lost edges (1.6 cannot tell).
#include <cstdint>
#include <string>

#include "hins/hal/gpio.hpp"
#include "hins/platform/edge_timestamps.hpp"
#include "hins/platform/linux_clock.hpp"

struct gpiod_chip;
struct gpiod_line;

namespace hins::platform {

class GpiodLine final : public hal::GpioInput {
 public:
  explicit GpiodLine(const LinuxMonotonicClock& clock) : clock_(clock) {}
  ~GpiodLine() override;
  GpiodLine(const GpiodLine&) = delete;
  GpiodLine& operator=(const GpiodLine&) = delete;
  // chip: "gpiochip0", "/dev/gpiochip0" or a label; line: its offset. false with error() set.
  bool open(const std::string& chip, unsigned line, bool both_edges, const char* consumer);
  bool level() const override;
  hal::Status read_edge(hal::EdgeEvent& out) override;
  const std::string& error() const { return error_; }
  const EdgeTimestampMapper& timestamps() const { return mapper_; }

 private:
  const LinuxMonotonicClock& clock_;
  gpiod_chip* chip_ = nullptr;
  gpiod_line* line_ = nullptr;
  EdgeTimestampMapper mapper_;
  std::string error_;
};

}  // namespace hins::platform
