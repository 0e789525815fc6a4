// hins-fw-mps2-an500-replay: the whole flight firmware (FirmwareApp, every task) on the
// mps2-an500 board under qemu, fed a recorded flight through semihosting, paced by the 100 Hz
// SysTick tick, telemetry out as SLCAN on UART1, the log on UART0, the watchdog kicked after
// every healthy cycle. Command line (semihosting: -semihosting-config enable=on,arg=PROGRAM,
// arg=FLIGHT_FILE,arg=NAV_OUT_FILE[,arg=fault|hang]); `fault` injects a BusFault to test the
// fault record and the watchdog reset, `hang` stops after 100 cycles without kicking the
// watchdog (its NMI is recorded, its second expiry resets).
// Exit status: 0 flight navigated, 2 bad input file, 3 configuration refused, 4 write failed.
#include <cstring>
#include <new>

#include "hins/app/firmware_app.hpp"
#include "hins/m7/cortex_m7.hpp"
#include "hins/m7/mps2_an500.hpp"
#include "hins/m7/recorded_flight_format.hpp"
#include "hins/m7/semihosting.hpp"

namespace {

using namespace hins;
using namespace hins::m7;
namespace sh = hins::m7::semihosting;

// The recorded cycle's inputs behind the firmware's sensor-source seam (seam (b): as the host
// replay injects them).
class RecordSampleSource final : public sensing::CycleSampleSource {
 public:
  void set(const CycleRecord* r) { r_ = r; }
  bool read(std::int64_t cycle_end_us, sensing::CycleSample& out) override {
    if (r_ == nullptr || !r_->has_sample || r_->sample.t_us != cycle_end_us) return false;
    out = r_->sample;
    return true;
  }

 private:
  const CycleRecord* r_ = nullptr;
};

class RecordGnssSource final : public sensing::GnssFixSource {
 public:
  void set(const CycleRecord* r) { r_ = r; next_ = 0; }
  bool poll(std::int64_t, sensing::GnssFix& out) override {
    if (r_ == nullptr || next_ >= r_->fix_count) return false;
    out = r_->fixes[next_++];
    return true;
  }

 private:
  const CycleRecord* r_ = nullptr;
  std::uint32_t next_ = 0;
};

class RecordAltSource final : public sensing::AltSource {
 public:
  void set(const CycleRecord* r) { r_ = r; next_ = 0; }
  bool poll(std::int64_t, sensing::AltSample& out) override {
    if (r_ == nullptr || next_ >= r_->alt_count) return false;
    out = r_->alts[next_++];
    return true;
  }

 private:
  const CycleRecord* r_ = nullptr;
  std::uint32_t next_ = 0;
};

// Timer ticks of each task of the cycle.
class TaskTimer final : public sched::TaskObserver {
 public:
  explicit TaskTimer(const mps2::Timer0Clock& clock) : clock_(clock) {}
  void on_task_begin(std::size_t) override { begin_ = clock_.count(); }
  void on_task_end(std::size_t index) override {
    if (index < ticks_.size()) ticks_[index] = static_cast<std::uint32_t>(clock_.count() - begin_);
  }
  std::uint32_t ticks(std::size_t index) const { return ticks_[index]; }

 private:
  const mps2::Timer0Clock& clock_;
  std::uint64_t begin_ = 0;
  std::array<std::uint32_t, app::FirmwareApp::kTaskCount> ticks_{};
};

void fill(NavChannelRecord& r, const app::ChannelOutput& c) {
  r.mode = static_cast<std::uint32_t>(c.mode);
  r.reserved = 0;
  r.lat_rad = c.state.lat_rad;
  r.lon_rad = c.state.lon_rad;
  r.h_m = c.state.h_m;
  for (int i = 0; i < 3; ++i) {
    r.v_ned_mps[i] = c.state.v_ned_mps[i];
    r.euler_rad[i] = c.euler_rad[i];
  }
}

// Statics: the firmware is created once, in place, after its configuration has been read
// (placement new constructs in this storage; nothing is allocated).
alignas(app::FirmwareApp) unsigned char g_app_storage[sizeof(app::FirmwareApp)];
app::FirmwareConfig g_config;
CycleRecord g_record;
constexpr std::size_t kNavBuffer = 32;
NavRecord g_nav[kNavBuffer];
RecordSampleSource g_samples;
RecordGnssSource g_gnss;
RecordAltSource g_alts;
TaskTimer g_task_timer(mps2::clock());
mps2::SlcanCanBus g_can(mps2::telemetry_uart());

[[noreturn]] void fail(int status, const char* what) {
  mps2::log_uart().print("hins: ");
  mps2::log_uart().print(what);
  mps2::log_uart().print("\r\n");
  sh::exit(status);
}

// Splits "PROGRAM A B C" in place into up to 4 words.
int split(char* line, char* words[4]) {
  int n = 0;
  for (char* p = line; *p != '\0' && n < 4;) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    words[n++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  return n;
}

void inject_fault() {
  // A read from unmapped memory: a precise BusFault, recorded, then the watchdog reset.
  volatile std::uint32_t* bad = reinterpret_cast<volatile std::uint32_t*>(0x30000000u);
  (void)*bad;
}

}  // namespace

int hins_main() {
  mps2::board_init();
  static char cmdline[256];
  char* argv[4] = {nullptr, nullptr, nullptr, nullptr};
  if (!sh::command_line(cmdline, sizeof cmdline) || split(cmdline, argv) < 3)
    fail(2, "usage: PROGRAM FLIGHT_FILE NAV_OUT_FILE [fault]");
  if (last_fault() != nullptr) {
    // The fault test: the reset happened and the record came through it.
    const std::uint32_t exception = last_fault()->exception;
    clear_fault_record();
    // 10: the BusFault that was injected; 12: the watchdog's NMI after the cycles stopped.
    sh::exit(exception == 5 ? 10 : exception == 2 ? 12 : 11);
  }
  const bool hang = argv[3] != nullptr && std::strcmp(argv[3], "hang") == 0;
  if (argv[3] != nullptr && std::strcmp(argv[3], "fault") == 0) {
    (void)mps2::watchdog().start(50);
    inject_fault();
  }

  const int in = sh::open(argv[1], sh::kModeReadBinary);
  if (in < 0) fail(2, "cannot open the flight file");
  FlightHeader h{};
  if (sh::read(in, &h, sizeof h) != sizeof h || std::memcmp(h.magic, kFlightMagic, sizeof h.magic) != 0 ||
      h.version != kFlightVersion)
    fail(2, "not a hins flight file (HINSM7R1)");
  if (h.config_size != sizeof(app::FirmwareConfig) || h.record_size != sizeof(CycleRecord))
    fail(2, "flight file struct sizes differ from this image's");
  if (sh::read(in, &g_config, sizeof g_config) != sizeof g_config) fail(2, "flight file: short config");
  const int out = sh::open(argv[2], sh::kModeWriteBinary);
  if (out < 0) fail(4, "cannot open the nav output file");

  mps2::Timer0Clock& clock = mps2::clock();
  auto* app = new (g_app_storage) app::FirmwareApp(
      g_config, app::FirmwarePorts{clock, g_samples, &g_gnss, &g_alts, &g_task_timer, &g_can});
  app->report_built_in_test(modes::all_tests_passed());
  clock.set_epoch_now();  // the firmware clock reads 0 at init, as the host runner's
  const app::ConfigCheck check = app->init();
  if (!check.ok) {
    mps2::log_uart().print(check.field);
    fail(3, ": configuration refused");
  }
  mps2::log_uart().print("hins: firmware initialised, flying ");
  mps2::log_uart().print_dec(h.cycles);
  mps2::log_uart().print(" cycles\r\n");

  SysTickTick& tick = mps2::tick();
  (void)tick.start(mps2::kSysclkHz, g_config.cycle_us);
  (void)mps2::watchdog().start(50);  // five cycles
  enable_irq();
  std::size_t buffered = 0;
  std::uint32_t worst_ticks = 0;
  for (std::uint64_t k = 0; k < h.cycles; ++k) {
    if (hang && k == 100) {
      mps2::log_uart().print("hins: hanging after 100 cycles\r\n");
      for (;;) {
      }
    }
    if (sh::read(in, &g_record, sizeof g_record) != sizeof g_record) fail(2, "flight file: short record");
    g_samples.set(&g_record);
    g_gnss.set(&g_record);
    g_alts.set(&g_record);
    const hal::TickResult t = tick.wait_next();
    const std::uint64_t t0 = clock.count();
    app->run_cycle(hal::TickResult{g_record.t_us, t.missed});
    const auto ticks = static_cast<std::uint32_t>(clock.count() - t0);
    // Healthy: the cycle ran to its end within its period, on time.
    if (t.missed == 0 && ticks < g_config.cycle_us * (mps2::kSysclkHz / 1'000'000)) mps2::watchdog().kick();
    if (ticks > worst_ticks) worst_ticks = ticks;

    const app::NavOutput& o = app->output();
    NavRecord& n = g_nav[buffered++];
    n.t_us = o.t_us;
    n.sample_ok = o.sample_ok ? 1 : 0;
    n.flight_mode = static_cast<std::uint8_t>(o.flight_mode);
    n.selected_position = static_cast<std::uint8_t>(o.selected_position);
    n.fix_count = static_cast<std::uint8_t>(app->fix_count());
    n.cycle_ticks = ticks;
    n.missed_ticks = t.missed;
    for (std::size_t i = 0; i < app::FirmwareApp::kTaskCount; ++i) n.task_ticks[i] = g_task_timer.ticks(i);
    n.reserved = 0;
    fill(n.corrected, o.corrected);
    fill(n.autonomous, o.autonomous);
    fill(n.selected, o.selected);
    if (buffered == kNavBuffer || k + 1 == h.cycles) {
      const std::size_t bytes = buffered * sizeof(NavRecord);
      if (sh::write(out, g_nav, bytes) != bytes) fail(4, "nav output: write failed");
      buffered = 0;
    }
  }
  sh::close(out);
  sh::close(in);
  mps2::log_uart().print("hins: flight done, worst cycle ");
  mps2::log_uart().print_dec(worst_ticks);
  mps2::log_uart().print(" timer ticks (40 ns), telemetry frames ");
  mps2::log_uart().print_dec(g_can.frames_sent());
  mps2::log_uart().print(", stack high-water ");
  mps2::log_uart().print_dec(stack_high_water_bytes());
  mps2::log_uart().print(" of ");
  mps2::log_uart().print_dec(stack_size_bytes());
  mps2::log_uart().print(" bytes\r\n");
  sh::exit(0);
}
