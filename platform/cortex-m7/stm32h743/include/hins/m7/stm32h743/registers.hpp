#pragma once
// STM32H743 registers, written for exactly the peripherals this port uses (no vendor SDK is
// packaged in Debian): addresses and bits from the reference manual RM0433 (rev 7). Offsets are
// from each peripheral's base.
#include <cstdint>

namespace hins::m7::stm32h743 {

namespace base {
inline constexpr std::uintptr_t kTim2 = 0x40000000;     // APB1L
inline constexpr std::uintptr_t kUsart2 = 0x40004400;   // APB1L: the GNSS receiver
inline constexpr std::uintptr_t kUsart3 = 0x40004800;   // APB1L: the log (ST-LINK virtual COM port)
inline constexpr std::uintptr_t kFdcan1 = 0x4000A000;   // APB1H
inline constexpr std::uintptr_t kSramCan = 0x4000AC00;  // FDCAN message RAM (10 KiB)
inline constexpr std::uintptr_t kSpi1 = 0x40013000;     // APB2: the seven sensor chips
inline constexpr std::uintptr_t kFlash = 0x52002000;    // AHB3: flash interface
inline constexpr std::uintptr_t kExti = 0x58000000;     // APB4
inline constexpr std::uintptr_t kSyscfg = 0x58000400;   // APB4
inline constexpr std::uintptr_t kIwdg1 = 0x58004800;    // APB4
inline constexpr std::uintptr_t kGpioA = 0x58020000;    // AHB4, one port every 0x400
inline constexpr std::uintptr_t kRcc = 0x58024400;      // AHB4
inline constexpr std::uintptr_t kPwr = 0x58024800;      // AHB4
constexpr std::uintptr_t gpio(char port) { return kGpioA + 0x400u * static_cast<std::uintptr_t>(port - 'A'); }
}  // namespace base

namespace rcc {
inline constexpr std::uintptr_t kCr = 0x00, kCfgr = 0x10, kD1cfgr = 0x18, kD2cfgr = 0x1C, kD3cfgr = 0x20,
                                kPllckselr = 0x28, kPllcfgr = 0x2C, kPll1divr = 0x30, kPll1fracr = 0x34,
                                kRsr = 0xD0, kAhb4enr = 0xE0, kApb1lenr = 0xE8, kApb1henr = 0xEC,
                                kApb2enr = 0xF0, kApb4enr = 0xF4;
inline constexpr std::uint32_t kCrHseOn = 1u << 16, kCrHseRdy = 1u << 17, kCrHseByp = 1u << 18,
                               kCrPll1On = 1u << 24, kCrPll1Rdy = 1u << 25;
inline constexpr std::uint32_t kCfgrSwMask = 0x7u, kCfgrSwPll1 = 0x3u, kCfgrSwsShift = 3;
inline constexpr std::uint32_t kRsrRmvf = 1u << 16, kRsrIwdg1Rstf = 1u << 26;
inline constexpr std::uint32_t kApb1lTim2 = 1u << 0, kApb1lUsart2 = 1u << 17, kApb1lUsart3 = 1u << 18;
inline constexpr std::uint32_t kApb1hFdcan = 1u << 8, kApb2Spi1 = 1u << 12, kApb4Syscfg = 1u << 1;
}  // namespace rcc

namespace pwr {
inline constexpr std::uintptr_t kCsr1 = 0x04, kCr3 = 0x0C, kD3cr = 0x18;
inline constexpr std::uint32_t kCsr1ActVosRdy = 1u << 13;
inline constexpr std::uint32_t kCr3Bypass = 1u << 0, kCr3LdoEn = 1u << 1, kCr3ScuEn = 1u << 2;
inline constexpr std::uint32_t kD3crVosShift = 14, kD3crVosMask = 0x3u << 14, kD3crVosRdy = 1u << 13;
inline constexpr std::uint32_t kVos1 = 0x3u;  // VOS1, then ODEN for VOS0
}  // namespace pwr

namespace syscfg {
inline constexpr std::uintptr_t kExticr1 = 0x08;  // EXTICR1..4 at 0x08, 0x0C, 0x10, 0x14
inline constexpr std::uintptr_t kPwrcr = 0x2C;
inline constexpr std::uint32_t kPwrcrOden = 1u << 0;
}  // namespace syscfg

namespace flash {
inline constexpr std::uintptr_t kAcr = 0x00;
inline constexpr std::uint32_t kAcrLatencyMask = 0xFu, kAcrWrHighFreqShift = 4, kAcrWrHighFreqMask = 0x3u << 4;
}

namespace gpio {
inline constexpr std::uintptr_t kModer = 0x00, kOtyper = 0x04, kOspeedr = 0x08, kPupdr = 0x0C, kIdr = 0x10,
                                kOdr = 0x14, kBsrr = 0x18, kAfrl = 0x20, kAfrh = 0x24;
inline constexpr std::uint32_t kModeInput = 0, kModeOutput = 1, kModeAlternate = 2;
}

namespace usart {
inline constexpr std::uintptr_t kCr1 = 0x00, kCr2 = 0x04, kCr3 = 0x08, kBrr = 0x0C, kIsr = 0x1C, kIcr = 0x20,
                                kRdr = 0x24, kTdr = 0x28;
inline constexpr std::uint32_t kCr1Ue = 1u << 0, kCr1Re = 1u << 2, kCr1Te = 1u << 3;
inline constexpr std::uint32_t kIsrOre = 1u << 3, kIsrRxne = 1u << 5, kIsrTc = 1u << 6, kIsrTxe = 1u << 7;
inline constexpr std::uint32_t kIcrOrecf = 1u << 3;
}  // namespace usart

namespace spi {  // the H7's SPI (FIFO, CSTART/EOT), not the F4's
inline constexpr std::uintptr_t kCr1 = 0x00, kCr2 = 0x04, kCfg1 = 0x08, kCfg2 = 0x0C, kSr = 0x14, kIfcr = 0x18,
                                kTxdr = 0x20, kRxdr = 0x30;
inline constexpr std::uint32_t kCr1Spe = 1u << 0, kCr1Cstart = 1u << 9, kCr1Ssi = 1u << 12;
inline constexpr std::uint32_t kCfg1Dsize8 = 7u, kCfg1MbrShift = 28;
inline constexpr std::uint32_t kCfg2Cpha = 1u << 24, kCfg2Cpol = 1u << 25, kCfg2Ssm = 1u << 26, kCfg2Master = 1u << 22,
                               kCfg2Afcntr = 1u << 31;
inline constexpr std::uint32_t kSrRxp = 1u << 0, kSrTxp = 1u << 1, kSrEot = 1u << 3, kSrTxtf = 1u << 4,
                               kSrOvr = 1u << 6, kSrModf = 1u << 9;
inline constexpr std::uint32_t kIfcrAll = 0xFF8u;  // EOTC..SUSPC
}  // namespace spi

namespace tim {
inline constexpr std::uintptr_t kCr1 = 0x00, kDier = 0x0C, kSr = 0x10, kEgr = 0x14, kCcmr1 = 0x18, kCcer = 0x20,
                                kCnt = 0x24, kPsc = 0x28, kArr = 0x2C, kCcr1 = 0x34;
inline constexpr std::uint32_t kCr1Cen = 1u << 0, kDierCc1ie = 1u << 1, kSrCc1if = 1u << 1, kEgrUg = 1u << 0,
                               kCcmr1Cc1sTi1 = 1u << 0, kCcerCc1e = 1u << 0;
}  // namespace tim

namespace exti {  // lines 0..15 are the GPIO pins of the same number (port from SYSCFG_EXTICR)
inline constexpr std::uintptr_t kRtsr1 = 0x00, kFtsr1 = 0x04, kCpuimr1 = 0x80, kCpupr1 = 0x88;
}

namespace iwdg {
inline constexpr std::uintptr_t kKr = 0x00, kPr = 0x04, kRlr = 0x08, kSr = 0x0C;
inline constexpr std::uint32_t kKeyStart = 0xCCCC, kKeyReload = 0xAAAA, kKeyUnlock = 0x5555;
inline constexpr std::uint32_t kLsiHz = 32000;
}  // namespace iwdg

namespace fdcan {
inline constexpr std::uintptr_t kCccr = 0x18, kNbtp = 0x1C, kEcr = 0x40, kPsr = 0x44, kGfc = 0x80, kRxf0c = 0xA0,
                                kRxf0s = 0xA4, kRxf0a = 0xA8, kRxesc = 0xBC, kTxbc = 0xC0, kTxfqs = 0xC4,
                                kTxesc = 0xC8, kTxbar = 0xD0;
inline constexpr std::uint32_t kRxf0sFillMask = 0x7Fu, kRxf0sGetShift = 8, kRxf0sLost = 1u << 25;
inline constexpr std::uint32_t kCccrInit = 1u << 0, kCccrCce = 1u << 1;
inline constexpr std::uint32_t kPsrBo = 1u << 7, kPsrEp = 1u << 5;
inline constexpr std::uint32_t kTxfqsFull = 1u << 21, kTxfqsPutShift = 16;
}  // namespace fdcan

}  // namespace hins::m7::stm32h743
