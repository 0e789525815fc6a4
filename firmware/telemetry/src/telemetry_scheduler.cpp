#include "hins/telemetry/telemetry_scheduler.hpp"

namespace hins::telemetry {

TelemetryScheduler::TelemetryScheduler(hal::CanBus& bus, const TelemetrySchedule& schedule)
    : bus_(bus), schedule_(schedule) {}

void TelemetryScheduler::send(const hal::CanFrame& frame, SendReport& report) {
  if (bus_.send(frame) == hal::Status::ok) {
    ++report.sent;
  } else {
    ++report.refused;
    ++dropped_;
  }
}

SendReport TelemetryScheduler::send_due(const TelemetryInput& in) {
  SendReport report;
  const LinkStatus link{bus_.error_counters(), dropped_};
  for (const MessageSpec& m : message_catalog()) {
    if (m.direction != Direction::tx || !schedule_.due(m.id, in.cycle)) continue;
    std::uint8_t& counter = counters_[index_of(m.id)];
    send(encode_frame(m.id, in, link, counter), report);
    counter = static_cast<std::uint8_t>((counter + 1) & 0xF);
  }
  return report;
}

std::optional<Command> TelemetryScheduler::service_commands(const CommandConditions& conditions) {
  const std::uint32_t command_id = message_spec(MessageId::command).can_id;
  hal::CanFrame frame;
  for (std::uint32_t i = 0; i < kMaxReceivePerCycle; ++i) {
    if (bus_.receive(frame) != hal::Status::ok) break;
    if (frame.extended || frame.id != command_id) continue;
    const CommandVerdict verdict = gate_.judge(frame, conditions);
    std::uint8_t& counter = counters_[index_of(MessageId::command_ack)];
    SendReport ignored;
    send(encode_ack(verdict.ack, counter), ignored);
    counter = static_cast<std::uint8_t>((counter + 1) & 0xF);
    return verdict.execute;
  }
  return std::nullopt;
}

}  // namespace hins::telemetry
