#pragma once
// The mps2-an500 board as qemu-system-arm emulates it (Arm AN500: Cortex-M7 on the MPS2 FPGA
// board; qemu's hw/arm/mps2.c): 4 MiB ZBT SSRAM1 at 0 (code), 4 MiB SSRAM2/3 at 0x20000000
// (data), the CMSDK APB peripherals at 0x40000000 clocked at SYSCLK = 25 MHz. Register
// offsets from the Cortex-M System Design Kit TRM (DDI0479C): UART, timer, watchdog.
#include <cstddef>
#include <cstdint>

#include "hins/hal/can.hpp"
#include "hins/hal/clock.hpp"
#include "hins/hal/serial.hpp"
#include "hins/hal/tick.hpp"
#include "hins/hal/watchdog.hpp"
#include "hins/m7/systick_tick.hpp"

namespace hins::m7::mps2 {

inline constexpr std::uint32_t kSysclkHz = 25'000'000;

namespace addr {
inline constexpr std::uintptr_t kTimer0 = 0x40000000;  // CMSDK APB timer 0 (IRQ 8): the monotonic clock
inline constexpr std::uintptr_t kUart0 = 0x40004000;   // log (qemu: the first -serial)
inline constexpr std::uintptr_t kUart1 = 0x40005000;   // telemetry as SLCAN text (the second -serial)
inline constexpr std::uintptr_t kWatchdog = 0x40008000;  // CMSDK APB watchdog, first expiry NMI, second reset
}  // namespace addr

// CMSDK APB UART: polled transmit, no interrupts.
class CmsdkUart final : public hal::SerialPort {
 public:
  explicit constexpr CmsdkUart(std::uintptr_t base) : base_(base) {}
  void init(std::uint32_t baud);
  hal::Status set_baud(std::uint32_t baud) override;
  hal::Status read(std::uint8_t* buf, std::size_t cap, std::size_t& n) override;
  hal::Status write(const std::uint8_t* buf, std::size_t len) override;
  void put(char c);
  void print(const char* text);
  void print_hex(std::uint32_t v);
  void print_dec(std::uint64_t v);

 private:
  std::uintptr_t base_;
};

// The firmware's monotonic clock: CMSDK timer 0 counting down from 0xFFFFFFFF at 25 MHz,
// extended to 64 bits in software (it must be read at least once per 171 s: every cycle does).
// count() is in timer ticks (40 ns); with qemu -icount shift=0 one instruction is 1 ns of
// virtual time, so instructions = ticks * 40 (resolution 40 instructions).
class Timer0Clock final : public hal::MonotonicClock {
 public:
  void start();
  std::uint64_t count() const;  // ticks since start()
  void set_epoch_now() { epoch_ = count(); }  // now_us() reads 0 here
  hal::TimeUs now_us() const override;

 private:
  mutable std::uint32_t last_ = 0;
  mutable std::uint64_t high_ = 0;
  std::uint64_t epoch_ = 0;
};

// The CMSDK APB watchdog: kick() reloads it; unkicked for one timeout it raises NMI (recorded as
// a fault), for two it resets the system.
class CmsdkWatchdog final : public hal::Watchdog {
 public:
  hal::Status start(std::uint32_t timeout_ms) override;
  void kick() override;
  bool running() const;
};

// Classic CAN frames as SLCAN text on a UART (the Lawicel ASCII protocol that slcand reads):
// "tIIILDD..\r" for 11-bit identifiers, "TIIIIIIIILDD..\r" for 29-bit ones.
class SlcanCanBus final : public hal::CanBus {
 public:
  explicit SlcanCanBus(hal::SerialPort& port) : port_(port) {}
  hal::Status send(const hal::CanFrame& frame) override;
  hal::Status receive(hal::CanFrame&) override { return hal::Status::not_ready; }  // no ground commands on qemu
  hal::CanErrorCounters error_counters() const override { return counters_; }
  std::uint32_t frames_sent() const { return sent_; }

 private:
  hal::SerialPort& port_;
  hal::CanErrorCounters counters_{};
  std::uint32_t sent_ = 0;
};

// The board's objects (statics of board.cpp).
CmsdkUart& log_uart();
CmsdkUart& telemetry_uart();
Timer0Clock& clock();
SysTickTick& tick();  // the 100 Hz tick: SysTick on the 25 MHz processor clock, reload 250000
CmsdkWatchdog& watchdog();

// Clocks, UARTs, the timer; prints the reset cause (the recorded fault, if any) on the log.
void board_init();

}  // namespace hins::m7::mps2
