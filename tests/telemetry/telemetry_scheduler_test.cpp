#include "hins/telemetry/telemetry_scheduler.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "hins/test/scoped_no_alloc.hpp"
#include "telemetry_test_input.hpp"
#include "test_can_bus.hpp"

namespace hins::telemetry {
namespace {

using testing::FixedCanBus;
using testing::sample_input;

std::vector<std::uint32_t> ids_sent(const FixedCanBus& bus) {
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < bus.sent_count; ++i) ids.push_back(bus.sent[i].id);
  return ids;
}

TEST(TelemetryScheduler, SendsWhatIsDueInCatalogOrder) {
  FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  EXPECT_EQ(scheduler.send_due(sample_input(0)).sent, 8u);
  EXPECT_EQ(ids_sent(bus), (std::vector<std::uint32_t>{0x100, 0x101, 0x102, 0x103, 0x104, 0x105, 0x106, 0x110}));
  bus.clear();
  scheduler.send_due(sample_input(14));
  EXPECT_EQ(ids_sent(bus),
            (std::vector<std::uint32_t>{0x100, 0x101, 0x102, 0x103, 0x104, 0x105, 0x106, 0x124, 0x125, 0x126}));
  bus.clear();
  scheduler.send_due(sample_input(201));  // phase 1 of 100: FAULTS, and ATT_AUT
  EXPECT_EQ(ids_sent(bus),
            (std::vector<std::uint32_t>{0x100, 0x101, 0x102, 0x103, 0x104, 0x105, 0x106, 0x113, 0x121}));
}

TEST(TelemetryScheduler, EachIdentifierHasItsOwnRollingCounter) {
  FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  std::vector<int> nav, mode;
  for (std::uint32_t k = 0; k < 40; ++k) {
    bus.clear();
    scheduler.send_due(sample_input(k));
    for (std::size_t i = 0; i < bus.sent_count; ++i) {
      const UnpackedFrame u = unpack_frame(bus.sent[i]);
      ASSERT_EQ(u.error, FrameError::ok);
      if (u.spec->id == MessageId::nav) nav.push_back(u.counter);
      if (u.spec->id == MessageId::mode) mode.push_back(u.counter);
    }
  }
  ASSERT_EQ(mode.size(), 4u);
  EXPECT_EQ(mode, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(nav.size(), 40u);
  for (std::size_t i = 1; i < nav.size(); ++i) EXPECT_EQ(nav[i], static_cast<int>((nav[i - 1] + 1) % 16));
}

TEST(TelemetryScheduler, RefusedFramesAreCountedAndStillAdvanceTheCounter) {
  FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  scheduler.send_due(sample_input(0));
  bus.refuse = true;
  const SendReport refused = scheduler.send_due(sample_input(1));
  EXPECT_EQ(refused.sent, 0u);
  EXPECT_EQ(refused.refused, 9u);  // the selected group, FAULTS and ATT_AUT
  EXPECT_EQ(scheduler.dropped(), 9u);
  bus.refuse = false;
  bus.clear();
  scheduler.send_due(sample_input(2));
  const UnpackedFrame nav = unpack_frame(bus.sent[0]);
  EXPECT_EQ(nav.counter, 2);  // 0 sent, 1 refused: the receiver sees one missing
  bus.clear();
  scheduler.send_due(sample_input(101));
  const UnpackedFrame faults = unpack_frame(bus.sent[7]);
  ASSERT_EQ(faults.spec->id, MessageId::faults);
  EXPECT_EQ(faults.values[2], 9);  // tlm_dropped
}

TEST(TelemetryScheduler, TheCycleAllocatesNothing) {
  FixedCanBus bus;
  TelemetryScheduler scheduler(bus);
  const TelemetryInput in = sample_input(100);
  bus.queue(encode_command({CommandCode::start_alignment, 1, 0}));
  hins::test::ScopedNoAlloc no_alloc;
  scheduler.send_due(in);
  EXPECT_TRUE(scheduler.service_commands({true, kAllCommands}).has_value());
}

TEST(TelemetryScheduler, ScheduleRulesAreChecked) {
  EXPECT_TRUE(check_schedule(default_schedule()).ok);
  TelemetrySchedule nav_slow = default_schedule();
  nav_slow.slot(MessageId::nav).period_cycles = 2;
  EXPECT_FALSE(check_schedule(nav_slow).ok);
  EXPECT_STREQ(check_schedule(nav_slow).message, "HINS_NAV");
  TelemetrySchedule split = default_schedule();
  split.slot(MessageId::lon_cor).phase_cycles = 3;
  EXPECT_STREQ(check_schedule(split).message, "HINS_LON_COR");
  TelemetrySchedule periodic_ack = default_schedule();
  periodic_ack.slot(MessageId::command_ack).period_cycles = 10;
  EXPECT_STREQ(check_schedule(periodic_ack).message, "HINS_COMMAND_ACK");
  TelemetrySchedule too_slow = default_schedule();
  too_slow.slot(MessageId::heartbeat).period_cycles = 6001;
  EXPECT_STREQ(check_schedule(too_slow).message, "HINS_HEARTBEAT");
  TelemetrySchedule status_only = default_schedule();
  for (const MessageSpec& m : message_catalog()) {
    Channel c{};
    if (solution_channel(m.id, c)) status_only.slot(m.id).period_cycles = 0;
  }
  EXPECT_TRUE(check_schedule(status_only).ok);  // no solution frames: NAV may be off too
}

}  // namespace
}  // namespace hins::telemetry
