// The ground station's side of commands: hins-tlm makes the command frames (for cansend) and
// reports every command and acknowledgement it sees; end to end, the firmware on the simulated
// bus answers them and the candump of that bus tells the story.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/candump.hpp"
#include "hins/sim/telemetry_monitor.hpp"
#include "hins/test/launcher_sample_source.hpp"
#include "telemetry_stream.hpp"
#include "tlm_run.hpp"

namespace hins::sim {
namespace {

using telemetry::CommandAck;
using telemetry::CommandCode;
using telemetry::RefusalReason;

using testing::tlm;
using testing::TlmRun;

// hins-tlm --command's output read back as the frame cansend would put on the bus.
hal::CanFrame command_from_tlm(const std::vector<std::string>& args) {
  const TlmRun r = tlm(args);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.back(), '\n');
  return parse_candump_line("(0.000000) can0 " + r.out.substr(0, r.out.size() - 1), "hins-tlm --command").frame;
}

bool same_frame(const hal::CanFrame& a, const hal::CanFrame& b) {
  return a.id == b.id && a.extended == b.extended && a.dlc == b.dlc && a.data == b.data;
}

TEST(TlmCli, ItPrintsCommandFramesForCansend) {
  EXPECT_EQ(tlm({"--command", "start_alignment", "7"}).out, "080#010700000000001E\n");
  EXPECT_TRUE(same_frame(command_from_tlm({"--command", "reset", "255"}),
                         telemetry::encode_command({CommandCode::reset, 255, telemetry::kResetKey})));
  EXPECT_TRUE(same_frame(command_from_tlm({"--command", "set_mode", "0x10", "2"}),
                         telemetry::encode_command({CommandCode::set_mode, 16, 2})));
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--command", "launch", "1"}, {"--command", "reset", "256"},
        {"--command", "reset"}, {"--command", "set_mode", "1", "0x100000000"}, {"--command", "reset", "1x"}}) {
    const TlmRun r = tlm(bad);
    EXPECT_EQ(r.rc, 2) << bad[1];
    EXPECT_EQ(r.err.rfind("hins-tlm: ", 0), 0u) << r.err;
  }
}

TEST(TlmMonitor, CommandsAndTheirAcknowledgementsAreEvents) {
  TelemetryMonitor m;
  m.feed(1000, telemetry::encode_command({CommandCode::set_mode, 4, 1}));
  m.feed(2000, telemetry::encode_ack(CommandAck{3, 4, false, RefusalReason::unsupported, 5}, 0));
  m.feed(3000, telemetry::encode_ack(CommandAck{1, 5, true, RefusalReason::none, 6}, 1));
  m.feed(4000, telemetry::encode_ack(CommandAck{9, 6, false, RefusalReason::unknown_command, 7}, 2));
  ASSERT_EQ(m.events().size(), 4u);
  EXPECT_EQ(m.events()[0].text, "HINS_COMMAND: set_mode seq 4 argument 0x00000001");
  EXPECT_EQ(m.events()[1].text, "HINS_COMMAND_ACK: set_mode seq 4 refused (unsupported), next 5");
  EXPECT_EQ(m.events()[2].text, "HINS_COMMAND_ACK: start_alignment seq 5 accepted, next 6");
  EXPECT_EQ(m.events()[3].text, "HINS_COMMAND_ACK: command 9 seq 6 refused (unknown_command), next 7");
  EXPECT_EQ(m.event_count(LinkEventKind::command), 4u);
  EXPECT_EQ(m.event_count(LinkEventKind::counter_jump), 0u);  // the ACKs' rolling counter advanced by one
}

TEST(TlmCommands, AGroundStationsCommandsAreAnsweredOnTheSimulatedBus) {
  // The firmware on the simulated bus; the ground station sends start_alignment at 2 s (on the
  // ground: the alignment restarts and ends at 12 s) and again at 13 s (launched at 12.5 s: refused).
  telemetry::testing::ManualClock clock;
  test::LauncherSampleSource source;
  RecordingCanBus bus(clock);
  source.boost_from_s = 12.5;
  app::FirmwareApp app(test::launcher_config(), {clock, source, nullptr, nullptr, nullptr, &bus});
  app.report_built_in_test(modes::all_tests_passed());
  ASSERT_TRUE(app.init().ok);
  std::string log;
  for (int k = 1; k <= 1400; ++k) {
    clock.now = k * 10000;
    for (const auto& [cycle, seq] : {std::pair{200, "0"}, std::pair{1300, "1"}}) {
      if (k != cycle) continue;
      hal::CanFrame f = command_from_tlm({"--command", "start_alignment", seq});
      bus.inject(f);
      log += format_candump_line(clock.now, "can0", f) + "\n";  // candump sees the ground's frames too
    }
    app.run_cycle({clock.now, 0});
    if (k == 1199) {
      EXPECT_EQ(app.output().autonomous.mode, app::ChannelMode::align);
    }
    for (const hal::CanFrame& f : bus.take_sent()) log += format_candump_line(f.time_us, "can0", f) + "\n";
  }
  EXPECT_EQ(app.output().autonomous.mode, app::ChannelMode::gyro);
  const TlmRun r = tlm({"--once", "-"}, false, log);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("2.000000 HINS_COMMAND: start_alignment seq 0 argument 0x00000000\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2.000000 HINS_COMMAND_ACK: start_alignment seq 0 accepted, next 1\n"), std::string::npos);
  EXPECT_NE(r.out.find("13.000000 HINS_COMMAND: start_alignment seq 1 argument 0x00000000\n"), std::string::npos);
  EXPECT_NE(r.out.find("13.000000 HINS_COMMAND_ACK: start_alignment seq 1 refused (in_flight), next 2\n"),
            std::string::npos);
  EXPECT_NE(r.out.find("events: crc 0, length 0, counter 0, gap 0, stale tov 0"), std::string::npos);
  EXPECT_NE(r.out.find("HINS_COMMAND_ACK  0x081        2"), std::string::npos);
}

}  // namespace
}  // namespace hins::sim
