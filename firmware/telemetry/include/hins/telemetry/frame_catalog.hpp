#pragma once
// Every frame hins puts on (or takes from) the bus: identifier, name, default period and phase,
// and signal layout. docs/telemetry.md has the table; docs/telemetry/hins.dbc is this catalog
// as a DBC file (a test keeps the two identical).
//
// Common layout: payload in bits 0..51, a 4-bit rolling counter in bits 52..55 (incremented on
// every transmission of that identifier), a CRC-8 in bits 56..63 (frame_codec.hpp). The
// command frame carries an 8-bit sequence number instead of the counter. Frames of the three
// solution groups also carry the 4-bit cycle tag in bits 48..51: frames with the same tag
// belong to the cycle whose time of validity the NAV frame with that tag states.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hins/telemetry/signal_spec.hpp"
#include "hins/telemetry/telemetry_input.hpp"

namespace hins::telemetry {

enum class MessageId : std::uint8_t {
  command, command_ack,
  nav, att_sel, rate_sel, vel_sel, lat_sel, lon_sel, alt_sel,
  mode, health, sched, faults, saturation,
  att_aut, rate_aut, vel_aut, lat_aut, lon_aut, alt_aut,
  att_cor, rate_cor, vel_cor, lat_cor, lon_cor, alt_cor,
  heartbeat, checksums,
};
inline constexpr std::size_t kMessageCount = 28;

enum class Direction : std::uint8_t { tx, rx };  // as seen from hins

struct MessageSpec {
  MessageId id;
  const char* name;
  std::uint32_t can_id;         // 11-bit standard identifier
  Direction direction;
  std::uint16_t period_cycles;  // default period in 100 Hz cycles; 0 = sent on an event
  std::uint16_t phase_cycles;   // sent at cycles k with k % period == phase % period
  bool has_counter;             // the 4-bit rolling counter in bits 52..55
  std::span<const SignalSpec> signals;  // payload signals (counter and checksum not listed)
  const char* comment;
};

inline constexpr std::uint8_t kCounterStartBit = 52;
inline constexpr std::uint8_t kCounterBits = 4;
inline constexpr std::uint8_t kChecksumStartBit = 56;
inline constexpr std::uint8_t kTagStartBit = 48;
inline constexpr std::uint8_t kFrameBytes = 8;

std::span<const MessageSpec, kMessageCount> message_catalog();
const MessageSpec& message_spec(MessageId id);
const MessageSpec* find_message(std::uint32_t can_id);  // nullptr for an identifier not in the catalog

constexpr std::size_t index_of(MessageId id) { return static_cast<std::size_t>(id); }

// The solution group a message belongs to (the first frame's channel), or false if none.
bool solution_channel(MessageId id, Channel& out);

}  // namespace hins::telemetry
