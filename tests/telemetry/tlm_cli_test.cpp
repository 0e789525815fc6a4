#include "hins/sim/tlm_cli.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "hins/sim/candump.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/solution_assembler.hpp"
#include "telemetry_stream.hpp"
#include "tlm_run.hpp"
#include "hins/test/scratch_dir.hpp"

namespace hins::sim {
namespace {

using telemetry::Channel;
using telemetry::TelemetryInput;
using telemetry::testing::kRad;
using telemetry::testing::ManualClock;
using testing::tlm;
using testing::TlmRun;

namespace fs = std::filesystem;

using hins::test::scratch_dir;

// The independent reference flight (360 deg/s roll, 400 m/s) as the firmware would report it:
// truth as the selected and corrected solution, the gyro's cycle average as the rates.
struct ReferenceTelemetry {
  CsvTable truth;
  fs::path log;
};

const ReferenceTelemetry& reference_telemetry() {
  static const ReferenceTelemetry ref = [] {
    ReferenceTelemetry r;
    const std::string dir = std::string(HINS_TEST_DATA_DIR) + "/independent-seedlike-120s/";
    r.truth = read_csv(dir + "truth.csv.gz", columns::truth());
    const CsvTable sensors = read_csv(dir + "sensors.csv.gz", columns::sensors(), columns::sensors_optional());
    r.log = scratch_dir("reference.candump");
    ManualClock clock;
    RecordingCanBus bus(clock);
    telemetry::TelemetryScheduler scheduler(bus);
    CandumpWriter writer(r.log);
    std::size_t s = 0;
    for (std::size_t k = 0; k < r.truth.rows.size(); ++k) {
      const auto& row = r.truth.rows[k];
      TelemetryInput in = telemetry::testing::sample_input(static_cast<std::uint32_t>(k));
      in.tov_us = std::llround(row[0] * 1e6);
      in.uptime_us = in.tov_us;
      while (s + 1 < sensors.rows.size() && sensors.rows[s][0] < row[0] - 1e-9) ++s;
      for (Channel c : {Channel::selected, Channel::corrected}) {
        telemetry::ChannelTelemetry& ch = in.channel(c);
        ch.lat_rad = row[1] * kRad, ch.lon_rad = row[2] * kRad, ch.h_m = row[3];
        ch.v_ned_mps = {row[4], row[5], row[6]};
        ch.euler_rad = {row[7] * kRad, row[8] * kRad, row[9] * kRad};
        ch.omega_ib_b_radps = {sensors.rows[s][1], sensors.rows[s][2], sensors.rows[s][3]};
      }
      clock.now = in.tov_us + 500;  // sent half a millisecond after the time of validity
      scheduler.send_due(in);
      for (const hal::CanFrame& f : bus.take_sent()) writer.write(f);
    }
    writer.close();
    return r;
  }();
  return ref;
}

double angle_difference_deg(double a, double b) { return std::remainder(a - b, 360.0); }

TEST(TlmCli, AReferenceFlightsLogDecodesBackWithinResolution) {
  const ReferenceTelemetry& ref = reference_telemetry();
  const fs::path csv = scratch_dir("reference.csv");
  const TlmRun r = tlm({ref.log.string(), "--csv", csv.string(), "--once"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(r.out.rfind("hins-tlm  ", 0), 0u) << "event lines before the status:\n" << r.out.substr(0, 400);
  EXPECT_NE(r.out.find("events: crc 0, length 0, counter 0, gap 0, stale tov 0"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\x1b["), std::string::npos);

  const CsvTable got = read_csv(csv, solution_csv_columns(), {}, true);
  ASSERT_EQ(got.rows.size(), ref.truth.rows.size());
  const double half = 0.5 * (1 + 1e-9);
  double worst_pos_m = 0, worst_att_deg = 0;
  for (std::size_t k = 0; k < got.rows.size(); ++k) {
    const auto& g = got.rows[k];
    const auto& t = ref.truth.rows[k];
    ASSERT_NEAR(g[0], t[0], 1e-6) << "row " << k;
    EXPECT_LE(std::abs(g[1] - t[1]), half * 5e-8) << "lat, row " << k;
    EXPECT_LE(std::abs(g[2] - t[2]), half * 5e-8) << "lon, row " << k;
    EXPECT_LE(std::abs(g[3] - t[3]), half * 0.01) << "h, row " << k;
    for (int i = 4; i < 7; ++i) EXPECT_LE(std::abs(g[i] - t[i]), half * 0.05) << "v, row " << k;
    for (int i = 7; i < 10; ++i) EXPECT_LE(std::abs(angle_difference_deg(g[i], t[i])), half * 0.01) << "att, row " << k;
    for (int i = 13; i < 17; ++i) EXPECT_EQ(g[i], 1.0) << "validity, row " << k;
    EXPECT_EQ(got.text_column[k], "corrected");
    worst_pos_m = std::max(worst_pos_m, std::abs(g[1] - t[1]) * kRad * 6378137.0);
    worst_att_deg = std::max(worst_att_deg, std::abs(angle_difference_deg(g[7], t[7])));
  }
  EXPECT_LT(worst_pos_m, 0.003);
  EXPECT_GT(worst_att_deg, 0.0);  // the roll did go through the quantisation
  // p at 360 deg/s after the spin-up, from the gyro rows.
  EXPECT_NEAR(got.rows.back()[10], 360.0, 0.5);
}

TEST(TlmCli, AnEditedLogReportsLostFramesAndBadChecksums) {
  const ReferenceTelemetry& ref = reference_telemetry();
  std::ifstream in(ref.log);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GT(lines.size(), 6000u);
  // The line's last data digit sits in the checksum byte.
  lines[5000].back() = lines[5000].back() == '0' ? '1' : '0';
  lines.erase(lines.begin() + 1000, lines.begin() + 1003);
  const fs::path edited = scratch_dir("edited.candump");
  std::ofstream out(edited);
  for (const auto& l : lines) out << l << '\n';
  out.close();
  const TlmRun r = tlm({edited.string()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("checksum mismatch, frame ignored"), std::string::npos) << r.out.substr(0, 2000);
  EXPECT_NE(r.out.find("frames lost, modulo 16)"), std::string::npos) << r.out.substr(0, 2000);
  // Three frames removed, and the frame after the corrupted one finds its counter one ahead.
  EXPECT_NE(r.out.find("events: crc 1, length 0, counter 4,"), std::string::npos) << r.out;
}

TEST(TlmCli, TheLiveInterfaceFailsWithOneClearLineWhenItCannotBeOpened) {
  const TlmRun r = tlm({"-i", "hinsnocan0", "--once"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.err.rfind("hins-tlm: cannot open CAN interface 'hinsnocan0': ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(TlmCli, BadInputAndBadUsageAreOneLineAndAnExitStatus) {
  const TlmRun bad_line = tlm({"-"}, false, "(0.000000) can0 100#00\nnot a candump line\n");
  EXPECT_EQ(bad_line.rc, 2);  // bad input: 2, as for hins-sim (issue 23: it was 1)
  EXPECT_EQ(bad_line.err.rfind("hins-tlm: <stdin>:2: 'not a candump line': ", 0), 0u) << bad_line.err;
  EXPECT_EQ(tlm({"/nonexistent/run.candump"}).rc, 2);
  EXPECT_EQ(tlm({}).rc, 2);
  EXPECT_EQ(tlm({"--bogus", "x"}).rc, 2);
  EXPECT_EQ(tlm({"a.candump", "-i", "can0"}).rc, 2);
  EXPECT_EQ(tlm({"-i", "can0", "--duration", "-1"}).rc, 2);
}

TEST(TlmCli, ATerminalGetsOneRefreshingScreenAndAPipePlainText) {
  std::string log;
  for (const hal::CanFrame& f : telemetry::testing::telemetry_stream(20)) log += format_candump_line(f.time_us, "can0", f) + "\n";
  const TlmRun screen = tlm({"-"}, true, log);
  ASSERT_EQ(screen.rc, 0) << screen.err;
  EXPECT_EQ(screen.out.rfind("\x1b[H\x1b[2J", 0), 0u);
  EXPECT_NE(screen.out.find("HINS_NAV          0x100       20   100.0"), std::string::npos) << screen.out;
  const TlmRun plain = tlm({"-", "--once"}, true, log);
  EXPECT_EQ(plain.out.find("\x1b["), std::string::npos);
  EXPECT_NE(plain.out.find("MODE flight  roll correction locked  IN FLIGHT | autonomous abins"), std::string::npos)
      << plain.out;
  EXPECT_NE(plain.out.find("BEAT uptime 1 s  firmware 1.4.27  config 0xB2C3D4  calib 0xC0FFEE"), std::string::npos)
      << plain.out;
}

TEST(TlmCli, ItPrintsTheDbcAndTheFrameTable) {
  const TlmRun dbc = tlm({"--print-dbc"});
  EXPECT_EQ(dbc.rc, 0);
  EXPECT_NE(dbc.out.find("BO_ 256 HINS_NAV: 8 HINS"), std::string::npos);
  const TlmRun table = tlm({"--print-frame-table"});
  EXPECT_NE(table.out.find("| 0x100 | HINS_NAV | tx | 10 ms @0 |"), std::string::npos) << table.out;
}

}  // namespace
}  // namespace hins::sim
