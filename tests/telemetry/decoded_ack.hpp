#pragma once
// A COMMAND_ACK frame read back the way a ground station reads it (tests only: the firmware
// never decodes its own ACKs).
#include <gtest/gtest.h>

#include "hins/telemetry/command.hpp"
#include "hins/telemetry/frame_codec.hpp"

namespace hins::telemetry::testing {

inline CommandAck decoded_ack(const hal::CanFrame& frame) {
  const UnpackedFrame u = unpack_frame(frame);
  EXPECT_EQ(u.error, FrameError::ok);
  EXPECT_EQ(u.spec->id, MessageId::command_ack);
  return {static_cast<std::uint8_t>(u.values[0]), static_cast<std::uint8_t>(u.values[1]), u.values[2] != 0,
          static_cast<RefusalReason>(u.values[3]), static_cast<std::uint8_t>(u.values[4])};
}

// Every field of the ACK as expected.
inline void expect_ack(const CommandAck& got, const CommandAck& want) {
  EXPECT_EQ(got.command, want.command);
  EXPECT_EQ(got.sequence, want.sequence);
  EXPECT_EQ(got.accepted, want.accepted);
  EXPECT_EQ(got.reason, want.reason) << to_string(got.reason);
  EXPECT_EQ(got.next_sequence, want.next_sequence);
}

}  // namespace hins::telemetry::testing
