#pragma once
// A register-level fake of the STM32H743 peripherals the port drives: memory-backed registers
// with the hardware's reactions where a driver waits for them (ready flags, the switch
// status, the USART's TXE and receive data, the H7 SPI's FIFO flags and end of transfer
// against a chip that answers what the test scripts), and a log of every write.
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <vector>

#include "hins/m7/stm32h743/registers.hpp"

namespace hins::m7::stm32h743::test {

struct Write {
  std::uintptr_t addr;
  std::uint32_t value;
  int width;  // 8 or 32
};

class FakeRegisters {
 public:
  std::uint32_t read(std::uintptr_t a) const {
    using namespace base;
    if (a == kUsart3 + usart::kRdr || a == kUsart2 + usart::kRdr) return pop_rx();
    if (a == kUsart3 + usart::kIsr || a == kUsart2 + usart::kIsr)
      return regs_[a] | usart::kIsrTxe | usart::kIsrTc | (rx_.empty() ? 0 : usart::kIsrRxne);
    if (a == kSpi1 + spi::kSr) return spi_status();
    if (a == kTim2 + tim::kCcr1) {
      regs_[kTim2 + tim::kSr] &= ~tim::kSrCc1if;
      return regs_[a];
    }
    if (a == kTim2 + tim::kCnt && cnt_hook) return cnt_hook();
    return regs_[a];
  }
  std::uint8_t read8(std::uintptr_t a) const {
    if (a == base::kSpi1 + spi::kRxdr) {
      const std::uint8_t b = spi_rx_.front();
      spi_rx_.pop_front();
      return b;
    }
    return static_cast<std::uint8_t>(read(a));
  }
  void write(std::uintptr_t a, std::uint32_t v) const {
    using namespace base;
    log_.push_back({a, v, 32});
    regs_[a] = v;
    if (!hardware_reacts) return;
    if (a == kRcc + rcc::kCr) {  // oscillators and the PLL lock at once
      if (v & rcc::kCrHseOn) regs_[a] |= rcc::kCrHseRdy;
      if (v & rcc::kCrPll1On) regs_[a] |= rcc::kCrPll1Rdy;
    } else if (a == kRcc + rcc::kCfgr) {  // the switch status follows the switch
      regs_[a] = (v & ~(rcc::kCfgrSwMask << rcc::kCfgrSwsShift)) | ((v & rcc::kCfgrSwMask) << rcc::kCfgrSwsShift);
    } else if (a == kPwr + pwr::kD3cr) {
      regs_[a] |= pwr::kD3crVosRdy;
    } else if (a == kPwr + pwr::kCr3) {
      regs_[kPwr + pwr::kCsr1] |= pwr::kCsr1ActVosRdy;
    } else if (a == kSpi1 + spi::kCr2) {
      spi_tsize_ = v & 0xFFFFu;
      spi_done_ = 0;
    } else if (a == kSpi1 + spi::kIfcr) {
      spi_eot_ = false;
    } else if (a == kFdcan1 + fdcan::kTxbar) {
      txbar_.push_back(v);
    }
  }
  void write8(std::uintptr_t a, std::uint8_t v) const {
    log_.push_back({a, v, 8});
    if (a == base::kSpi1 + spi::kTxdr) {
      spi_tx_.push_back(v);
      spi_rx_.push_back(chip_answer ? chip_answer(v) : static_cast<std::uint8_t>(~v));
      if (++spi_done_ == spi_tsize_) spi_eot_ = true;
    }
  }

  // Test side.
  void set(std::uintptr_t a, std::uint32_t v) { regs_[a] = v; }
  std::uint32_t get(std::uintptr_t a) const { return regs_[a]; }
  const std::vector<Write>& log() const { return log_; }
  void push_rx(std::uint8_t b) { rx_.push_back(b); }
  const std::vector<std::uint8_t>& spi_sent() const { return spi_tx_; }
  const std::vector<std::uint32_t>& txbar() const { return txbar_; }
  // Writes of (addr, value) in the log, in order.
  bool wrote(std::uintptr_t a, std::uint32_t v) const {
    for (const auto& w : log_)
      if (w.addr == a && w.value == v) return true;
    return false;
  }
  std::size_t index_of_write(std::uintptr_t a) const {
    for (std::size_t i = 0; i < log_.size(); ++i)
      if (log_[i].addr == a) return i;
    return log_.size();
  }
  bool hardware_reacts = true;  // false: nothing becomes ready (the timeout paths)
  std::function<std::uint8_t(std::uint8_t)> chip_answer;
  std::function<std::uint32_t()> cnt_hook;

 private:
  std::uint32_t pop_rx() const {
    if (rx_.empty()) return 0;
    const std::uint8_t b = rx_.front();
    rx_.pop_front();
    return b;
  }
  std::uint32_t spi_status() const {
    std::uint32_t s = regs_[base::kSpi1 + spi::kSr];
    if (!hardware_reacts) return s;
    s |= spi::kSrTxp;
    if (!spi_rx_.empty()) s |= spi::kSrRxp;
    if (spi_eot_) s |= spi::kSrEot | spi::kSrTxtf;
    return s;
  }
  mutable std::map<std::uintptr_t, std::uint32_t> regs_;
  mutable std::vector<Write> log_;
  mutable std::deque<std::uint8_t> rx_;
  mutable std::deque<std::uint8_t> spi_rx_;
  mutable std::vector<std::uint8_t> spi_tx_;
  mutable std::vector<std::uint32_t> txbar_;
  mutable std::uint32_t spi_tsize_ = 0, spi_done_ = 0;
  mutable bool spi_eot_ = false;
};

}  // namespace hins::m7::stm32h743::test
