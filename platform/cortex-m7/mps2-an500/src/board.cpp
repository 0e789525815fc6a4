#include "hins/m7/mps2_an500.hpp"

#include "hins/m7/cortex_m7.hpp"

namespace hins::m7::mps2 {
namespace {

namespace uart {
inline constexpr std::uintptr_t kData = 0x00, kState = 0x04, kCtrl = 0x08, kBauddiv = 0x10;
inline constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1;
inline constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1;
}  // namespace uart
namespace timer {
inline constexpr std::uintptr_t kCtrl = 0x00, kValue = 0x04, kReload = 0x08;
inline constexpr std::uint32_t kEnable = 1u << 0;
}  // namespace timer
namespace wdog {
inline constexpr std::uintptr_t kLoad = 0x00, kValue = 0x04, kControl = 0x08, kIntClr = 0x0C, kLock = 0xC00;
inline constexpr std::uint32_t kIntEn = 1u << 0, kResEn = 1u << 1, kUnlock = 0x1ACCE551u;
}  // namespace wdog

CmsdkUart g_log_uart(addr::kUart0);
CmsdkUart g_tlm_uart(addr::kUart1);
Timer0Clock g_clock;
SysTickTick g_tick;
CmsdkWatchdog g_watchdog;

volatile std::uint32_t& r(std::uintptr_t base, std::uintptr_t off) { return reg32(base + off); }

}  // namespace

CmsdkUart& log_uart() { return g_log_uart; }
CmsdkUart& telemetry_uart() { return g_tlm_uart; }
Timer0Clock& clock() { return g_clock; }
SysTickTick& tick() { return g_tick; }
CmsdkWatchdog& watchdog() { return g_watchdog; }

// --- UART ---
void CmsdkUart::init(std::uint32_t baud) {
  (void)set_baud(baud);
  r(base_, uart::kCtrl) = uart::kTxEnable | uart::kRxEnable;
}
hal::Status CmsdkUart::set_baud(std::uint32_t baud) {
  if (baud == 0 || kSysclkHz / baud < 16) return hal::Status::invalid_arg;  // BAUDDIV >= 16
  r(base_, uart::kBauddiv) = kSysclkHz / baud;
  return hal::Status::ok;
}
hal::Status CmsdkUart::read(std::uint8_t* buf, std::size_t cap, std::size_t& n) {
  n = 0;
  while (n < cap && (r(base_, uart::kState) & uart::kRxFull)) buf[n++] = static_cast<std::uint8_t>(r(base_, uart::kData));
  return hal::Status::ok;
}
hal::Status CmsdkUart::write(const std::uint8_t* buf, std::size_t len) {
  for (std::size_t i = 0; i < len; ++i) put(static_cast<char>(buf[i]));
  return hal::Status::ok;
}
void CmsdkUart::put(char c) {
  while (r(base_, uart::kState) & uart::kTxFull) {
  }
  r(base_, uart::kData) = static_cast<std::uint8_t>(c);
}
void CmsdkUart::print(const char* text) {
  while (*text) put(*text++);
}
void CmsdkUart::print_hex(std::uint32_t v) {
  static constexpr char kHex[] = "0123456789abcdef";
  put('0');
  put('x');
  for (int s = 28; s >= 0; s -= 4) put(kHex[(v >> s) & 0xF]);
}
void CmsdkUart::print_dec(std::uint64_t v) {
  char b[21];
  int n = 0;
  do {
    b[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) put(b[--n]);
}

// --- clock ---
void Timer0Clock::start() {
  r(addr::kTimer0, timer::kCtrl) = 0;
  r(addr::kTimer0, timer::kReload) = 0xFFFFFFFFu;
  r(addr::kTimer0, timer::kValue) = 0xFFFFFFFFu;
  r(addr::kTimer0, timer::kCtrl) = timer::kEnable;
  last_ = 0;
  high_ = 0;
  epoch_ = 0;
}
std::uint64_t Timer0Clock::count() const {
  const std::uint32_t up = 0xFFFFFFFFu - r(addr::kTimer0, timer::kValue);  // counts up from 0
  if (up < last_) high_ += 1ull << 32;
  last_ = up;
  return high_ + up;
}
hal::TimeUs Timer0Clock::now_us() const {
  return static_cast<hal::TimeUs>((count() - epoch_) / (kSysclkHz / 1'000'000));
}

// --- watchdog ---
hal::Status CmsdkWatchdog::start(std::uint32_t timeout_ms) {
  r(addr::kWatchdog, wdog::kLock) = wdog::kUnlock;
  r(addr::kWatchdog, wdog::kLoad) = (kSysclkHz / 1000) * timeout_ms;
  r(addr::kWatchdog, wdog::kControl) = wdog::kIntEn | wdog::kResEn;
  r(addr::kWatchdog, wdog::kLock) = 0;
  return hal::Status::ok;
}
void CmsdkWatchdog::kick() {
  r(addr::kWatchdog, wdog::kLock) = wdog::kUnlock;
  r(addr::kWatchdog, wdog::kIntClr) = 1;  // clears the interrupt and reloads the counter
  r(addr::kWatchdog, wdog::kLock) = 0;
}
bool CmsdkWatchdog::running() const { return (r(addr::kWatchdog, wdog::kControl) & wdog::kIntEn) != 0; }

// --- SLCAN ---
hal::Status SlcanCanBus::send(const hal::CanFrame& f) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  if (f.dlc > 8) return hal::Status::invalid_arg;
  std::uint8_t line[1 + 8 + 1 + 16 + 1];
  std::size_t n = 0;
  line[n++] = f.extended ? 'T' : 't';
  const int digits = f.extended ? 8 : 3;
  for (int d = digits - 1; d >= 0; --d) line[n++] = kHex[(f.id >> (4 * d)) & 0xF];
  line[n++] = static_cast<std::uint8_t>('0' + f.dlc);
  for (std::uint8_t i = 0; i < f.dlc; ++i) {
    line[n++] = kHex[f.data[i] >> 4];
    line[n++] = kHex[f.data[i] & 0xF];
  }
  line[n++] = '\r';
  const hal::Status s = port_.write(line, n);
  if (s == hal::Status::ok) ++sent_;
  else ++counters_.tx_dropped;
  return s;
}

void board_init() {
  g_log_uart.init(115200);
  g_tlm_uart.init(115200);
  g_clock.start();
  g_log_uart.print("hins mps2-an500: boot\r\n");
  if (const FaultRecord* f = last_fault()) {
    g_log_uart.print("hins: reset by the watchdog after a fault: exception ");
    g_log_uart.print_dec(f->exception);
    g_log_uart.print(" cfsr ");
    g_log_uart.print_hex(f->cfsr);
    g_log_uart.print(" hfsr ");
    g_log_uart.print_hex(f->hfsr);
    g_log_uart.print(" pc ");
    g_log_uart.print_hex(f->pc);
    g_log_uart.print(" lr ");
    g_log_uart.print_hex(f->lr);
    g_log_uart.print(" bfar ");
    g_log_uart.print_hex(f->bfar);
    g_log_uart.print(" count ");
    g_log_uart.print_dec(f->count);
    g_log_uart.print("\r\n");
  }
}

}  // namespace hins::m7::mps2

// The fault was recorded: report it, then let the watchdog reset the system (started here with
// a short timeout when it was not running; it is never kicked again).
extern "C" [[noreturn]] void hins_board_fault_reset(const hins::m7::FaultRecord& f) {
  using namespace hins::m7::mps2;
  log_uart().print("hins: FAULT exception ");
  log_uart().print_dec(f.exception);
  log_uart().print(" cfsr ");
  log_uart().print_hex(f.cfsr);
  log_uart().print(" pc ");
  log_uart().print_hex(f.pc);
  log_uart().print(": waiting for the watchdog reset\r\n");
  if (!watchdog().running()) (void)watchdog().start(20);
  for (;;) {
  }
}

// The board's interrupt vectors (IRQ 0..31 of the AN500 image): none is enabled.
extern "C" void hins_default_handler();
using Vector = void (*)();
extern const Vector hins_board_vectors[32];
[[gnu::section(".isr_vector_irq"), gnu::used]] const Vector hins_board_vectors[32] = {
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler, hins_default_handler,
    hins_default_handler, hins_default_handler};
