// The STM32H743 drivers (platform/cortex-m7/stm32h743) against the register-level fake: what
// each writes where, in which order, and what it does when the hardware does not answer.
// These are the only tests the port has: it has not run on hardware.
#include "hins/m7/stm32h743/drivers.hpp"

#include <gtest/gtest.h>

#include "fake_registers.hpp"

namespace hins::m7::stm32h743 {
namespace {

using test::FakeRegisters;

TEST(Stm32h743Clocks, Pll1At480MegahertzWithVos0AndFourWaitStatesBeforeTheSwitch) {
  FakeRegisters r;
  ASSERT_EQ(configure_clocks(r), hal::Status::ok);
  using namespace base;
  // PLL1: HSE, M 1, N 120, P 2, Q 8, R 2: 8 MHz x 120 / 2 = 480 MHz.
  EXPECT_EQ(r.get(kRcc + rcc::kPllckselr), (1u << 4) | 2u);
  EXPECT_EQ(r.get(kRcc + rcc::kPll1divr), 119u | (1u << 9) | (7u << 16) | (1u << 24));
  EXPECT_EQ(r.get(kRcc + rcc::kPllcfgr) & 0xFu, 0x3u << 2);  // input range 8-16 MHz, wide VCO
  EXPECT_TRUE(r.get(kRcc + rcc::kCr) & rcc::kCrHseByp);
  // VOS1 then ODEN (VOS0), LDO supply.
  EXPECT_EQ((r.get(kPwr + pwr::kD3cr) & pwr::kD3crVosMask) >> pwr::kD3crVosShift, 3u);
  EXPECT_TRUE(r.get(kSyscfg + syscfg::kPwrcr) & syscfg::kPwrcrOden);
  EXPECT_EQ(r.get(kPwr + pwr::kCr3) & (pwr::kCr3LdoEn | pwr::kCr3Bypass), pwr::kCr3LdoEn);
  // Flash: 4 wait states, WRHIGHFREQ 2, written before SYSCLK moves to the PLL.
  EXPECT_EQ(r.get(kFlash + flash::kAcr), 4u | (2u << 4));
  EXPECT_LT(r.index_of_write(kFlash + flash::kAcr), r.index_of_write(kRcc + rcc::kCfgr));
  // Supply and voltage scale before the PLL is switched on.
  EXPECT_LT(r.index_of_write(kSyscfg + syscfg::kPwrcr), r.index_of_write(kRcc + rcc::kPll1divr));
  // HPRE /2, D1PPRE /2, D2PPRE1/2 /2, D3PPRE /2; SYSCLK = PLL1.
  EXPECT_EQ(r.get(kRcc + rcc::kD1cfgr), 0x8u | (0x4u << 4));
  EXPECT_EQ(r.get(kRcc + rcc::kD2cfgr), (0x4u << 4) | (0x4u << 8));
  EXPECT_EQ(r.get(kRcc + rcc::kD3cfgr), 0x4u << 4);
  EXPECT_EQ(r.get(kRcc + rcc::kCfgr) & 0x3Fu, 3u | (3u << 3));
  const ClockPlan p;
  EXPECT_EQ(8'000'000u / p.divm * p.divn / p.divp, p.sysclk_hz);
  EXPECT_EQ(8'000'000u / p.divm * p.divn / p.divq, p.spi1_kernel_hz);
}

TEST(Stm32h743Clocks, AnOscillatorThatNeverStartsIsATimeout) {
  FakeRegisters r;
  r.hardware_reacts = false;
  r.set(base::kPwr + pwr::kCsr1, pwr::kCsr1ActVosRdy);
  r.set(base::kPwr + pwr::kD3cr, pwr::kD3crVosRdy);
  EXPECT_EQ(configure_clocks(r), hal::Status::timeout);  // HSERDY never comes
  EXPECT_EQ(r.get(base::kRcc + rcc::kCfgr) & rcc::kCfgrSwMask, 0u);  // never switched
}

TEST(Stm32h743Usart, BaudFromTheKernelClockAndBytesThroughTdrAndRdr) {
  FakeRegisters r;
  Usart<FakeRegisters> u(r, base::kUsart3, 120'000'000);
  ASSERT_EQ(u.set_baud(115200), hal::Status::ok);
  EXPECT_EQ(r.get(base::kUsart3 + usart::kBrr), 1042u);  // 120 MHz / 115200 = 1041.7
  EXPECT_EQ(r.get(base::kUsart3 + usart::kCr1), usart::kCr1Ue | usart::kCr1Re | usart::kCr1Te);
  const std::uint8_t hello[] = {'h', 'i'};
  ASSERT_EQ(u.write(hello, 2), hal::Status::ok);
  EXPECT_TRUE(r.wrote(base::kUsart3 + usart::kTdr, 'h'));
  EXPECT_TRUE(r.wrote(base::kUsart3 + usart::kTdr, 'i'));
  r.push_rx(0xB5);
  r.push_rx(0x62);
  std::uint8_t buf[8];
  std::size_t n = 0;
  ASSERT_EQ(u.read(buf, sizeof buf, n), hal::Status::ok);
  ASSERT_EQ(n, 2u);
  EXPECT_EQ(buf[0], 0xB5);
  EXPECT_EQ(buf[1], 0x62);
  r.set(base::kUsart3 + usart::kIsr, usart::kIsrOre);
  EXPECT_EQ(u.read(buf, sizeof buf, n), hal::Status::overflow);
  EXPECT_TRUE(r.wrote(base::kUsart3 + usart::kIcr, usart::kIcrOrecf));
  EXPECT_EQ(u.set_baud(10'000'000), hal::Status::invalid_arg);  // below 16x oversampling
}

TEST(Stm32h743Spi, ATransferIsFramedByItsChipSelectWithTsizeBytes) {
  FakeRegisters r;
  r.chip_answer = [](std::uint8_t b) { return static_cast<std::uint8_t>(b + 1); };
  SpiMaster<FakeRegisters> spi(r, base::kSpi1);
  spi.init(3);
  EXPECT_EQ(r.get(base::kSpi1 + spi::kCfg1), (3u << 28) | 7u);  // 120 MHz / 16, 8-bit frames
  EXPECT_TRUE(r.get(base::kSpi1 + spi::kCfg2) & spi::kCfg2Master);
  EXPECT_EQ(r.get(base::kSpi1 + spi::kCfg2) & (spi::kCfg2Cpol | spi::kCfg2Cpha), spi::kCfg2Cpol | spi::kCfg2Cpha);
  SpiChip<FakeRegisters> chip(r, spi, 'D', 14);
  chip.init();
  const std::size_t before = r.log().size();
  const std::uint8_t tx[3] = {0x80 | 0x75, 0, 0};
  std::uint8_t rx[3] = {};
  ASSERT_EQ(chip.transfer(tx, rx, 3), hal::Status::ok);
  EXPECT_EQ(r.get(base::kSpi1 + spi::kCr2), 3u);
  EXPECT_EQ(rx[0], 0xF6);
  EXPECT_EQ(rx[1], 0x01);
  ASSERT_EQ(r.spi_sent().size(), 3u);
  // CS (PD14) low before the first byte, high after the last: BSRR reset bit then set bit.
  const auto& log = r.log();
  std::size_t cs_low = 0, cs_high = 0, first = 0, last = 0;
  for (std::size_t i = before; i < log.size(); ++i) {
    if (log[i].addr == base::gpio('D') + gpio::kBsrr && log[i].value == (1u << (14 + 16)) && cs_low == 0) cs_low = i;
    if (log[i].addr == base::gpio('D') + gpio::kBsrr && log[i].value == (1u << 14)) cs_high = i;
    if (log[i].addr == base::kSpi1 + spi::kTxdr) {
      if (first == 0) first = i;
      last = i;
      EXPECT_EQ(log[i].width, 8);  // byte accesses: one frame each
    }
  }
  EXPECT_LT(cs_low, first);
  EXPECT_GT(cs_high, last);
  EXPECT_EQ(r.get(base::kSpi1 + spi::kCr1) & spi::kCr1Spe, 0u);  // off between transfers
}

TEST(Stm32h743Spi, NoEndOfTransferIsATimeoutAndTheChipIsDeselected) {
  FakeRegisters r;
  SpiMaster<FakeRegisters> spi(r, base::kSpi1);
  spi.init(3);
  SpiChip<FakeRegisters> chip(r, spi, 'D', 14);
  chip.init();
  r.hardware_reacts = false;
  std::uint8_t b = 0;
  EXPECT_EQ(chip.transfer(&b, &b, 1), hal::Status::timeout);
  EXPECT_EQ(r.log().back().addr, base::gpio('D') + gpio::kBsrr);
  EXPECT_EQ(r.log().back().value, 1u << 14);
}

TEST(Stm32h743Capture, DataReadyEdgesCarryTheTimerCountAtTheInterrupt) {
  FakeRegisters r;
  Tim2Clock<FakeRegisters> clock(r, 240'000'000);
  clock.start();
  EXPECT_EQ(r.get(base::kTim2 + tim::kPsc), 239u);  // 240 MHz / 240 = 1 MHz
  EXPECT_EQ(r.get(base::kTim2 + tim::kArr), 0xFFFFFFFFu);
  ExtiEdgeInput<FakeRegisters, 4> drdy(r, clock, 'G', 3);
  drdy.init();
  EXPECT_EQ((r.get(base::kSyscfg + syscfg::kExticr1) >> 12) & 0xFu, 6u);  // EXTI3 <- port G
  EXPECT_TRUE(r.get(base::kExti + exti::kRtsr1) & (1u << 3));
  EXPECT_TRUE(r.get(base::kExti + exti::kCpuimr1) & (1u << 3));
  hal::EdgeEvent e{};
  EXPECT_EQ(drdy.read_edge(e), hal::Status::not_ready);
  r.set(base::kTim2 + tim::kCnt, 1000);
  drdy.on_interrupt();
  EXPECT_TRUE(r.wrote(base::kExti + exti::kCpupr1, 1u << 3));
  r.set(base::kTim2 + tim::kCnt, 0xFFFFFF00u);
  drdy.on_interrupt();
  r.set(base::kTim2 + tim::kCnt, 50);  // the counter wrapped
  drdy.on_interrupt();
  ASSERT_EQ(drdy.read_edge(e), hal::Status::ok);
  EXPECT_EQ(e.time_us, 1000);
  ASSERT_EQ(drdy.read_edge(e), hal::Status::ok);
  EXPECT_EQ(e.time_us, 0xFFFFFF00ll);
  ASSERT_EQ(drdy.read_edge(e), hal::Status::ok);
  EXPECT_EQ(e.time_us, (1ll << 32) + 50);
  for (int i = 0; i < 5; ++i) drdy.on_interrupt();  // the queue holds 4
  EXPECT_EQ(drdy.read_edge(e), hal::Status::overflow);
}

TEST(Stm32h743Capture, PpsIsTheHardwareCaptureOfChannelOne) {
  FakeRegisters r;
  Tim2Clock<FakeRegisters> clock(r, 240'000'000);
  clock.start();
  EXPECT_EQ(r.get(base::kTim2 + tim::kCcmr1) & 0x3u, 1u);  // CC1 input on TI1
  hal::TimeUs t = 0;
  EXPECT_FALSE(clock.take_pps(t));
  r.set(base::kTim2 + tim::kCcr1, 5'000'000);
  r.set(base::kTim2 + tim::kSr, tim::kSrCc1if);
  r.set(base::kTim2 + tim::kCnt, 5'000'120);
  ASSERT_TRUE(clock.take_pps(t));
  EXPECT_EQ(t, 5'000'000);
  EXPECT_FALSE(clock.take_pps(t));  // reading CCR1 cleared the flag
}

TEST(Stm32h743Iwdg, FiftyMillisecondsOnTheLsiAndKicksReload) {
  FakeRegisters r;
  Iwdg<FakeRegisters> w(r);
  ASSERT_EQ(w.start(50), hal::Status::ok);
  const auto& log = r.log();
  ASSERT_GE(log.size(), 5u);
  EXPECT_EQ(log[0].value, iwdg::kKeyStart);
  EXPECT_EQ(log[1].value, iwdg::kKeyUnlock);
  EXPECT_EQ(r.get(base::kIwdg1 + iwdg::kPr), 0u);     // /4: 8 kHz
  EXPECT_EQ(r.get(base::kIwdg1 + iwdg::kRlr), 399u);  // 400 counts = 50 ms
  w.kick();
  EXPECT_EQ(log.back().addr, base::kIwdg1 + iwdg::kKr);
  EXPECT_EQ(log.back().value, iwdg::kKeyReload);
  EXPECT_EQ(w.start(600), hal::Status::invalid_arg);  // beyond the 12-bit reload at /4
  FakeRegisters busy;
  busy.set(base::kIwdg1 + iwdg::kSr, 0x1);  // PVU never clears
  Iwdg<FakeRegisters> w2(busy);
  EXPECT_EQ(w2.start(50), hal::Status::timeout);
}

TEST(Stm32h743Fdcan, FiveHundredKilobitsAndFramesIntoTheTxFifoElement) {
  FakeRegisters r;
  FdcanBus<FakeRegisters> can(r, base::kFdcan1, base::kSramCan);
  // INIT reads back as written in the fake; leaving init clears it.
  ASSERT_EQ(can.init(), hal::Status::ok);
  const std::uint32_t nbtp = r.get(base::kFdcan1 + fdcan::kNbtp);
  const std::uint32_t brp = ((nbtp >> 16) & 0x1FF) + 1, seg1 = ((nbtp >> 8) & 0xFF) + 1, seg2 = (nbtp & 0x7F) + 1;
  EXPECT_EQ(8'000'000u / (brp * (1 + seg1 + seg2)), 500'000u);
  EXPECT_EQ(r.get(base::kFdcan1 + fdcan::kTxbc) >> 24, 16u);
  r.set(base::kFdcan1 + fdcan::kTxfqs, 5u << fdcan::kTxfqsPutShift);
  hal::CanFrame f;
  f.id = 0x101;
  f.dlc = 8;
  f.data = {1, 2, 3, 4, 5, 6, 7, 8};
  ASSERT_EQ(can.send(f), hal::Status::ok);
  const std::uintptr_t e = base::kSramCan + 5 * 16;
  EXPECT_EQ(r.get(e), 0x101u << 18);
  EXPECT_EQ(r.get(e + 4), 8u << 16);
  EXPECT_EQ(r.get(e + 8), 0x04030201u);
  EXPECT_EQ(r.get(e + 12), 0x08070605u);
  ASSERT_EQ(r.txbar().size(), 1u);
  EXPECT_EQ(r.txbar()[0], 1u << 5);
  r.set(base::kFdcan1 + fdcan::kTxfqs, fdcan::kTxfqsFull);
  EXPECT_EQ(can.send(f), hal::Status::busy);
  EXPECT_EQ(can.error_counters().tx_dropped, 1u);
  r.set(base::kFdcan1 + fdcan::kPsr, fdcan::kPsrBo);
  EXPECT_EQ(can.send(f), hal::Status::bus_off);
  EXPECT_TRUE(can.error_counters().bus_off);
}

TEST(Stm32h743Fdcan, GroundCommandsComeFromReceiveFifoZero) {
  FakeRegisters r;
  FdcanBus<FakeRegisters> can(r, base::kFdcan1, base::kSramCan);
  ASSERT_EQ(can.init(), hal::Status::ok);
  EXPECT_EQ(r.get(base::kFdcan1 + fdcan::kRxf0c), (16u << 16) | 256u);  // after the 16 transmit elements
  EXPECT_EQ(r.get(base::kFdcan1 + fdcan::kGfc), 0u);                    // everything unfiltered to FIFO 0
  hal::CanFrame f;
  EXPECT_EQ(can.receive(f), hal::Status::not_ready);
  // One standard frame 0x180, 3 bytes, in element 2 of FIFO 0.
  const std::uintptr_t e = base::kSramCan + 256 + 2 * 16;
  r.set(e, 0x180u << 18);
  r.set(e + 4, 3u << 16);
  r.set(e + 8, 0x00CCBBAAu);
  r.set(base::kFdcan1 + fdcan::kRxf0s, 1u | (2u << 8));
  ASSERT_EQ(can.receive(f), hal::Status::ok);
  EXPECT_EQ(f.id, 0x180u);
  EXPECT_FALSE(f.extended);
  EXPECT_EQ(f.dlc, 3);
  EXPECT_EQ(f.data[0], 0xAA);
  EXPECT_EQ(f.data[2], 0xCC);
  EXPECT_TRUE(r.wrote(base::kFdcan1 + fdcan::kRxf0a, 2u));  // acknowledged
  // An extended frame with a message lost before it.
  r.set(e, (1u << 30) | 0x18DA00F1u);
  r.set(base::kFdcan1 + fdcan::kRxf0s, 1u | (2u << 8) | fdcan::kRxf0sLost);
  EXPECT_EQ(can.receive(f), hal::Status::overflow);
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, 0x18DA00F1u);
}

}  // namespace
}  // namespace hins::m7::stm32h743
