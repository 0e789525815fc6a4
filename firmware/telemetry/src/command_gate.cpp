#include "hins/telemetry/command.hpp"

#include "hins/telemetry/frame_codec.hpp"

namespace hins::telemetry {
namespace {

bool known(std::uint8_t code) {
  return code >= static_cast<std::uint8_t>(CommandCode::start_alignment) &&
         code <= static_cast<std::uint8_t>(CommandCode::set_mode);
}

bool argument_ok(CommandCode code, std::uint32_t arg) {
  switch (code) {
    case CommandCode::start_alignment: return arg == 0;
    case CommandCode::reset: return arg == kResetKey;
    case CommandCode::set_mode: return arg <= static_cast<std::uint32_t>(ModeRequest::abins);
  }
  return false;
}

bool same_frame(const hal::CanFrame& a, const hal::CanFrame& b) {
  return a.id == b.id && a.extended == b.extended && a.dlc == b.dlc && a.data == b.data;
}

}  // namespace

hal::CanFrame encode_command(const Command& c) {
  const double v[] = {static_cast<double>(c.code), static_cast<double>(c.sequence), static_cast<double>(c.argument)};
  return pack_frame(message_spec(MessageId::command), v, 0);
}

hal::CanFrame encode_ack(const CommandAck& ack, std::uint8_t counter) {
  const double v[] = {static_cast<double>(ack.command), static_cast<double>(ack.sequence), ack.accepted ? 1.0 : 0.0,
                      static_cast<double>(ack.reason), static_cast<double>(ack.next_sequence)};
  return pack_frame(message_spec(MessageId::command_ack), v, counter);
}

CommandVerdict CommandGate::judge(const hal::CanFrame& frame, const CommandConditions& conditions) {
  CommandVerdict v;
  v.ack.command = frame.data[0];
  v.ack.sequence = frame.data[1];
  v.ack.next_sequence = synced_ ? next_sequence_ : 0;
  auto refuse = [&](RefusalReason r) {
    v.ack.reason = r;
    return v;
  };
  const UnpackedFrame u = unpack_frame(frame);
  if (u.error == FrameError::wrong_length || u.error == FrameError::extended_id) return refuse(RefusalReason::bad_length);
  if (u.error != FrameError::ok) return refuse(RefusalReason::bad_checksum);

  if (have_last_ && same_frame(frame, last_frame_)) {
    v.ack = last_ack_;  // a retransmission: answer again, do not execute again
    return v;
  }
  if (synced_ && v.ack.sequence != next_sequence_) return refuse(RefusalReason::bad_sequence);

  // From here on the command is answered for what it asks and uses up its sequence number.
  synced_ = true;
  next_sequence_ = static_cast<std::uint8_t>(v.ack.sequence + 1);
  v.ack.next_sequence = next_sequence_;
  const std::uint32_t arg = static_cast<std::uint32_t>(u.values[2]);
  const auto code = static_cast<CommandCode>(v.ack.command);
  if (!known(v.ack.command)) {
    v.ack.reason = RefusalReason::unknown_command;
  } else if ((conditions.executable & command_bit(code)) == 0) {
    v.ack.reason = RefusalReason::unsupported;
  } else if (!argument_ok(code, arg)) {
    v.ack.reason = RefusalReason::bad_argument;
  } else if (!conditions.on_ground) {
    v.ack.reason = RefusalReason::in_flight;
  } else {
    v.ack.accepted = true;
    v.execute = Command{code, v.ack.sequence, arg};
  }
  have_last_ = true;
  last_frame_ = frame;
  last_ack_ = v.ack;
  return v;
}

}  // namespace hins::telemetry
