#pragma once
// Commands from the ground (frame COMMAND) and their acknowledgement (COMMAND_ACK). A command
// is executed only if its frame is intact (8 bytes, CRC-8 over identifier and data), its
// sequence number is the one expected, the command is known and one the caller carries out,
// its argument is valid, and the vehicle is on the ground (checked in that order; the caller
// states the last two in CommandConditions). Every command frame is answered by exactly one
// ACK that says accepted, or refused and why. The protocol is stop-and-wait: send, wait for
// the ACK, send the next.
//
// Sequence numbers: the first intact command after start-up sets the sequence; after that each
// command must carry the previous one's + 1 (mod 256). A command that was answered (accepted or
// refused for what it asked) uses up its number; a corrupted or out-of-sequence one does not.
// A retransmission (same number, same bytes) is answered with the same ACK again and is not
// executed twice, so a ground station that lost an ACK can simply resend.
#include <cstdint>
#include <optional>

#include "hins/hal/can.hpp"

namespace hins::telemetry {

enum class CommandCode : std::uint8_t { start_alignment = 1, reset = 2, set_mode = 3 };
enum class RefusalReason : std::uint8_t {
  none = 0,
  in_flight,        // commands are accepted only on the ground
  bad_checksum,     // CRC-8 mismatch: the frame is not trusted at all
  bad_sequence,     // not the expected sequence number (see next_sequence in the ACK)
  unknown_command,
  bad_argument,
  bad_length,       // not an 8-byte standard frame
  unsupported,      // a known command this firmware does not carry out
};
// The attitude source a set_mode command asks for (its argument).
enum class ModeRequest : std::uint8_t { automatic = 0, gyro = 1, abins = 2 };
// reset asks for this argument ("RSET"), so a stray frame cannot restart the firmware.
inline constexpr std::uint32_t kResetKey = 0x52534554u;

constexpr const char* to_string(CommandCode c) {
  switch (c) {
    case CommandCode::start_alignment: return "start_alignment";
    case CommandCode::reset: return "reset";
    case CommandCode::set_mode: return "set_mode";
  }
  return "unknown";
}
constexpr const char* to_string(RefusalReason r) {
  switch (r) {
    case RefusalReason::none: return "none";
    case RefusalReason::in_flight: return "in_flight";
    case RefusalReason::bad_checksum: return "bad_checksum";
    case RefusalReason::bad_sequence: return "bad_sequence";
    case RefusalReason::unknown_command: return "unknown_command";
    case RefusalReason::bad_argument: return "bad_argument";
    case RefusalReason::bad_length: return "bad_length";
    case RefusalReason::unsupported: return "unsupported";
  }
  return "unknown";
}

struct Command {
  CommandCode code = CommandCode::start_alignment;
  std::uint8_t sequence = 0;
  std::uint32_t argument = 0;
};

// A set of commands, one bit (1 << code) each.
using CommandSet = std::uint8_t;
constexpr CommandSet command_bit(CommandCode c) { return static_cast<CommandSet>(1u << static_cast<unsigned>(c)); }
inline constexpr CommandSet kAllCommands = command_bit(CommandCode::start_alignment) |
                                           command_bit(CommandCode::reset) | command_bit(CommandCode::set_mode);

// What the decision needs from the vehicle, filled by the caller every cycle. The defaults
// refuse everything.
struct CommandConditions {
  bool on_ground = false;     // false: every command is refused (in_flight)
  CommandSet executable = 0;  // the commands the caller carries out; others are unsupported
};

struct CommandAck {
  std::uint8_t command = 0;   // the command byte as received
  std::uint8_t sequence = 0;  // the sequence number as received
  bool accepted = false;
  RefusalReason reason = RefusalReason::none;
  std::uint8_t next_sequence = 0;  // what the next command must carry
};

struct CommandVerdict {
  std::optional<Command> execute;  // set only for a command the caller must carry out now
  CommandAck ack;
};

// The COMMAND frame a ground station sends (tests and tools use it too).
hal::CanFrame encode_command(const Command& c);
// The COMMAND_ACK frame; counter is the ACK's rolling counter.
hal::CanFrame encode_ack(const CommandAck& ack, std::uint8_t counter);

class CommandGate {
 public:
  // Judges one COMMAND frame; the caller sends verdict.ack (encode_ack) and executes
  // verdict.execute if set.
  CommandVerdict judge(const hal::CanFrame& frame, const CommandConditions& conditions);

 private:
  bool synced_ = false;
  std::uint8_t next_sequence_ = 0;
  bool have_last_ = false;
  hal::CanFrame last_frame_{};
  CommandAck last_ack_{};
};

}  // namespace hins::telemetry
