#include "hins/sim/telemetry_monitor.hpp"

#include <algorithm>
#include <cstdio>

namespace hins::sim {

using telemetry::FrameError;
using telemetry::MessageId;

namespace {

constexpr hal::TimeUs kCycleUs = 10000;

std::string seconds(hal::TimeUs us) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f s", static_cast<double>(us) * 1e-6);
  return b;
}

}  // namespace

const char* to_string(LinkEventKind k) {
  switch (k) {
    case LinkEventKind::bad_checksum: return "bad_checksum";
    case LinkEventKind::wrong_length: return "wrong_length";
    case LinkEventKind::counter_jump: return "counter_jump";
    case LinkEventKind::gap: return "gap";
    case LinkEventKind::stale_solution: return "stale_solution";
    case LinkEventKind::command: return "command";
  }
  return "unknown";
}

const char* value_name(MessageId id, std::size_t signal, double raw) {
  for (const auto& n : telemetry::message_spec(id).signals[signal].values)
    if (n.raw == static_cast<int>(raw)) return n.name;
  return "?";
}

TelemetryMonitor::TelemetryMonitor(const telemetry::TelemetrySchedule& schedule) : schedule_(schedule) {}

void TelemetryMonitor::event(hal::TimeUs t, LinkEventKind k, MessageId m, std::string text) {
  ++event_counts_[static_cast<std::size_t>(k)];
  events_.push_back({t, k, m, telemetry::message_spec(m).name + (": " + text)});
}

// "start_alignment seq 7 argument 0x00000000" for a command, "start_alignment seq 7 accepted,
// next 8" or "set_mode seq 0 refused (unsupported), next 1" for its acknowledgement.
void TelemetryMonitor::command_event(hal::TimeUs t, const telemetry::UnpackedFrame& u) {
  const MessageId id = u.spec->id;
  const auto& v = u.values;
  const char* name = value_name(id, 0, v[0]);
  std::string text = (name[0] == '?' ? "command " + std::to_string(static_cast<int>(v[0])) : std::string(name)) +
                     " seq " + std::to_string(static_cast<int>(v[1]));
  if (id == MessageId::command) {
    char arg[24];
    std::snprintf(arg, sizeof arg, " argument 0x%08X", static_cast<unsigned>(v[2]));
    text += arg;
  } else {
    text += v[2] != 0 ? std::string(" accepted") : std::string(" refused (") + value_name(id, 3, v[3]) + ")";
    text += ", next " + std::to_string(static_cast<int>(v[4]));
  }
  event(t, LinkEventKind::command, id, text);
}

void TelemetryMonitor::feed_foreign(hal::TimeUs rx_us) {
  ++total_;
  ++foreign_;
  last_rx_us_ = std::max(last_rx_us_, rx_us);
}

telemetry::UnpackedFrame TelemetryMonitor::feed(hal::TimeUs rx_us, const hal::CanFrame& frame) {
  ++total_;
  last_rx_us_ = std::max(last_rx_us_, rx_us);
  const telemetry::UnpackedFrame u = telemetry::unpack_frame(frame);
  if (u.spec == nullptr) {
    ++foreign_;
    return u;
  }
  const MessageId id = u.spec->id;
  MessageStats& s = stats_[telemetry::index_of(id)];
  if (u.error == FrameError::wrong_length) {
    ++s.wrong_lengths;
    event(rx_us, LinkEventKind::wrong_length, id, "length " + std::to_string(frame.dlc) + ", expected 8");
    return u;
  }
  if (u.error == FrameError::bad_checksum) {
    ++s.bad_checksums;
    event(rx_us, LinkEventKind::bad_checksum, id, "checksum mismatch, frame ignored");
    return u;
  }
  const std::uint16_t period = schedule_.slot(id).period_cycles;
  if (s.frames > 0) {
    const hal::TimeUs interval = rx_us - s.last_rx_us;
    s.max_interval_us = std::max(s.max_interval_us, interval);
    if (period != 0 && 2 * interval > 3 * kCycleUs * period) {
      ++s.gaps;
      event(rx_us, LinkEventKind::gap, id,
            "no frame for " + seconds(interval) + " (period " + seconds(kCycleUs * period) + ")");
    }
    if (u.spec->has_counter) {
      const std::uint8_t expected = static_cast<std::uint8_t>((s.last_counter + 1) & 0xF);
      if (u.counter != expected) {
        const unsigned lost = static_cast<unsigned>((u.counter - expected) & 0xF);
        ++s.counter_jumps;
        s.frames_lost += lost;
        event(rx_us, LinkEventKind::counter_jump, id,
              "counter " + std::to_string(s.last_counter) + " -> " + std::to_string(u.counter) + " (" +
                  std::to_string(lost) + " frames lost, modulo 16)");
      }
    }
    if (id == MessageId::nav && u.values[0] <= s.values[0]) {
      event(rx_us, LinkEventKind::stale_solution, id,
            "time of validity did not advance (" + seconds(static_cast<hal::TimeUs>(u.values[0] * 1e6 + 0.5)) + ")");
    }
  } else {
    s.first_rx_us = rx_us;
  }
  if (id == MessageId::command || id == MessageId::command_ack) command_event(rx_us, u);
  ++s.frames;
  s.last_rx_us = rx_us;
  s.last_counter = u.counter;
  s.values = u.values;
  return u;
}

bool TelemetryMonitor::stale(MessageId id, hal::TimeUs now_us) const {
  const MessageStats& s = stats(id);
  const std::uint16_t period = schedule_.slot(id).period_cycles;
  return period != 0 && s.frames > 0 && now_us - s.last_rx_us > 3 * kCycleUs * period;
}

}  // namespace hins::sim
