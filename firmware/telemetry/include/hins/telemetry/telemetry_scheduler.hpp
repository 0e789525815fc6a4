#pragma once
// Puts the telemetry on the bus: each 100 Hz cycle the frames the schedule makes due (in
// catalog order, so NAV leads its group), and the answer to at most one ground command.
#include <array>
#include <cstdint>
#include <optional>

#include "hins/hal/can.hpp"
#include "hins/telemetry/command.hpp"
#include "hins/telemetry/frame_encoders.hpp"
#include "hins/telemetry/telemetry_schedule.hpp"

namespace hins::telemetry {

struct SendReport {
  std::uint32_t sent = 0;
  std::uint32_t refused = 0;  // send() did not return ok (counted in FAULTS.tlm_dropped)
};

class TelemetryScheduler {
 public:
  // The schedule must pass check_schedule (the caller checks it at init, as with any config).
  explicit TelemetryScheduler(hal::CanBus& bus, const TelemetrySchedule& schedule = default_schedule());

  // Sends the frames due at in.cycle. A refused frame still advances its rolling counter, so
  // the receiver sees the loss.
  SendReport send_due(const TelemetryInput& in);

  // Reads what arrived (at most kMaxReceivePerCycle frames, others than COMMAND are dropped)
  // up to and including the first COMMAND, judges it on the conditions (CommandGate), sends
  // its COMMAND_ACK, and returns it if the caller is to execute it now.
  std::optional<Command> service_commands(const CommandConditions& conditions);

  static constexpr std::uint32_t kMaxReceivePerCycle = 8;

  std::uint32_t dropped() const { return dropped_; }

 private:
  void send(const hal::CanFrame& frame, SendReport& report);

  hal::CanBus& bus_;
  TelemetrySchedule schedule_;
  std::array<std::uint8_t, kMessageCount> counters_{};
  std::uint32_t dropped_ = 0;
  CommandGate gate_;
};

}  // namespace hins::telemetry
