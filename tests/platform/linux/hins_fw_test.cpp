// hins-fw as a process: the board file's validation (exit 2, one line naming the key), missing
// devices (exit 1, one line each), --check, SIGTERM after the current cycle with the recorder
// flushed, the watchdog kicked per good cycle (a fake device file, a notify socket), the
// calibration health, and a recorded run replayed by `hins-sim replay` byte for byte.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hins/sim/csv.hpp"
#include "hins/test/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Proc {
  pid_t pid = -1;
  fs::path out, err;
};

Proc spawn(const std::vector<std::string>& args, const fs::path& dir, const std::map<std::string, std::string>& env = {}) {
  Proc p;
  p.out = dir / "stdout";
  p.err = dir / "stderr";
  p.pid = fork();
  if (p.pid == 0) {
    if (!freopen(p.out.c_str(), "w", stdout) || !freopen(p.err.c_str(), "w", stderr)) _exit(127);
    if (chdir(dir.c_str()) != 0) _exit(127);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return p;
}

// Exit status, or -1 if it did not end within timeout (then killed).
int wait_for(const Proc& p, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    const pid_t r = waitpid(p.pid, &status, WNOHANG);
    if (r == p.pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(p.pid, SIGKILL);
  waitpid(p.pid, &status, 0);
  return -1;
}

struct FwRun {
  int rc;
  std::string out, err;
};

FwRun run_fw(const std::vector<std::string>& args, const fs::path& dir, const std::map<std::string, std::string>& env = {},
           std::chrono::seconds timeout = std::chrono::seconds(120)) {
  std::vector<std::string> a{HINS_FW};
  a.insert(a.end(), args.begin(), args.end());
  const Proc p = spawn(a, dir, env);
  const int rc = wait_for(p, timeout);
  return {rc, slurp(p.out), slurp(p.err)};
}

// A board file for the simulated board: the reference file with the test's recorder and
// watchdog, a firmware scenario with a short alignment (the chips' start-up takes 1.8 s).
fs::path sim_board(const fs::path& dir, const std::string& watchdog = "kind = \"none\"", double segment_s = 1,
                   const std::string& extra_board = "") {
  std::string fw = slurp(fs::path(HINS_BOARDS_DIR) / "reference-firmware.toml");
  fw = std::regex_replace(fw, std::regex("\\[firmware\\.alignment\\]\nduration_s = 10\\.0"),
                          "[firmware.alignment]\nduration_s = 3.2");
  std::ofstream(dir / "fw.toml") << fw;
  std::string b = slurp(fs::path(HINS_BOARDS_DIR) / "reference.toml");
  b = std::regex_replace(b, std::regex("scenario = \"reference-firmware.toml\""), "scenario = \"fw.toml\"");
  b = std::regex_replace(b, std::regex("dir = \"/var/lib/hins/flights\""), "dir = \"rec\"");
  b = std::regex_replace(b, std::regex("segment_s = 600"), "segment_s = " + std::to_string(segment_s));
  if (watchdog.find("device =") != std::string::npos)
    b = std::regex_replace(b, std::regex("device = \"/dev/watchdog\"\n"), "");
  b = std::regex_replace(b, std::regex("kind = \"systemd\"[^\n]*"), watchdog);
  b = std::regex_replace(b, std::regex("calibration_required = false[^\n]*"), "calibration_required = false\n" + extra_board);
  std::ofstream(dir / "board.toml") << b;
  return dir / "board.toml";
}

fs::path write(const fs::path& f, const std::string& text) {
  std::ofstream(f) << text;
  return f;
}

// ---- the board file ----

TEST(HinsFw, ABadBoardFileIsOneLineNamingTheKeyExitTwo) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_bad");
  const std::string good = slurp(sim_board(dir));
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"cs6 = \"/dev/spidev0.6\"", "cs6 = \"/dev/spidev0.6\"\ncs7 = \"/dev/spidev0.7\"", "unknown key 'spi.cs7'"},
      {"cs3 = \"/dev/spidev0.3\"", "", "'spi.cs3' is missing"},
      {"line4 = 27", "line4 = 5000", "irq.line4"},
      {"accel_variant = \"ADXL355\"", "accel_variant = \"ADXL356\"", "board.accel_variant"},
      {"baud = 115200", "baud = \"fast\"", "gnss.baud"},
      {"arm_length_m = 0.4", "arm_length_m = 0.5", "'board.arm_length_m' = 0.5: must be the firmware scenario's arm"},
      {"priority = 80", "priority = 100", "realtime.priority"},
  };
  for (const Case& c : cases) {
    const std::size_t at = good.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    std::string bad = good;
    bad.replace(at, c.from.size(), c.to);
    write(dir / "bad.toml", bad);
    const FwRun r = run_fw({"--board", "bad.toml", "--check"}, dir);
    EXPECT_EQ(r.rc, 2) << c.expect << "\n" << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << "wanted '" << c.expect << "' in: " << r.err;
    EXPECT_NE(r.err.find("bad.toml"), std::string::npos) << r.err;
  }
  // The firmware scenario is checked as strictly, and a survey error has no place on a board.
  const std::string fw = slurp(dir / "fw.toml");
  write(dir / "fw.toml", fw + "\n[firmware.alignment.extra]\nx = 1\n");
  FwRun r = run_fw({"--board", "board.toml", "--check"}, dir);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("fw.toml"), std::string::npos) << r.err;
  std::string surveyed = fw;
  surveyed.replace(surveyed.find("duration_s = 3.2"), 16, "duration_s = 3.2\nsurvey_pos_std_m = 5.0");
  write(dir / "fw.toml", surveyed);
  r = run_fw({"--board", "board.toml", "--check"}, dir);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("'firmware.alignment.survey_pos_std_m': must be 0 on a board"), std::string::npos) << r.err;
  write(dir / "fw.toml", fw);
  const FwRun none = run_fw({"--board", "no-such-board.toml"}, dir);
  EXPECT_EQ(none.rc, 2);
  EXPECT_EQ(lines(none.err).size(), 1u) << none.err;
  const FwRun bored = run_fw({"--bored", "x"}, dir);
  EXPECT_EQ(bored.rc, 2);
  EXPECT_EQ(lines(bored.err).size(), 1u) << bored.err;
  EXPECT_EQ(run_fw({"--board", "board.toml", "--cycles", "-3"}, dir).rc, 2);
  const FwRun help = run_fw({"--help"}, dir);  // the same command-line library as hins-sim: --help exits 0
  EXPECT_EQ(help.rc, 0);
  EXPECT_NE(help.out.find("--board"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--simulated-board"), std::string::npos) << help.out;
}

TEST(HinsFw, CheckOnABoardFileNamingAbsentDevicesIsOneLinePerDeviceExitOne) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_missing");
  // The reference board file itself: this machine has none of its devices.
  fs::copy_file(fs::path(HINS_BOARDS_DIR) / "reference.toml", dir / "reference.toml");
  fs::copy_file(fs::path(HINS_BOARDS_DIR) / "reference-firmware.toml", dir / "reference-firmware.toml");
  const FwRun r = run_fw({"--board", "reference.toml", "--check"}, dir);
  EXPECT_EQ(r.rc, 1) << r.err;
  const std::vector<std::string> l = lines(r.err);
  ASSERT_EQ(l.size(), 7u + 7u + 3u) << r.err;  // 7 chip selects, 7 data-ready lines, PPS, UART, CAN
  for (const std::string& x : l) EXPECT_EQ(x.rfind("hins-fw: missing device: ", 0), 0u) << x;
  for (int cs = 0; cs < 7; ++cs) EXPECT_NE(r.err.find("spi.cs" + std::to_string(cs) + " "), std::string::npos) << cs;
  for (int i = 0; i < 7; ++i) EXPECT_NE(r.err.find("irq.line" + std::to_string(i) + ":"), std::string::npos) << i;
  EXPECT_NE(r.err.find("gnss.pps_line: gpiochip0 line 4"), std::string::npos);
  EXPECT_NE(r.err.find("gnss.serial: /dev/ttyAMA0"), std::string::npos);
  EXPECT_NE(r.err.find("can.interface: can0"), std::string::npos);
}

TEST(HinsFw, CheckOnTheSimulatedBoardProbesAndReportsTheBuiltInTest) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_check_sim");
  sim_board(dir);
  const FwRun r = run_fw({"--board", "board.toml", "--check", "--simulated-board"}, dir);
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("built-in test (identity only): every chip passed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("calibration: nominal"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("check: ok"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "rec")) << "--check records nothing";
}

// ---- shutdown, recorder, replay ----

TEST(HinsFw, SigtermEndsAfterTheCurrentCycleWithTheRecorderFlushed) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_sigterm");
  sim_board(dir, "kind = \"none\"", 600);
  const Proc p = spawn({HINS_FW, "--board", "board.toml", "--simulated-board"}, dir);
  // Until it flies and has recorded a few seconds.
  for (int i = 0; i < 2000 && slurp(p.out).find("flying") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  ASSERT_EQ(kill(p.pid, SIGTERM), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = wait_for(p, std::chrono::seconds(20));
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string out = slurp(p.out);
  ASSERT_EQ(rc, 0) << out << slurp(p.err);
  std::cout << "SIGTERM to exit: " << stop_s << " s\n";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("stopped after (\\d+) cycles, the last at t = ([0-9.]+) s.*recorded (\\d+) cycles \\(dropped (\\d+)")))
      << out;
  const unsigned long cycles = std::stoul(m[1]), recorded = std::stoul(m[3]), dropped = std::stoul(m[4]);
  const double last_tick_s = std::stod(m[2]);
  EXPECT_NE(out.find("heap allocations in the loop 0\n"), std::string::npos) << out;
  EXPECT_GT(cycles, 200u);
  EXPECT_EQ(recorded + dropped, cycles);  // every cycle that ran reached the recorder or was counted
  // Sealed, flushed, readable: the last cycle's sample is in the file.
  const fs::path seg = dir / "rec" / "run-000001" / "seg-0001";
  ASSERT_TRUE(fs::is_directory(seg)) << "the segment was not sealed";
  EXPECT_FALSE(fs::exists(dir / "rec" / "run-000001" / "seg-0001.open"));
  const auto s = hins::sim::read_csv(seg / "sensors.csv", hins::sim::columns::sensors(), hins::sim::columns::sensors_optional());
  const auto nav = hins::sim::read_csv(seg / "nav_autonomous.csv", hins::sim::columns::nav(), {}, 2);
  ASSERT_FALSE(s.rows.empty());
  EXPECT_EQ(nav.rows.size(), s.rows.size());
  // The last cycle's sample is on disk: the device path's interval ends a cycle before its tick.
  if (dropped == 0) {
    EXPECT_NEAR(s.rows.back()[0], last_tick_s - 0.01, 1e-6);
  }
  for (std::size_t i = 1; i < s.rows.size(); ++i)
    ASSERT_NEAR(s.rows[i][0] - s.rows[i - 1][0], 0.01 * (1 + dropped), 0.01 * static_cast<double>(dropped) + 1e-6)
        << "a gap in the recording at row " << i;
}

TEST(HinsFw, SigintEndsItCleanlyToo) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_sigint");
  sim_board(dir);
  const Proc p = spawn({HINS_FW, "--board", "board.toml", "--simulated-board"}, dir);
  for (int i = 0; i < 2000 && slurp(p.out).find("flying") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(p.pid, SIGINT), 0);
  ASSERT_EQ(wait_for(p, std::chrono::seconds(20)), 0) << slurp(p.err);
  EXPECT_NE(slurp(p.out).find("stopped after"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir / "rec" / "run-000001" / "seg-0001"));
}

TEST(HinsFw, ARecordedRunReplaysByteForByteInHinsSim) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_replay");
  sim_board(dir, "kind = \"none\"", 1);  // a segment per second: the run rotates
  const FwRun r = run_fw({"--board", "board.toml", "--simulated-board", "--cycles", "420"}, dir);
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  const fs::path run = dir / "rec" / "run-000001";
  EXPECT_TRUE(fs::is_directory(run / "seg-0004")) << "420 cycles in 1 s segments";
  const FwRun j = run_fw({"join", run.string(), (dir / "flight").string()}, dir);
  ASSERT_EQ(j.rc, 0) << j.err;
  const fs::path f = dir / "flight";
  const std::string nav = slurp(f / "nav_autonomous.csv");
  EXPECT_NE(nav.find(",gyro,"), std::string::npos) << "the run should navigate after its 3.2 s alignment";
  // The simulated receiver's fixes came through the UBX byte path and were recorded as decoded.
  const auto fixes = hins::sim::read_csv(f / "gnss.csv", hins::sim::columns::gnss(), hins::sim::columns::gnss_optional());
  EXPECT_GE(fixes.rows.size(), 3u);

  const Proc p = spawn({HINS_SIM, "replay", "--sensors", (f / "sensors.csv").string(), "--gnss", (f / "gnss.csv").string(),
                        "--alt", (f / "alt.csv").string(), "--config", (dir / "fw.toml").string(), "--out",
                        (dir / "replayed").string()},
                       dir);
  ASSERT_EQ(wait_for(p, std::chrono::seconds(120)), 0) << slurp(p.out) << slurp(p.err);
  for (const char* n : {"nav_corrected.csv", "nav_autonomous.csv", "nav_selected.csv"}) {
    const std::string a = slurp(f / n), b = slurp(dir / "replayed" / n);
    EXPECT_FALSE(a.empty()) << n;
    EXPECT_TRUE(a == b) << n << " differs between the board's recording and its replay";
  }
}

TEST(HinsFw, WithoutRealTimeRightsItWarnsAndFliesOnTheNormalScheduler) {
  if (geteuid() != 0 || !fs::exists("/usr/bin/setpriv") || !fs::exists("/usr/bin/prlimit"))
    GTEST_SKIP() << "needs root to drop its capabilities (setpriv) and prlimit";
  const fs::path dir = hins::test::fresh_scratch_dir("fw_no_rt");
  sim_board(dir);
  // No capabilities and no lockable memory: what a service without LimitRTPRIO/LimitMEMLOCK gets.
  const Proc p = spawn({"/usr/bin/prlimit", "--memlock=0:0", "--rtprio=0:0", "/usr/bin/setpriv", "--bounding-set=-all",
                        "--inh-caps=-all", HINS_FW, "--board", "board.toml", "--simulated-board", "--cycles", "30"},
                       dir);
  ASSERT_EQ(wait_for(p, std::chrono::seconds(60)), 0) << slurp(p.err);
  const std::string err = slurp(p.err), out = slurp(p.out);
  EXPECT_NE(err.find("warning: mlockall refused"), std::string::npos) << err;
  EXPECT_NE(err.find("SCHED_FIFO 80 refused"), std::string::npos) << err;
  EXPECT_NE(out.find("flying: 100 Hz, normal scheduler"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped after 30 cycles"), std::string::npos) << out;
}

// ---- watchdog through hins-fw ----

TEST(HinsFw, KicksTheWatchdogDeviceOncePerGoodCycleAndDisarmsItOnStop) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_wd");
  write(dir / "fake-watchdog", "");
  sim_board(dir, "kind = \"device\"\ndevice = \"fake-watchdog\"");
  const FwRun r = run_fw({"--board", "board.toml", "--simulated-board", "--cycles", "150"}, dir);
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("watchdog kicks (\\d+) \\(withheld (\\d+)\\)"))) << r.out;
  const unsigned long kicks = std::stoul(m[1]), withheld = std::stoul(m[2]);
  EXPECT_EQ(kicks + withheld, 150u);
  EXPECT_GT(kicks, 0u);
  const std::string wd = slurp(dir / "fake-watchdog");
  EXPECT_EQ(wd, std::string(kicks, 'k') + "V");
}

TEST(HinsFw, TalksToSystemdOverTheNotifySocket) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_sd");
  const fs::path sock = fs::path("/tmp") / ("hins-fw-notify-" + std::to_string(getpid()));
  fs::remove(sock);
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", sock.c_str());
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  sim_board(dir, "kind = \"systemd\"");
  // systemd reads as the messages come (a datagram socket queues only a few).
  std::vector<std::string> got;
  std::atomic<bool> done{false};
  std::thread reader([&] {
    char b[256];
    while (!done) {
      const ssize_t n = recv(fd, b, sizeof b, 0);
      if (n > 0) got.emplace_back(b, static_cast<std::size_t>(n));
      else std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    for (ssize_t n; (n = recv(fd, b, sizeof b, 0)) > 0;) got.emplace_back(b, static_cast<std::size_t>(n));
  });
  const FwRun r = run_fw({"--board", "board.toml", "--simulated-board", "--cycles", "100"}, dir,
                       {{"NOTIFY_SOCKET", sock.string()}, {"WATCHDOG_USEC", "2000000"}});
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  done = true;
  reader.join();
  close(fd);
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  fs::remove(sock);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("watchdog kicks (\\d+)"))) << r.out;
  const unsigned long kicks = std::stoul(m[1]);
  ASSERT_GE(got.size(), 3u);
  EXPECT_EQ(got[0].rfind("STATUS=", 0), 0u);
  EXPECT_EQ(got[1], "READY=1");
  EXPECT_EQ(got.back(), "STOPPING=1");
  EXPECT_EQ(static_cast<unsigned long>(std::count(got.begin(), got.end(), std::string("WATCHDOG=1"))), kicks);
  // Without systemd's environment the board file's watchdog cannot be honoured: refuse.
  const FwRun bare = run_fw({"--board", "board.toml", "--simulated-board", "--cycles", "10"}, dir);
  EXPECT_EQ(bare.rc, 1);
  EXPECT_NE(bare.err.find("WatchdogSec="), std::string::npos) << bare.err;
}

// ---- honest health ----

TEST(HinsFw, ACalibrationFileFailingItsChecksumFliesNominalAndSaysSo) {
  const fs::path dir = hins::test::fresh_scratch_dir("fw_calib");
  write(dir / "calibration.toml", "[calibration]\nchecksum = \"crc32:00000000\"\nformat = 1\n");
  sim_board(dir, "kind = \"none\"", 1, "calibration = \"calibration.toml\"");
  const FwRun r = run_fw({"--board", "board.toml", "--check", "--simulated-board"}, dir);
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("calibration rejected, flying the nominal values"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("calibration: nominal (a file was given and rejected: nominal values fly)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("calibration checksum 00000000"), std::string::npos) << r.out;
  // The configuration checksum is the files' CRC-32: a changed board file changes it.
  std::smatch m1, m2;
  ASSERT_TRUE(std::regex_search(r.out, m1, std::regex("config checksum ([0-9a-f]{8})")));
  std::ofstream(dir / "board.toml", std::ios::app) << "# edited\n";
  const FwRun r2 = run_fw({"--board", "board.toml", "--check", "--simulated-board"}, dir);
  ASSERT_TRUE(std::regex_search(r2.out, m2, std::regex("config checksum ([0-9a-f]{8})")));
  EXPECT_NE(m1[1].str(), m2[1].str());
}

}  // namespace
