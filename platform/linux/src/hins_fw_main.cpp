// hins-fw: the firmware on an embedded-Linux board (docs/board.md, "Linux board"). The
// composition of this target: the Linux HAL backends (this folder), the reference board's
// drivers and BoardFirmware (firmware/app), the flight recorder, the watchdog and the tick.
//
//   hins-fw --board FILE [--check] [--simulated-board] [--cycles N]
//   hins-fw join RUN_DIR OUT_DIR
//
// Exit status: 0 clean stop (SIGTERM/SIGINT, or --cycles done; --check: everything present and
// the chips answered), 1 a device missing or the chips' probe failed, 2 bad arguments, a bad
// board file or firmware configuration (one line naming the key and what is wrong).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hins/app/board_firmware.hpp"
#include "hins/calib/module_calibration.hpp"
#include "hins/drivers/gnss_receiver_driver.hpp"
#include "hins/platform/board_file.hpp"
#include "hins/platform/cycle_loop.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/platform/flight_recorder.hpp"
#include "hins/platform/gpiod_line.hpp"
#include "hins/platform/linux_clock.hpp"
#include "hins/platform/periodic_tick.hpp"
#include "hins/platform/realtime.hpp"
#include "hins/platform/socketcan.hpp"
#include "hins/platform/spidev.hpp"
#include "hins/platform/termios_serial.hpp"
#include "hins/platform/watchdog.hpp"
#include "hins/sim/allocation_counter.hpp"
#include "hins/sim/analytic_motion.hpp"
#include "hins/sim/calibration_file.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/sim/simulated_board.hpp"
#include "hins/sim/simulated_gnss_receiver.hpp"
#include "hins/sim/truth_generator.hpp"
#include "hins/telemetry/frame_catalog.hpp"

namespace {

using namespace hins;
namespace fs = std::filesystem;
constexpr int kSlots = drivers::reference_board::kSlots;

struct Args {
  std::string board;
  bool check = false;
  bool simulated = false;
  std::uint64_t cycles = 0;
};

int usage(const std::string& why) {
  std::cerr << "hins-fw: " << why << "\n"
            << "usage: hins-fw --board FILE [--check] [--simulated-board] [--cycles N]\n"
            << "       hins-fw join RUN_DIR OUT_DIR\n";
  return 2;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The real devices of the board file, each opened once at start-up.
struct Devices {
  explicit Devices(const platform::LinuxMonotonicClock& clock) : can(clock) {
    for (auto& l : irq) l = std::make_unique<platform::GpiodLine>(clock);
    pps_line = std::make_unique<platform::GpiodLine>(clock);
  }
  std::array<platform::SpidevDevice, kSlots> spi;
  std::array<std::unique_ptr<platform::GpiodLine>, kSlots> irq;
  std::unique_ptr<platform::GpiodLine> pps_line;
  bool has_pps = false;
  platform::TermiosSerial serial;
  bool has_serial = false;
  platform::SocketCanBus can;
  bool has_can = false;
};

// Opens every device; returns one line per device that is missing.
std::vector<std::string> open_devices(const platform::BoardFile& b, Devices& d) {
  std::vector<std::string> missing;
  const platform::SpiSettings spi{b.spi_mode, b.spi_speed_hz, 8};
  for (int cs = 0; cs < kSlots; ++cs) {
    const auto& chip = drivers::reference_board::kChips[static_cast<std::size_t>(cs)];
    const std::string& path = b.spi[static_cast<std::size_t>(chip.chip_select)];
    if (!d.spi[chip.chip_select].open(path, spi))
      missing.push_back("spi.cs" + std::to_string(chip.chip_select) + " (" + chip.name + "): " + path + ": " +
                        d.spi[chip.chip_select].error());
  }
  for (int i = 0; i < kSlots; ++i) {
    const auto& ref = b.irq[static_cast<std::size_t>(i)];
    if (!d.irq[static_cast<std::size_t>(i)]->open(ref.chip, ref.line, false, "hins-fw"))
      missing.push_back("irq.line" + std::to_string(i) + ": " + ref.chip + " line " + std::to_string(ref.line) + ": " +
                        d.irq[static_cast<std::size_t>(i)]->error());
  }
  if (b.pps) {
    d.has_pps = d.pps_line->open(b.pps->chip, b.pps->line, false, "hins-fw pps");
    if (!d.has_pps)
      missing.push_back("gnss.pps_line: " + b.pps->chip + " line " + std::to_string(b.pps->line) + ": " +
                        d.pps_line->error());
  }
  if (!b.gnss_serial.empty()) {
    d.has_serial = d.serial.open(b.gnss_serial, b.gnss_baud);
    if (!d.has_serial) missing.push_back("gnss.serial: " + b.gnss_serial + ": " + d.serial.error());
  }
  if (!b.can_interface.empty()) {
    std::vector<platform::CanFilter> filters;  // the frames the firmware receives: ground commands
    for (const auto& m : telemetry::message_catalog())
      if (m.direction == telemetry::Direction::rx) filters.push_back({m.can_id, 0x7FF, false});
    d.has_can = d.can.open(b.can_interface, filters, b.can_restart_ms);
    if (!d.has_can) missing.push_back("can.interface: " + b.can_interface + ": " + d.can.error());
  }
  return missing;
}

void print_report(const drivers::ReferenceBoardSampleSource::StartReport& r, bool self_tests) {
  for (const auto& c : r.chips) {
    if (c.ok) {
      std::printf("  %-8s %-12s ok%s\n", c.chip, c.part, c.self_tested ? ", self-test passed" : "");
    } else {
      std::printf("  %-8s %-12s FAILED: %s (register 0x%02x read 0x%02x expected 0x%02x, spi %s)\n", c.chip, c.part,
                  c.what, c.reg, c.read, c.expected, hal::to_string(c.spi));
    }
  }
  std::printf("built-in test (%s): %s\n", self_tests ? "identity and self-tests" : "identity only",
              r.ok() ? "every chip passed" : "FAILED");
}

int run(const Args& a) {
  // The firmware's time starts here: every time tag of this run is relative to it.
  const platform::LinuxMonotonicClock clock;

  platform::BoardFile b;
  sim::Scenario s;
  try {
    b = platform::read_board_file(a.board);
    s = sim::load_scenario(b.firmware_scenario.string(), {});
  } catch (const sim::InputError& e) {
    std::cerr << "hins-fw: " << e.what() << "\n";
    return 2;
  }
  if (std::abs(s.devices.arm_m - b.arm_length_m) > 1e-9) {
    std::cerr << "hins-fw: " << b.file.string() << ": key 'board.arm_length_m' = " << b.arm_length_m
              << ": must be the firmware scenario's arm, " << s.devices.arm_m << " m (" << s.file.string() << ")\n";
    return 2;
  }
  // On a board the configured launcher position and heading are the survey itself; a scenario
  // that draws survey errors would also make `hins-sim replay` fly another start than the board.
  if (s.alignment_survey.pos_std_m != 0 || s.alignment_survey.yaw_std_deg != 0) {
    std::cerr << "hins-fw: " << s.file.string() << ": key 'firmware.alignment.survey_"
              << (s.alignment_survey.pos_std_m != 0 ? "pos_std_m" : "yaw_std_deg")
              << "': must be 0 on a board (the configured start is the survey; replay would draw an error)\n";
    return 2;
  }
  app::FirmwareConfig fw = s.firmware;
  fw.require_calibration = b.calibration_required;
  app::LoadedFiles loaded;
  {
    const std::string board_text = slurp(b.file), scenario_text = slurp(s.file);
    loaded.config_checksum = calib::crc32(board_text.data(), board_text.size());
    loaded.config_checksum = calib::crc32(scenario_text.data(), scenario_text.size(), loaded.config_checksum);
  }
  if (b.calibration) {
    try {
      sim::CalibrationExpectations expect;
      expect.nominal_arm_m = b.arm_length_m;
      fw.abins.module_calibration = sim::read_calibration_file(*b.calibration, expect).calibration;
      fw.abins.has_module_calibration = true;
    } catch (const sim::InputError& e) {
      // Flies the nominal values; telemetry says so (HINS_HEALTH calibration_rejected).
      std::cerr << "hins-fw: calibration rejected, flying the nominal values: " << e.what() << "\n";
      loaded.calibration_file_rejected = true;
      fw.abins.has_module_calibration = false;
    }
  }

  // Devices: the board file's, or the simulator's chip models for a host-in-the-loop run.
  Devices dev(clock);
  std::unique_ptr<sim::ConstantMotion> rest;
  std::unique_ptr<sim::SimulatedBoard> sim_board;
  std::unique_ptr<sim::SimulatedGnssReceiver> sim_gnss;
  sim::TruthPoint rest_truth;
  drivers::ReferenceBoardSampleSource::Bus bus;
  if (a.simulated) {
    rest = std::make_unique<sim::ConstantMotion>(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.81));
    sim::SimulatedBoardSpec spec;
    spec.arm_length_m = b.arm_length_m;
    spec.accel_adxl357 = b.accel_variant == drivers::Adxl35xVariant::adxl357;
    sim_board = std::make_unique<sim::SimulatedBoard>(*rest, spec);
    bus = sim_board->bus();
    // The scenario's receiver on the UBX byte path, at the launcher's position.
    if (s.gnss_path.bytes) {
      sim::SimulatedGnssReceiverConfig rc;
      rc.model = s.sensors.gnss;
      rc.claim = sim::accuracy_claim(s.sensors.gnss);
      rc.baud = s.gnss_path.baud;
      sim_gnss = std::make_unique<sim::SimulatedGnssReceiver>(rc, s.seed);
      rest_truth = sim::TruthGenerator(s.trajectory).initial();
    }
    std::printf("hins-fw: simulated board (host_sim chip models at rest)%s, no CAN\n",
                sim_gnss ? " and GNSS receiver" : ", no GNSS");
  } else {
    const std::vector<std::string> missing = open_devices(b, dev);
    for (const auto& m : missing) std::cerr << "hins-fw: missing device: " << m << "\n";
    if (!missing.empty()) return 1;
    for (int i = 0; i < kSlots; ++i) {
      bus.spi[static_cast<std::size_t>(i)] = &dev.spi[static_cast<std::size_t>(i)];
      bus.irq[static_cast<std::size_t>(i)] = dev.irq[static_cast<std::size_t>(i)].get();
    }
    bus.clock = &clock;
  }

  // Clocks the platform checks itself: the monotonic clock's resolution.
  const std::int64_t res_ns = platform::LinuxMonotonicClock::resolution_ns();
  const bool platform_clocks_ok = res_ns > 0 && res_ns <= 1000;

  std::unique_ptr<drivers::GnssReceiverDriver> gnss;
  if (sim_gnss) {
    drivers::GnssDriverConfig gc;
    gc.baud = s.gnss_path.baud;
    gnss = std::make_unique<drivers::GnssReceiverDriver>(sim_gnss->serial(), s.gnss_path.pps ? &sim_gnss->pps() : nullptr, gc);
    if (gnss->start() != hal::Status::ok) {
      std::cerr << "hins-fw: the simulated GNSS receiver did not start\n";
      return 1;
    }
  } else if (dev.has_serial) {
    drivers::GnssDriverConfig gc;
    gc.baud = b.gnss_baud;
    gnss = std::make_unique<drivers::GnssReceiverDriver>(dev.serial, dev.has_pps ? dev.pps_line.get() : nullptr, gc);
    if (gnss->start() != hal::Status::ok) {
      std::cerr << "hins-fw: missing device: gnss.serial: " << b.gnss_serial << ": cannot set " << b.gnss_baud << " baud\n";
      return 1;
    }
  }
  drivers::reference_board::Config board_cfg;
  board_cfg.arm_length_m = b.arm_length_m;
  board_cfg.accel_variant = b.accel_variant;
  auto firmware = std::make_unique<app::BoardFirmware>(fw, bus, board_cfg, clock, gnss.get(), nullptr, nullptr,
                                                       dev.has_can ? &dev.can : nullptr);
  const bool self_tests = !a.check;
  const auto& report = firmware->start_sensors(self_tests, platform_clocks_ok);
  print_report(report, self_tests);
  std::printf("clocks: CLOCK_MONOTONIC resolution %lld ns: %s\n", static_cast<long long>(res_ns),
              platform_clocks_ok ? "ok" : "FAILED (needs <= 1000 ns)");
  app::FirmwareApp& app = firmware->app();
  app.report_loaded_files(loaded);
  const app::ConfigCheck check = app.init();
  if (!check.ok) {
    std::cerr << "hins-fw: firmware configuration: " << check.field << " must be " << check.allowed << "\n";
    return 2;
  }
  std::printf("calibration: %s%s, config checksum %08x, calibration checksum %08x\n",
              abins::to_string(app.rate_switch().calibration_intake().state),
              app.calibration_rejected() ? " (a file was given and rejected: nominal values fly)" : "",
              app.config_checksum(), app.calib_checksum());
  if (!app.calibration_ok())
    std::printf("calibration: FAILED: the board file requires one (board.calibration_required) and none was accepted\n");
  const bool bit_ok = report.ok() && platform_clocks_ok && app.calibration_ok();
  if (!bit_ok) std::printf("built-in test FAILED: the firmware stays in its fault mode (telemetry HINS_MODE)\n");
  if (a.check) {
    std::printf("check: %s\n", bit_ok ? "ok" : "FAILED");
    return bit_ok ? 0 : 1;
  }

  // The recorder's writer thread starts before this thread turns real-time (it keeps the
  // normal scheduler).
  std::unique_ptr<platform::FlightRecorder> recorder;
  if (!b.recorder_dir.empty()) {
    platform::RecorderConfig rc;
    rc.dir = b.recorder_dir;
    rc.segment_cycles = static_cast<std::uint32_t>(std::llround(b.recorder_segment_s * 1e6 / fw.cycle_us));
    rc.max_total_bytes = static_cast<std::uint64_t>(b.recorder_max_total_mb * 1024 * 1024);
    recorder = std::make_unique<platform::FlightRecorder>(rc);
    if (!recorder->start()) {
      std::cerr << "hins-fw: recorder: " << recorder->error() << "\n";
      return 1;
    }
    std::printf("recorder: %s\n", recorder->run_dir().string().c_str());
  }

  std::unique_ptr<platform::DevWatchdog> dev_wd;
  std::unique_ptr<platform::SdNotifyWatchdog> sd_wd;
  std::optional<platform::CycleGate> gate;
  if (b.watchdog == platform::WatchdogKind::device) {
    dev_wd = std::make_unique<platform::DevWatchdog>(b.watchdog_device);
    if (dev_wd->start(b.watchdog_timeout_ms) != hal::Status::ok) {
      std::cerr << "hins-fw: missing device: watchdog.device: " << b.watchdog_device << ": " << std::strerror(errno) << "\n";
      return 1;
    }
    gate.emplace(*dev_wd, b.cycle_budget_us);
  } else if (b.watchdog == platform::WatchdogKind::systemd) {
    sd_wd = std::make_unique<platform::SdNotifyWatchdog>();
    const hal::Status st = sd_wd->start(b.watchdog_timeout_ms);
    if (st != hal::Status::ok) {
      std::cerr << "hins-fw: watchdog: systemd's watchdog is not usable (" << hal::to_string(st)
                << "): NOTIFY_SOCKET and WATCHDOG_USEC >= watchdog.timeout_ms are needed (WatchdogSec= in the unit)\n";
      return 1;
    }
    gate.emplace(*sd_wd, b.cycle_budget_us);
  }

  std::atomic<bool> stop{false};
  platform::install_stop_signals(stop);
  const platform::RealtimeResult rt = platform::enter_realtime(b.realtime_priority);
  if (!rt.warning.empty()) std::fprintf(stderr, "hins-fw: warning: %s\n", rt.warning.c_str());
  if (sd_wd) sd_wd->notify("READY=1");
  std::printf("flying: 100 Hz, %s\n", rt.fifo ? "SCHED_FIFO" : "normal scheduler");
  std::fflush(stdout);

  platform::LinuxPeriodicTick tick(clock, fw.cycle_us);
  // One cycle: the simulated chips catch up (--simulated-board), the firmware runs, the cycle
  // goes to the recorder's ring. Made before the loop: the std::function holds its captures on
  // the heap.
  const std::function<void(const hal::TickResult&)> cycle = [&](const hal::TickResult& t) {
    if (sim_board) {
      const sim::NotCountedScope chips_not_firmware;
      sim_board->advance_to(t.tick_time_us);
      if (sim_gnss) {
        rest_truth.t_s = static_cast<double>(t.tick_time_us) * 1e-6;
        sim_gnss->advance_to(t.tick_time_us, rest_truth);
      }
    }
    app.run_cycle(t);
    if (!recorder) return;
    platform::RecordEntry* e = recorder->claim();
    if (e == nullptr) return;
    const app::NavOutput& out = app.output();
    e->has_sample = out.sample_ok;
    if (out.sample_ok) e->sample = app.sample();
    e->fix_count = static_cast<std::uint8_t>(app.fix_count());
    // A replay runs one cycle per sample and hands a fix to the cycle at its t_rx. On the device
    // path a cycle navigates on the sample of the interval that ended one cycle before its tick,
    // so the fix is recorded as reaching the firmware at that cycle's time of validity: the
    // replay fuses it with the same sample (t_rx is reported, never used in the filter's math).
    for (std::size_t i = 0; i < app.fix_count() && i < e->fixes.size(); ++i) {
      e->fixes[i] = app.fix(i);
      e->fixes[i].t_rx_us = std::max(out.t_us, e->fixes[i].t_us);
    }
    e->alt_count = 0;
    e->nav = out;
    recorder->commit();
  };
  // The loop allocates nothing (the recorder's writer thread is not counted; nor are the
  // simulated chips behind --simulated-board, as in hins-sim).
  sim::AllocationCounter::start();
  const platform::LoopStats ls = platform::run_cycle_loop(tick, clock, gate ? &*gate : nullptr, stop, a.cycles, cycle);
  const std::uint64_t allocations = sim::AllocationCounter::stop();
  if (sd_wd) sd_wd->notify("STOPPING=1");
  if (recorder) recorder->stop();
  if (dev_wd) dev_wd->close();
  std::printf("hins-fw: stopped after %llu cycles, the last at t = %.3f s: missed ticks %llu (worst wake-up %lld us "
              "late, at t = %.2f s), worst cycle %lld us, watchdog kicks %llu (withheld %llu)",
              static_cast<unsigned long long>(ls.cycles), static_cast<double>(ls.last_tick_us) * 1e-6,
              static_cast<unsigned long long>(ls.missed_ticks), static_cast<long long>(tick.stats().max_late_us),
              static_cast<double>(tick.stats().max_late_at_us) * 1e-6,
              static_cast<long long>(ls.max_cycle_us), static_cast<unsigned long long>(ls.kicked),
              static_cast<unsigned long long>(ls.withheld));
  if (recorder) {
    const platform::RecorderStats rs = recorder->stats();
    std::printf(", recorded %llu cycles (dropped %llu, commits %llu, segments %llu) in %s",
                static_cast<unsigned long long>(rs.written), static_cast<unsigned long long>(rs.dropped),
                static_cast<unsigned long long>(rs.commits), static_cast<unsigned long long>(rs.segments),
                recorder->run_dir().string().c_str());
  }
  std::printf(", heap allocations in the loop %llu\n", static_cast<unsigned long long>(allocations));
  return 0;
}

}  // namespace

// hins-fw's command line, with the one command-line library of the host tools (CLI11 through
// hins/sim/command_line.hpp): --help exits 0, a usage problem is one line and exit 2.
Args parse_args(const std::vector<std::string>& args) {
  Args a;
  CLI::App app("The hins firmware on an embedded-Linux board (docs/board.md, \"Linux board\").", "hins-fw");
  app.footer("       hins-fw join RUN_DIR OUT_DIR   (joins a run's recorder segments into one set of logs)");
  app.add_option("--board", a.board, "the board file (TOML): devices, lines, CAN, serial, calibration")->required();
  app.add_flag("--check", a.check, "only validate the board file and probe every device");
  app.add_flag("--simulated-board", a.simulated, "fly against the simulated chips and receiver (host-in-the-loop)");
  app.add_option("--cycles", a.cycles, "stop after N cycles (default: until SIGTERM/SIGINT)")
      ->check(hins::sim::whole_number_validator());
  hins::sim::parse_command_line(app, "hins-fw", args);
  return a;
}

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0] == "join") {
    if (args.size() != 3) return usage("join needs RUN_DIR OUT_DIR");
    try {
      platform::FlightRecorder::join_run(args[1], args[2]);
    } catch (const std::exception& e) {
      std::cerr << "hins-fw: join: " << e.what() << "\n";
      return 1;
    }
    return 0;
  }
  Args a;
  try {
    a = parse_args(args);
  } catch (const hins::sim::HelpRequested& h) {
    std::cout << h.what();
    return 0;
  } catch (const hins::sim::UsageError& e) {
    std::cerr << e.what() << " (hins-fw --help)\n";
    return 2;
  }
  try {
    return run(a);
  } catch (const std::exception& e) {
    std::cerr << "hins-fw: " << e.what() << "\n";
    return 1;
  }
}
