// hins-fw-stm32h743: the flight firmware on the NUCLEO-H743ZI2 — the reference board's driver
// chain (drivers/board: the ICM-42688-P and six ADXL355/357 on SPI1, their data-ready lines on
// EXTI stamped by TIM2), the u-blox receiver on USART2 with its PPS on TIM2 CH1, telemetry on
// FDCAN1, the log on USART3 (the ST-LINK virtual COM port), IWDG1 kicked after every healthy
// cycle, the 100 Hz SysTick tick at 480 MHz. NOT YET RUN ON HARDWARE (docs/cortex-m7.md).
//
// Pins (NUCLEO-H743ZI2, Zio and morpho connectors; chosen here, the board file's chip-select
// and data-ready indices in order):
//   USART3 PD8 TX / PD9 RX (AF7)      USART2 PD5 TX / PD6 RX (AF7)   FDCAN1 PD0 RX / PD1 TX (AF9)
//   SPI1 PA5 SCK, PA6 MISO, PB5 MOSI (AF5)   PPS PA0 = TIM2_CH1 (AF1)
//   CS0..6   PD14 PD15 PF12 PF13 PE9 PE11 PF14      DRDY0..6 (EXTI0..6)  PG0 PG1 PG2 PG3 PG4 PG5 PG6
#include <array>
#include <new>

#include "hins/app/board_firmware.hpp"
#include "hins/drivers/gnss_receiver_driver.hpp"
#include "hins/m7/cortex_m7.hpp"
#include "hins/m7/stm32h743/drivers.hpp"
#include "hins/m7/systick_tick.hpp"

namespace {

using namespace hins;
using namespace hins::m7;
using namespace hins::m7::stm32h743;

const Mmio g_mmio;
const ClockPlan g_plan;
Usart<Mmio> g_log(g_mmio, base::kUsart3, g_plan.pclk_hz);
Usart<Mmio> g_gnss_uart(g_mmio, base::kUsart2, g_plan.pclk_hz);
Tim2Clock<Mmio> g_clock(g_mmio, g_plan.tim2_hz);
SpiMaster<Mmio> g_spi(g_mmio, base::kSpi1);
struct Pin {
  char port;
  int pin;
};
constexpr Pin kCs[7] = {{'D', 14}, {'D', 15}, {'F', 12}, {'F', 13}, {'E', 9}, {'E', 11}, {'F', 14}};
SpiChip<Mmio> g_chips[7] = {{g_mmio, g_spi, 'D', 14}, {g_mmio, g_spi, 'D', 15}, {g_mmio, g_spi, 'F', 12},
                            {g_mmio, g_spi, 'F', 13}, {g_mmio, g_spi, 'E', 9},  {g_mmio, g_spi, 'E', 11},
                            {g_mmio, g_spi, 'F', 14}};
ExtiEdgeInput<Mmio> g_drdy[7] = {{g_mmio, g_clock, 'G', 0}, {g_mmio, g_clock, 'G', 1}, {g_mmio, g_clock, 'G', 2},
                                 {g_mmio, g_clock, 'G', 3}, {g_mmio, g_clock, 'G', 4}, {g_mmio, g_clock, 'G', 5},
                                 {g_mmio, g_clock, 'G', 6}};
FdcanBus<Mmio> g_can(g_mmio, base::kFdcan1, base::kSramCan);
Iwdg<Mmio> g_iwdg(g_mmio);
SysTickTick g_tick;

// The PPS as a GpioInput: the hardware capture of TIM2 CH1.
class PpsInput final : public hal::GpioInput {
 public:
  bool level() const override { return (g_mmio.read(base::gpio('A') + gpio::kIdr) & 1u) != 0; }
  hal::Status read_edge(hal::EdgeEvent& out) override {
    hal::TimeUs t = 0;
    if (!g_clock.take_pps(t)) return hal::Status::not_ready;
    out = {t, hal::Edge::rising};
    return hal::Status::ok;
  }
};
PpsInput g_pps;

alignas(app::BoardFirmware) unsigned char g_fw_storage[sizeof(app::BoardFirmware)];
alignas(drivers::GnssReceiverDriver) unsigned char g_gnss_storage[sizeof(drivers::GnssReceiverDriver)];

void log(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  (void)g_log.write(reinterpret_cast<const std::uint8_t*>(s), n);
}

void enable_icache() {
  asm volatile("dsb\nisb" ::: "memory");
  reg32(0xE000EF50) = 0;  // ICIALLU: invalidate the instruction cache
  asm volatile("dsb\nisb" ::: "memory");
  reg32(scb::kCcr) |= 1u << 17;  // IC
  asm volatile("dsb\nisb" ::: "memory");
}

void pins() {
  gpio_mode(g_mmio, 'D', 8, gpio::kModeAlternate, 7);
  gpio_mode(g_mmio, 'D', 9, gpio::kModeAlternate, 7);
  gpio_mode(g_mmio, 'D', 5, gpio::kModeAlternate, 7);
  gpio_mode(g_mmio, 'D', 6, gpio::kModeAlternate, 7);
  gpio_mode(g_mmio, 'D', 0, gpio::kModeAlternate, 9);
  gpio_mode(g_mmio, 'D', 1, gpio::kModeAlternate, 9);
  gpio_mode(g_mmio, 'A', 5, gpio::kModeAlternate, 5);
  gpio_mode(g_mmio, 'A', 6, gpio::kModeAlternate, 5);
  gpio_mode(g_mmio, 'B', 5, gpio::kModeAlternate, 5);
  gpio_mode(g_mmio, 'A', 0, gpio::kModeAlternate, 1);
  modify(g_mmio, base::kRcc + rcc::kApb1lenr, 0, rcc::kApb1lUsart2 | rcc::kApb1lUsart3);
  modify(g_mmio, base::kRcc + rcc::kApb2enr, 0, rcc::kApb2Spi1);
}

}  // namespace

// EXTI0..4 have their own vectors, EXTI5..6 share EXTI9_5.
extern "C" void hins_exti0() { g_drdy[0].on_interrupt(); }
extern "C" void hins_exti1() { g_drdy[1].on_interrupt(); }
extern "C" void hins_exti2() { g_drdy[2].on_interrupt(); }
extern "C" void hins_exti3() { g_drdy[3].on_interrupt(); }
extern "C" void hins_exti4() { g_drdy[4].on_interrupt(); }
extern "C" void hins_exti9_5() {
  const std::uint32_t pending = g_mmio.read(base::kExti + exti::kCpupr1);
  if (pending & (1u << 5)) g_drdy[5].on_interrupt();
  if (pending & (1u << 6)) g_drdy[6].on_interrupt();
}

// A fault was recorded: the IWDG (started at boot, never kicked again) resets the chip.
extern "C" [[noreturn]] void hins_board_fault_reset(const FaultRecord&) {
  log("hins: FAULT recorded, waiting for the IWDG reset\r\n");
  (void)g_iwdg.start(20);
  for (;;) {
  }
}

int hins_main() {
  enable_icache();
  const bool clocks_ok = configure_clocks(g_mmio, g_plan) == hal::Status::ok;
  pins();
  (void)g_log.set_baud(115200);
  log(clocks_ok ? "hins stm32h743: boot, 480 MHz\r\n" : "hins stm32h743: boot, clock tree FAILED\r\n");
  // The reset cause: RCC_RSR's flags (then cleared), and the fault record kept in DTCM's .noinit.
  const std::uint32_t rsr = g_mmio.read(base::kRcc + rcc::kRsr);
  g_mmio.write(base::kRcc + rcc::kRsr, rsr | rcc::kRsrRmvf);
  if (rsr & rcc::kRsrIwdg1Rstf) log("hins: reset by IWDG1\r\n");
  if (last_fault() != nullptr) log("hins: reset by the watchdog after a recorded fault\r\n");
  g_clock.start();
  g_spi.init(3);  // 120 MHz / 16 = 7.5 MHz
  drivers::ReferenceBoardSampleSource::Bus bus;
  for (int i = 0; i < 7; ++i) {
    g_chips[i].init();
    g_drdy[i].init();
    bus.spi[static_cast<std::size_t>(i)] = &g_chips[i];
    bus.irq[static_cast<std::size_t>(i)] = &g_drdy[i];
  }
  bus.clock = &g_clock;
  (void)kCs;
  reg32(nvic::kIser0) = (1u << 6) | (1u << 7) | (1u << 8) | (1u << 9) | (1u << 10) | (1u << 23);
  enable_irq();
  if (g_can.init() != hal::Status::ok) log("hins: FDCAN1 did not start\r\n");

  // The configuration store of this board is its defaults until one exists.
  static const app::FirmwareConfig config{};
  static const drivers::reference_board::Config board{};
  auto* gnss = new (g_gnss_storage) drivers::GnssReceiverDriver(g_gnss_uart, &g_pps, drivers::GnssDriverConfig{});
  (void)gnss->start();
  auto* fw = new (g_fw_storage) app::BoardFirmware(config, bus, board, g_clock, gnss, nullptr, nullptr, &g_can);
  if (!fw->start_sensors(true).ok()) log("hins: sensor built-in test failed\r\n");
  if (!fw->app().init().ok) log("hins: configuration refused\r\n");
  (void)g_tick.start(g_plan.sysclk_hz, config.cycle_us);
  (void)g_iwdg.start(50);
  for (;;) {
    const hal::TickResult t = g_tick.wait_next();
    const hal::TimeUs start = g_clock.now_us();
    fw->app().run_cycle(t);
    const hal::TimeUs took = g_clock.now_us() - start;
    if (t.missed == 0 && took < config.cycle_us) g_iwdg.kick();
  }
}

// The 150 interrupt vectors of the STM32H743 (RM0433, the NVIC table): EXTI0..4 at 6..10,
// EXTI9_5 at 23; every other one is the default handler (a fault if it ever fires).
extern "C" void hins_default_handler();
namespace {
using Vector = void (*)();
constexpr std::array<Vector, 150> board_vectors() {
  std::array<Vector, 150> v{};
  for (auto& x : v) x = hins_default_handler;
  v[6] = hins_exti0;
  v[7] = hins_exti1;
  v[8] = hins_exti2;
  v[9] = hins_exti3;
  v[10] = hins_exti4;
  v[23] = hins_exti9_5;
  return v;
}
}  // namespace
[[gnu::section(".isr_vector_irq"), gnu::used]] const std::array<Vector, 150> hins_board_vectors = board_vectors();
