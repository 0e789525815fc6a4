#pragma once
// The STM32H743 drivers of the NUCLEO-H743ZI2 port, header-only templates over a register bus
// so that the host tests (tests/target/stm32h743) run each of them against a register-level
// fake; the image instantiates them with Mmio (volatile accesses). Every wait is bounded and
// reports hal::Status::timeout. NOT YET RUN ON HARDWARE (docs/cortex-m7.md).
#include <array>
#include <cstddef>
#include <cstdint>

#include "hins/hal/can.hpp"
#include "hins/hal/clock.hpp"
#include "hins/hal/gpio.hpp"
#include "hins/hal/serial.hpp"
#include "hins/hal/spi.hpp"
#include "hins/hal/watchdog.hpp"
#include "hins/m7/stm32h743/registers.hpp"

namespace hins::m7::stm32h743 {

// The hardware: volatile 32- and 8-bit accesses at absolute addresses.
struct Mmio {
  std::uint32_t read(std::uintptr_t a) const { return *reinterpret_cast<volatile std::uint32_t*>(a); }
  void write(std::uintptr_t a, std::uint32_t v) const { *reinterpret_cast<volatile std::uint32_t*>(a) = v; }
  std::uint8_t read8(std::uintptr_t a) const { return *reinterpret_cast<volatile std::uint8_t*>(a); }
  void write8(std::uintptr_t a, std::uint8_t v) const { *reinterpret_cast<volatile std::uint8_t*>(a) = v; }
};

inline constexpr std::uint32_t kSpinLimit = 1'000'000;  // polls before a wait gives up

template <class Bus>
bool wait_bits(const Bus& bus, std::uintptr_t addr, std::uint32_t mask, std::uint32_t value) {
  for (std::uint32_t i = 0; i < kSpinLimit; ++i)
    if ((bus.read(addr) & mask) == value) return true;
  return false;
}
template <class Bus>
void modify(const Bus& bus, std::uintptr_t addr, std::uint32_t clear, std::uint32_t set) {
  bus.write(addr, (bus.read(addr) & ~clear) | set);
}

// --- clock tree: 480 MHz from the 8 MHz HSE bypass (the ST-LINK's MCO on the NUCLEO-H743ZI2) ---
// PLL1: /M 1 -> 8 MHz (input range 8-16 MHz), x N 120 -> VCO 960 MHz (wide range), /P 2 ->
// 480 MHz SYSCLK, /Q 8 -> 120 MHz (SPI1's kernel clock), /R 2. AHB /2 = 240 MHz, APB1..4 /2 =
// 120 MHz (USART2/3 kernel clock, TIM2 at 2 x 120 = 240 MHz). 480 MHz needs VOS0 (VOS1 then
// SYSCFG ODEN), the LDO supply and 4 flash wait states with WRHIGHFREQ 2 (RM0433 table 17).
struct ClockPlan {
  std::uint32_t sysclk_hz = 480'000'000, hclk_hz = 240'000'000, pclk_hz = 120'000'000;
  std::uint32_t tim2_hz = 240'000'000, spi1_kernel_hz = 120'000'000;
  std::uint32_t divm = 1, divn = 120, divp = 2, divq = 8, divr = 2;
  std::uint32_t flash_latency = 4, wrhighfreq = 2;
};

template <class Bus>
hal::Status configure_clocks(const Bus& bus, const ClockPlan& p = {}) {
  using namespace base;
  // Supply: LDO on, not bypassed; wait for the supply's voltage-scaling ready.
  modify(bus, kPwr + pwr::kCr3, pwr::kCr3Bypass | pwr::kCr3ScuEn, pwr::kCr3LdoEn);
  if (!wait_bits(bus, kPwr + pwr::kCsr1, pwr::kCsr1ActVosRdy, pwr::kCsr1ActVosRdy)) return hal::Status::timeout;
  // VOS1, then overdrive (ODEN) for VOS0.
  modify(bus, kPwr + pwr::kD3cr, pwr::kD3crVosMask, pwr::kVos1 << pwr::kD3crVosShift);
  if (!wait_bits(bus, kPwr + pwr::kD3cr, pwr::kD3crVosRdy, pwr::kD3crVosRdy)) return hal::Status::timeout;
  modify(bus, kRcc + rcc::kApb4enr, 0, rcc::kApb4Syscfg);
  modify(bus, kSyscfg + syscfg::kPwrcr, 0, syscfg::kPwrcrOden);
  if (!wait_bits(bus, kPwr + pwr::kD3cr, pwr::kD3crVosRdy, pwr::kD3crVosRdy)) return hal::Status::timeout;
  // HSE in bypass (an external 8 MHz clock, no crystal).
  modify(bus, kRcc + rcc::kCr, 0, rcc::kCrHseByp | rcc::kCrHseOn);
  if (!wait_bits(bus, kRcc + rcc::kCr, rcc::kCrHseRdy, rcc::kCrHseRdy)) return hal::Status::timeout;
  // PLL1 from HSE.
  bus.write(kRcc + rcc::kPllckselr, (p.divm << 4) | 0x2u /* PLLSRC = HSE */);
  bus.write(kRcc + rcc::kPllcfgr, (0x3u << 2) /* PLL1RGE 8-16 MHz */ | (1u << 16) | (1u << 17) | (1u << 18));
  bus.write(kRcc + rcc::kPll1divr, (p.divn - 1) | ((p.divp - 1) << 9) | ((p.divq - 1) << 16) | ((p.divr - 1) << 24));
  modify(bus, kRcc + rcc::kCr, 0, rcc::kCrPll1On);
  if (!wait_bits(bus, kRcc + rcc::kCr, rcc::kCrPll1Rdy, rcc::kCrPll1Rdy)) return hal::Status::timeout;
  // Flash wait states before the faster clock.
  bus.write(kFlash + flash::kAcr, p.flash_latency | (p.wrhighfreq << flash::kAcrWrHighFreqShift));
  if ((bus.read(kFlash + flash::kAcr) & flash::kAcrLatencyMask) != p.flash_latency) return hal::Status::io_error;
  // Bus prescalers: D1CPRE /1, HPRE /2, D1PPRE /2; D2PPRE1, D2PPRE2 /2; D3PPRE /2.
  bus.write(kRcc + rcc::kD1cfgr, (0x8u << 0) | (0x4u << 4));
  bus.write(kRcc + rcc::kD2cfgr, (0x4u << 4) | (0x4u << 8));
  bus.write(kRcc + rcc::kD3cfgr, 0x4u << 4);
  // Switch SYSCLK to PLL1 and wait for the switch status.
  modify(bus, kRcc + rcc::kCfgr, rcc::kCfgrSwMask, rcc::kCfgrSwPll1);
  if (!wait_bits(bus, kRcc + rcc::kCfgr, rcc::kCfgrSwMask << rcc::kCfgrSwsShift, rcc::kCfgrSwPll1 << rcc::kCfgrSwsShift))
    return hal::Status::timeout;
  return hal::Status::ok;
}

// --- GPIO ---
template <class Bus>
void gpio_mode(const Bus& bus, char port, int pin, std::uint32_t mode, std::uint32_t af = 0) {
  const std::uintptr_t b = base::gpio(port);
  modify(bus, base::kRcc + rcc::kAhb4enr, 0, 1u << (port - 'A'));
  modify(bus, b + gpio::kModer, 0x3u << (2 * pin), mode << (2 * pin));
  modify(bus, b + gpio::kOspeedr, 0x3u << (2 * pin), 0x2u << (2 * pin));  // high speed
  if (mode == gpio::kModeAlternate) {
    const std::uintptr_t afr = b + (pin < 8 ? gpio::kAfrl : gpio::kAfrh);
    const int s = 4 * (pin % 8);
    modify(bus, afr, 0xFu << s, af << s);
  }
}
template <class Bus>
void gpio_set(const Bus& bus, char port, int pin, bool high) {
  bus.write(base::gpio(port) + gpio::kBsrr, high ? (1u << pin) : (1u << (pin + 16)));
}

// --- USART (8N1, polled): USART3 = the log on the ST-LINK virtual COM port, USART2 = GNSS ---
template <class Bus>
class Usart final : public hal::SerialPort {
 public:
  Usart(const Bus& bus, std::uintptr_t base, std::uint32_t kernel_hz) : bus_(bus), base_(base), kernel_hz_(kernel_hz) {}
  hal::Status set_baud(std::uint32_t baud) override {
    if (baud == 0 || kernel_hz_ / baud < 16) return hal::Status::invalid_arg;
    bus_.write(base_ + usart::kCr1, 0);
    bus_.write(base_ + usart::kBrr, (kernel_hz_ + baud / 2) / baud);  // oversampling by 16
    bus_.write(base_ + usart::kCr1, usart::kCr1Ue | usart::kCr1Re | usart::kCr1Te);
    return hal::Status::ok;
  }
  hal::Status read(std::uint8_t* buf, std::size_t cap, std::size_t& n) override {
    n = 0;
    hal::Status s = hal::Status::ok;
    if (bus_.read(base_ + usart::kIsr) & usart::kIsrOre) {
      bus_.write(base_ + usart::kIcr, usart::kIcrOrecf);
      s = hal::Status::overflow;
    }
    while (n < cap && (bus_.read(base_ + usart::kIsr) & usart::kIsrRxne))
      buf[n++] = static_cast<std::uint8_t>(bus_.read(base_ + usart::kRdr));
    return s;
  }
  hal::Status write(const std::uint8_t* buf, std::size_t len) override {
    for (std::size_t i = 0; i < len; ++i) {
      if (!wait_bits(bus_, base_ + usart::kIsr, usart::kIsrTxe, usart::kIsrTxe)) return hal::Status::timeout;
      bus_.write(base_ + usart::kTdr, buf[i]);
    }
    return hal::Status::ok;
  }

 private:
  const Bus& bus_;
  std::uintptr_t base_;
  std::uint32_t kernel_hz_;
};

// --- SPI1 master, mode 3 (the ICM-42688-P and the ADXL355/357 both accept CPOL = CPHA = 1), 8-bit
// frames, software chip selects: one hal::SpiDevice per chip select line ---
template <class Bus>
class SpiMaster {
 public:
  SpiMaster(const Bus& bus, std::uintptr_t base) : bus_(bus), base_(base) {}
  // mbr: baud divider 2^(mbr+1) of the kernel clock (120 MHz / 16 = 7.5 MHz: mbr 3).
  void init(std::uint32_t mbr) {
    bus_.write(base_ + spi::kCr1, spi::kCr1Ssi);
    bus_.write(base_ + spi::kCfg1, (mbr << spi::kCfg1MbrShift) | spi::kCfg1Dsize8);
    bus_.write(base_ + spi::kCfg2, spi::kCfg2Master | spi::kCfg2Ssm | spi::kCfg2Cpol | spi::kCfg2Cpha | spi::kCfg2Afcntr);
  }
  hal::Status transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) {
    if (len == 0 || len > 0xFFFF) return hal::Status::invalid_arg;
    bus_.write(base_ + spi::kCr2, static_cast<std::uint32_t>(len));  // TSIZE
    bus_.write(base_ + spi::kCr1, spi::kCr1Ssi | spi::kCr1Spe);
    bus_.write(base_ + spi::kCr1, spi::kCr1Ssi | spi::kCr1Spe | spi::kCr1Cstart);
    hal::Status s = hal::Status::ok;
    for (std::size_t i = 0; i < len && s == hal::Status::ok; ++i) {
      if (!wait_bits(bus_, base_ + spi::kSr, spi::kSrTxp, spi::kSrTxp)) s = hal::Status::timeout;
      else bus_.write8(base_ + spi::kTxdr, tx != nullptr ? tx[i] : 0);  // a byte access: one frame
      if (s == hal::Status::ok && !wait_bits(bus_, base_ + spi::kSr, spi::kSrRxp, spi::kSrRxp)) s = hal::Status::timeout;
      else if (s == hal::Status::ok) {
        const std::uint8_t b = bus_.read8(base_ + spi::kRxdr);
        if (rx != nullptr) rx[i] = b;
      }
    }
    if (s == hal::Status::ok && !wait_bits(bus_, base_ + spi::kSr, spi::kSrEot, spi::kSrEot)) s = hal::Status::timeout;
    if (s == hal::Status::ok && (bus_.read(base_ + spi::kSr) & (spi::kSrOvr | spi::kSrModf))) s = hal::Status::io_error;
    bus_.write(base_ + spi::kIfcr, spi::kIfcrAll);
    bus_.write(base_ + spi::kCr1, spi::kCr1Ssi);  // SPE off between transfers
    return s;
  }

 private:
  const Bus& bus_;
  std::uintptr_t base_;
};

template <class Bus>
class SpiChip final : public hal::SpiDevice {
 public:
  SpiChip(const Bus& bus, SpiMaster<Bus>& spi, char cs_port, int cs_pin)
      : bus_(bus), spi_(spi), port_(cs_port), pin_(cs_pin) {}
  void init() {
    gpio_set(bus_, port_, pin_, true);  // deselected before it becomes an output
    gpio_mode(bus_, port_, pin_, gpio::kModeOutput);
  }
  hal::Status transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) override {
    gpio_set(bus_, port_, pin_, false);
    const hal::Status s = spi_.transfer(tx, rx, len);
    gpio_set(bus_, port_, pin_, true);
    return s;
  }

 private:
  const Bus& bus_;
  SpiMaster<Bus>& spi_;
  char port_;
  int pin_;
};

// --- TIM2: the free-running 1 MHz time base (240 MHz / 240), 32 bits extended to 64 in
// software, with channel 1 capturing the GNSS PPS edge in hardware ---
template <class Bus>
class Tim2Clock final : public hal::MonotonicClock {
 public:
  Tim2Clock(const Bus& bus, std::uint32_t tim_hz) : bus_(bus), tim_hz_(tim_hz) {}
  void start() {
    using namespace base;
    modify(bus_, kRcc + rcc::kApb1lenr, 0, rcc::kApb1lTim2);
    bus_.write(kTim2 + tim::kCr1, 0);
    bus_.write(kTim2 + tim::kPsc, tim_hz_ / 1'000'000 - 1);
    bus_.write(kTim2 + tim::kArr, 0xFFFFFFFFu);
    bus_.write(kTim2 + tim::kCcmr1, tim::kCcmr1Cc1sTi1);  // CC1 input capture on TI1 (PA0), rising
    bus_.write(kTim2 + tim::kCcer, tim::kCcerCc1e);
    bus_.write(kTim2 + tim::kEgr, tim::kEgrUg);  // load the prescaler
    bus_.write(kTim2 + tim::kCr1, tim::kCr1Cen);
    last_ = 0;
    high_ = 0;
  }
  hal::TimeUs now_us() const override { return extend(bus_.read(base::kTim2 + tim::kCnt)); }
  // The µs time of a counter value read at most one wrap (71 min) ago.
  hal::TimeUs extend(std::uint32_t cnt) const {
    if (cnt < last_) high_ += 1ull << 32;
    last_ = cnt;
    return static_cast<hal::TimeUs>(high_ + cnt);
  }
  // The last PPS edge captured by CH1, if a new one came.
  bool take_pps(hal::TimeUs& t) const {
    if (!(bus_.read(base::kTim2 + tim::kSr) & tim::kSrCc1if)) return false;
    const std::uint32_t ccr = bus_.read(base::kTim2 + tim::kCcr1);  // reading CCR1 clears CC1IF
    const std::uint32_t now = bus_.read(base::kTim2 + tim::kCnt);
    const hal::TimeUs n = extend(now);
    t = n - static_cast<hal::TimeUs>(now - ccr);
    return true;
  }

 private:
  const Bus& bus_;
  std::uint32_t tim_hz_;
  mutable std::uint32_t last_ = 0;
  mutable std::uint64_t high_ = 0;
};

// --- EXTI: a data-ready line's rising edges, stamped with TIM2's count in the interrupt ---
template <class Bus, std::size_t N = 16>
class ExtiEdgeInput final : public hal::GpioInput {
 public:
  ExtiEdgeInput(const Bus& bus, const Tim2Clock<Bus>& clock, char port, int pin)
      : bus_(bus), clock_(clock), port_(port), pin_(pin) {}
  void init() {
    using namespace base;
    gpio_mode(bus_, port_, pin_, gpio::kModeInput);
    modify(bus_, kRcc + rcc::kApb4enr, 0, rcc::kApb4Syscfg);
    const std::uintptr_t cr = kSyscfg + syscfg::kExticr1 + 4u * static_cast<std::uintptr_t>(pin_ / 4);
    const int s = 4 * (pin_ % 4);
    modify(bus_, cr, 0xFu << s, static_cast<std::uint32_t>(port_ - 'A') << s);
    modify(bus_, kExti + exti::kRtsr1, 0, 1u << pin_);
    modify(bus_, kExti + exti::kCpuimr1, 0, 1u << pin_);
  }
  // From the EXTI interrupt: stamp, queue, clear the pending bit. A full queue drops the edge
  // and reports overflow once.
  void on_interrupt() {
    const std::uint32_t cnt = bus_.read(base::kTim2 + tim::kCnt);
    bus_.write(base::kExti + exti::kCpupr1, 1u << pin_);  // write 1 to clear
    if (count_ == N) {
      overflow_ = true;
      return;
    }
    raw_[(head_ + count_) % N] = cnt;
    ++count_;
  }
  bool level() const override { return (bus_.read(base::gpio(port_) + gpio::kIdr) >> pin_) & 1u; }
  hal::Status read_edge(hal::EdgeEvent& out) override {
    if (overflow_) {
      overflow_ = false;
      return hal::Status::overflow;
    }
    if (count_ == 0) return hal::Status::not_ready;
    out = {clock_.extend(raw_[head_]), hal::Edge::rising};
    head_ = (head_ + 1) % N;
    --count_;
    return hal::Status::ok;
  }

 private:
  const Bus& bus_;
  const Tim2Clock<Bus>& clock_;
  char port_;
  int pin_;
  std::array<std::uint32_t, N> raw_{};
  std::size_t head_ = 0, count_ = 0;
  bool overflow_ = false;
};

// --- IWDG1 on the 32 kHz LSI: it cannot be stopped once started ---
template <class Bus>
class Iwdg final : public hal::Watchdog {
 public:
  explicit Iwdg(const Bus& bus) : bus_(bus) {}
  hal::Status start(std::uint32_t timeout_ms) override {
    // Prescaler /4 (PR 0): 8 kHz, 8 counts per ms, reload <= 4095 (511 ms).
    const std::uint32_t reload = timeout_ms * (iwdg::kLsiHz / 4 / 1000);
    if (reload == 0 || reload > 0xFFF) return hal::Status::invalid_arg;
    const std::uintptr_t b = base::kIwdg1;
    bus_.write(b + iwdg::kKr, iwdg::kKeyStart);
    bus_.write(b + iwdg::kKr, iwdg::kKeyUnlock);
    bus_.write(b + iwdg::kPr, 0);
    bus_.write(b + iwdg::kRlr, reload - 1);
    if (!wait_bits(bus_, b + iwdg::kSr, 0x7u, 0)) return hal::Status::timeout;  // PVU, RVU, WVU done
    bus_.write(b + iwdg::kKr, iwdg::kKeyReload);
    return hal::Status::ok;
  }
  void kick() override { bus_.write(base::kIwdg1 + iwdg::kKr, iwdg::kKeyReload); }

 private:
  const Bus& bus_;
};

// --- FDCAN1 as classic CAN, 500 kbit/s from its 8 MHz kernel clock (HSE, the reset default
// FDCANSEL): 1 tq = 125 ns, 16 tq per bit (sync 1 + seg1 13 + seg2 2: sample point 87.5 %).
// Transmit FIFO of 16 elements of 8 data bytes at the start of the message RAM, receive FIFO 0
// of 16 elements after it; every frame that matches no filter goes to FIFO 0 (the ground
// commands). ---
template <class Bus>
class FdcanBus final : public hal::CanBus {
 public:
  static constexpr std::uint32_t kTxElements = 16;
  static constexpr std::uint32_t kElementBytes = 16;  // T0, T1, 8 data bytes (R0, R1, data for reception)
  static constexpr std::uint32_t kRxElements = 16;
  static constexpr std::uint32_t kRxOffset = kTxElements * kElementBytes;  // bytes into the message RAM
  FdcanBus(const Bus& bus, std::uintptr_t base, std::uintptr_t ram) : bus_(bus), base_(base), ram_(ram) {}
  hal::Status init() {
    modify(bus_, base::kRcc + rcc::kApb1henr, 0, rcc::kApb1hFdcan);
    bus_.write(base_ + fdcan::kCccr, fdcan::kCccrInit);
    if (!wait_bits(bus_, base_ + fdcan::kCccr, fdcan::kCccrInit, fdcan::kCccrInit)) return hal::Status::timeout;
    bus_.write(base_ + fdcan::kCccr, fdcan::kCccrInit | fdcan::kCccrCce);
    // NBTP: NSJW 2-1, NBRP 1-1, NTSEG1 13-1, NTSEG2 2-1.
    bus_.write(base_ + fdcan::kNbtp, ((2u - 1) << 25) | ((1u - 1) << 16) | ((13u - 1) << 8) | (2u - 1));
    bus_.write(base_ + fdcan::kTxesc, 0);                        // 8-byte data fields
    bus_.write(base_ + fdcan::kTxbc, (kTxElements << 24) | 0u);  // TFQS 16 in FIFO mode, TBSA 0
    bus_.write(base_ + fdcan::kRxesc, 0);                        // 8-byte data fields
    bus_.write(base_ + fdcan::kRxf0c, (kRxElements << 16) | kRxOffset);  // F0S 16, F0SA
    bus_.write(base_ + fdcan::kGfc, 0);  // non-matching standard and extended frames to FIFO 0
    bus_.write(base_ + fdcan::kCccr, 0);                          // leave init: on the bus
    if (!wait_bits(bus_, base_ + fdcan::kCccr, fdcan::kCccrInit, 0)) return hal::Status::timeout;
    return hal::Status::ok;
  }
  hal::Status send(const hal::CanFrame& f) override {
    if (f.dlc > 8) return hal::Status::invalid_arg;
    if (bus_.read(base_ + fdcan::kPsr) & fdcan::kPsrBo) return hal::Status::bus_off;
    const std::uint32_t q = bus_.read(base_ + fdcan::kTxfqs);
    if (q & fdcan::kTxfqsFull) {
      ++dropped_;
      return hal::Status::busy;
    }
    const std::uint32_t put = (q >> fdcan::kTxfqsPutShift) & 0x1Fu;
    const std::uintptr_t e = ram_ + put * kElementBytes;
    const std::uint32_t id = f.extended ? ((1u << 30) | (f.id & 0x1FFFFFFFu)) : ((f.id & 0x7FFu) << 18);
    bus_.write(e + 0, id);
    bus_.write(e + 4, static_cast<std::uint32_t>(f.dlc) << 16);
    for (int w = 0; w < 2; ++w) {
      std::uint32_t v = 0;
      for (int b = 0; b < 4; ++b) v |= static_cast<std::uint32_t>(f.data[4 * w + b]) << (8 * b);
      bus_.write(e + 8 + 4u * w, v);
    }
    bus_.write(base_ + fdcan::kTxbar, 1u << put);
    return hal::Status::ok;
  }
  hal::Status receive(hal::CanFrame& f) override {
    const std::uint32_t st = bus_.read(base_ + fdcan::kRxf0s);
    if ((st & fdcan::kRxf0sFillMask) == 0) return hal::Status::not_ready;
    const std::uint32_t get = (st >> fdcan::kRxf0sGetShift) & 0x3Fu;
    const std::uintptr_t e = ram_ + kRxOffset + get * kElementBytes;
    const std::uint32_t r0 = bus_.read(e), r1 = bus_.read(e + 4);
    f.extended = (r0 & (1u << 30)) != 0;
    f.id = f.extended ? (r0 & 0x1FFFFFFFu) : ((r0 >> 18) & 0x7FFu);
    f.dlc = static_cast<std::uint8_t>(((r1 >> 16) & 0xFu) > 8 ? 8 : (r1 >> 16) & 0xFu);
    for (int w = 0; w < 2; ++w) {
      const std::uint32_t v = bus_.read(e + 8 + 4u * w);
      for (int b = 0; b < 4; ++b) f.data[4 * w + b] = static_cast<std::uint8_t>(v >> (8 * b));
    }
    bus_.write(base_ + fdcan::kRxf0a, get);  // acknowledge: the element is free again
    if (st & fdcan::kRxf0sLost) return hal::Status::overflow;  // this frame is good, an earlier one was lost
    return hal::Status::ok;
  }
  hal::CanErrorCounters error_counters() const override {
    const std::uint32_t ecr = bus_.read(base_ + fdcan::kEcr), psr = bus_.read(base_ + fdcan::kPsr);
    hal::CanErrorCounters c;
    c.tx_errors = static_cast<std::uint8_t>(ecr & 0xFFu);
    c.rx_errors = static_cast<std::uint8_t>((ecr >> 8) & 0x7Fu);
    c.bus_off = (psr & fdcan::kPsrBo) != 0;
    c.error_passive = (psr & fdcan::kPsrEp) != 0;
    c.tx_dropped = dropped_;
    return c;
  }

 private:
  const Bus& bus_;
  std::uintptr_t base_, ram_;
  std::uint32_t dropped_ = 0;
};

}  // namespace hins::m7::stm32h743
