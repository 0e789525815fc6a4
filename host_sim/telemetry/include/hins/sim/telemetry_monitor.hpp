#pragma once
// What hins-tlm knows about the link: every frame received is checked against the firmware's
// catalog (hins/telemetry/frame_codec.hpp, the same decoders the DBC describes) and watched for
//   bad checksums (and wrong lengths),
//   counter jumps: the rolling counter did not advance by one (frames were lost),
//   gaps: no frame of a periodic message for more than 1.5 of its periods,
//   stale solutions: the NAV frame's time of validity did not advance,
//   stale messages: at the time asked about, nothing for more than 3 periods;
// and it reports every command and command acknowledgement it sees (what was asked, the answer).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hins/hal/can.hpp"
#include "hins/telemetry/frame_codec.hpp"
#include "hins/telemetry/telemetry_schedule.hpp"

namespace hins::sim {

enum class LinkEventKind : std::uint8_t { bad_checksum, wrong_length, counter_jump, gap, stale_solution, command };
inline constexpr std::size_t kLinkEventKinds = 6;
const char* to_string(LinkEventKind k);

// The name of an enumerated signal's raw value (the DBC's VAL_ table), "?" if it has none.
const char* value_name(telemetry::MessageId id, std::size_t signal, double raw);

struct LinkEvent {
  hal::TimeUs t_us = 0;
  LinkEventKind kind = LinkEventKind::bad_checksum;
  telemetry::MessageId message = telemetry::MessageId::nav;
  std::string text;  // one line: "HINS_ATT_SEL: counter 3 -> 6 (2 frames lost)"
};

struct MessageStats {
  std::uint64_t frames = 0;  // good frames
  std::uint64_t bad_checksums = 0;
  std::uint64_t wrong_lengths = 0;
  std::uint64_t counter_jumps = 0;
  std::uint64_t frames_lost = 0;  // as the counter jumps tell (modulo 16)
  std::uint64_t gaps = 0;
  hal::TimeUs first_rx_us = -1, last_rx_us = -1;
  hal::TimeUs max_interval_us = 0;
  std::uint8_t last_counter = 0;
  std::array<double, telemetry::kMaxSignals> values{};  // the last good frame's signals
};

class TelemetryMonitor {
 public:
  explicit TelemetryMonitor(const telemetry::TelemetrySchedule& schedule = telemetry::default_schedule());

  // One frame received at rx_us (times must not go backwards); returns what it decoded to.
  telemetry::UnpackedFrame feed(hal::TimeUs rx_us, const hal::CanFrame& frame);
  // A frame that is not a classic data frame (remote, FD) seen on the same bus.
  void feed_foreign(hal::TimeUs rx_us);

  const MessageStats& stats(telemetry::MessageId id) const { return stats_[telemetry::index_of(id)]; }
  // Periodic messages seen before whose last frame is older than 3 periods at now_us.
  bool stale(telemetry::MessageId id, hal::TimeUs now_us) const;
  const std::vector<LinkEvent>& events() const { return events_; }
  std::uint64_t event_count(LinkEventKind k) const { return event_counts_[static_cast<std::size_t>(k)]; }
  std::uint64_t foreign_frames() const { return foreign_; }  // not in the catalog, or not classic data
  std::uint64_t total_frames() const { return total_; }
  hal::TimeUs last_rx_us() const { return last_rx_us_; }

 private:
  void event(hal::TimeUs t, LinkEventKind k, telemetry::MessageId m, std::string text);
  void command_event(hal::TimeUs t, const telemetry::UnpackedFrame& u);

  telemetry::TelemetrySchedule schedule_;
  std::array<MessageStats, telemetry::kMessageCount> stats_{};
  std::vector<LinkEvent> events_;
  std::array<std::uint64_t, kLinkEventKinds> event_counts_{};
  std::uint64_t foreign_ = 0, total_ = 0;
  hal::TimeUs last_rx_us_ = -1;
};

}  // namespace hins::sim
