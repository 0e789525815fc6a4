#include "hins/sim/candump.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hins/sim/input_error.hpp"
#include "hins/sim/recording_can_bus.hpp"
#include "hins/telemetry/telemetry_scheduler.hpp"
#include "hins/test/scratch_dir.hpp"

namespace hins::sim {
namespace {

class ManualClock final : public hal::MonotonicClock {
 public:
  hal::TimeUs now_us() const override { return now; }
  hal::TimeUs now = 0;
};

hal::CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes, bool extended = false) {
  hal::CanFrame f;
  f.id = id;
  f.extended = extended;
  for (std::uint8_t b : bytes) f.data[f.dlc++] = b;
  return f;
}

TEST(TlmCandump, LinesHaveSixDecimalsAndUppercaseHex) {
  EXPECT_EQ(format_candump_line(1234567, "can0", frame(0x101, {0x00, 0x1a, 0xff, 0x7, 0, 0, 0, 0xc3})),
            "(1.234567) can0 101#001AFF07000000C3");
  EXPECT_EQ(format_candump_line(5, "vcan1", frame(0x1ABCDEF0, {0xde, 0xad}, true)), "(0.000005) vcan1 1ABCDEF0#DEAD");
  EXPECT_EQ(format_candump_line(930000000, "can0", frame(0x7FF, {})), "(930.000000) can0 7FF#");
  EXPECT_THROW(format_candump_line(-1, "can0", frame(1, {})), std::invalid_argument);
  EXPECT_THROW(format_candump_line(0, "can0", frame(0x800, {})), std::invalid_argument);
}

TEST(TlmCandump, ParsingGivesBackWhatWasWritten) {
  const hal::CanFrame f = frame(0x106, {1, 2, 3, 4, 5, 6, 7, 8});
  const CandumpRecord r = parse_candump_line(format_candump_line(1436509052249713, "can0", f), "x");
  EXPECT_EQ(r.time_us, 1436509052249713);
  EXPECT_EQ(r.iface, "can0");
  EXPECT_EQ(r.kind, CandumpKind::data);
  EXPECT_EQ(r.frame.id, 0x106u);
  EXPECT_FALSE(r.frame.extended);
  EXPECT_EQ(r.frame.dlc, 8);
  EXPECT_EQ(r.frame.data, f.data);
  EXPECT_EQ(r.frame.time_us, r.time_us);
  const CandumpRecord ext = parse_candump_line("(2.000001) can1 00000123#11.22", "x");
  EXPECT_TRUE(ext.frame.extended);
  EXPECT_EQ(ext.frame.id, 0x123u);
  EXPECT_EQ(ext.frame.dlc, 2);
  EXPECT_EQ(parse_candump_line("(2.000001) can1 123#R", "x").kind, CandumpKind::remote);
  EXPECT_EQ(parse_candump_line("(2.000001) can1 123##1AABB", "x").kind, CandumpKind::fd);
  EXPECT_EQ(parse_candump_line("(2.000001) can1 123#0102\r", "x").frame.dlc, 2);
}

TEST(TlmCandump, ABadLineIsOneErrorNamingFileAndLine) {
  for (const char* bad : {"1.000000 can0 101#00", "(1.00000) can0 101#00", "(1.000000) can0 1011#00",
                          "(1.000000) can0 101#0", "(1.000000) can0 101#001122334455667788", "(1.000000) can0 101",
                          "(1.000000) can0 800#00", "(x.000000) can0 101#00", "(1.000000) can0 1G1#00"}) {
    std::istringstream in(std::string("(0.000000) can0 100#00\n") + bad + "\n");
    CandumpReader reader(in, "run.candump");
    CandumpRecord r;
    ASSERT_TRUE(reader.next(r));
    try {
      reader.next(r);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("run.candump:2: '", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST(TlmCandump, WriterAndReaderRoundTripAFile) {
  const auto file = hins::test::scratch_dir("tlm_candump_roundtrip.candump");
  CandumpWriter writer(file);
  writer.write(10000, frame(0x100, {9, 8, 7, 6, 5, 4, 3, 2}));
  hal::CanFrame stamped = frame(0x1F0, {1});
  stamped.time_us = 20000;
  writer.write(stamped);
  writer.close();
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "(0.010000) can0 100#0908070605040302\n(0.020000) can0 1F0#01\n");
  std::istringstream again(text.str());
  CandumpReader reader(again, file.string());
  CandumpRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.time_us, 10000);
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.frame.id, 0x1F0u);
  EXPECT_FALSE(reader.next(r));
  std::filesystem::remove(file);
}

TEST(TlmCandump, TheRecordingBusStampsFramesWithSimulatedTime) {
  ManualClock clock;
  RecordingCanBus bus(clock);
  clock.now = 1230000;
  EXPECT_EQ(bus.send(frame(0x100, {1})), hal::Status::ok);
  clock.now = 1240000;
  EXPECT_EQ(bus.send(frame(0x101, {2})), hal::Status::ok);
  bus.fail_sends(hal::Status::busy);
  EXPECT_EQ(bus.send(frame(0x102, {3})), hal::Status::busy);
  EXPECT_EQ(bus.error_counters().tx_dropped, 1u);
  const auto sent = bus.take_sent();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].time_us, 1230000);
  EXPECT_EQ(sent[1].time_us, 1240000);
  EXPECT_TRUE(bus.sent().empty());

  hal::CanFrame got;
  EXPECT_EQ(bus.receive(got), hal::Status::not_ready);
  bus.inject(frame(0x080, {4}));
  EXPECT_EQ(bus.receive(got), hal::Status::ok);
  EXPECT_EQ(got.id, 0x080u);
  EXPECT_EQ(got.time_us, 1240000);
}

TEST(TlmCandump, TheControllersErrorCountersReachTheHealthFrame) {
  ManualClock clock;
  RecordingCanBus bus(clock);
  bus.set_error_counters({96, 12, false, true, 0});
  telemetry::TelemetryScheduler scheduler(bus);
  telemetry::TelemetryInput in;
  in.cycle = 5;  // HEALTH's phase
  scheduler.send_due(in);
  const auto sent = bus.take_sent();
  const auto health = std::find_if(sent.begin(), sent.end(), [](const hal::CanFrame& f) {
    return f.id == telemetry::message_spec(telemetry::MessageId::health).can_id;
  });
  ASSERT_NE(health, sent.end());
  const telemetry::UnpackedFrame u = telemetry::unpack_frame(*health);
  EXPECT_EQ(u.values[2], 96);
  EXPECT_EQ(u.values[3], 12);
  EXPECT_EQ(u.values[4], 0);
  EXPECT_EQ(u.values[5], 1);
}

}  // namespace
}  // namespace hins::sim
