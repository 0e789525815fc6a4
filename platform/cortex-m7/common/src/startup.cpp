// Reset and fault entry of every Cortex-M7 image (the board adds its interrupt vectors in the
// section .isr_vector_irq, which its linker script places right after these 16 words).
//
// Order at reset: the FPU is enabled before any floating-point instruction can run (the reset
// handler is naked assembly, and the C++ that follows is compiled for the hard-float ABI), then
// .data is copied from its load address, .bss is zeroed, the static constructors run, main.
#include <cstdint>

#include "hins/m7/cortex_m7.hpp"

extern "C" {
// From the linker script.
extern std::uint32_t __stack_top, __stack_bottom;
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern void (*__preinit_array_start[])(), (*__preinit_array_end[])();
extern void (*__init_array_start[])(), (*__init_array_end[])();

[[noreturn]] void hins_start();
void hins_fault_entry(const std::uint32_t* frame, std::uint32_t exc_return);
[[noreturn]] void hins_reset_handler();
void hins_fault_handler();
void hins_default_handler();
}

namespace {
constexpr std::uint32_t kStackPaint = 0x57ACC0DEu;  // the unused stack's pattern
// Survives a reset (NOLOAD, never zeroed): the fault that caused it.
[[gnu::section(".noinit")]] hins::m7::FaultRecord g_fault_record;
hins::m7::FaultRecord g_last_fault;  // the record as found at start-up
bool g_have_last_fault = false;
}  // namespace

namespace hins::m7 {
const FaultRecord* last_fault() { return g_have_last_fault ? &g_last_fault : nullptr; }
std::uint32_t stack_high_water_bytes() {
  const std::uint32_t* p = &__stack_bottom;
  while (p < &__stack_top && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) - reinterpret_cast<std::uintptr_t>(p));
}
std::uint32_t stack_size_bytes() {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(&__stack_bottom));
}
void clear_fault_record() {
  g_fault_record.magic = 0;
  g_have_last_fault = false;
}
}  // namespace hins::m7

// CPACR: full access to CP10 and CP11 (the FPU), then barriers so that the next instruction
// sees it; only then the stack and the C++ start.
extern "C" [[gnu::naked, noreturn]] void hins_reset_handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "ldr r0, =__stack_top\n"
      "mov sp, r0\n"
      "b hins_start\n");
}

extern "C" [[noreturn]] void hins_start() {
  using namespace hins::m7;
  // Paint the stack below this frame, for the high-water mark (stack_high_water_bytes()).
  {
    std::uint32_t* sp;
    asm volatile("mov %0, sp" : "=r"(sp));
    for (std::uint32_t* p = &__stack_bottom; p < sp - 16; ++p) *p = kStackPaint;
  }
  for (std::uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  if (g_fault_record.magic == kFaultMagic) {
    g_last_fault = g_fault_record;
    g_have_last_fault = true;
  } else {
    g_fault_record.count = 0;
  }
  reg32(scb::kVtor) = 0;  // the image starts at address 0 (mps2), or its alias (STM32: flash at 0x08000000 boots at 0)
  reg32(scb::kShcsr) |= (1u << 16) | (1u << 17) | (1u << 18);  // MemManage, BusFault, UsageFault handlers
  reg32(scb::kCcr) |= (1u << 4);                                // integer divide by zero traps
  asm volatile("dsb\nisb" ::: "memory");
  for (auto* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (auto* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  hins_main();
  // hins_main never returns in a flight image; if it does, that is a fault like any other.
  asm volatile("udf #0");
  for (;;) {
  }
}

// HardFault, MemManage, BusFault, UsageFault, NMI (the mps2 watchdog's first expiry): the
// stacked frame of the interrupted context (MSP or PSP from EXC_RETURN bit 2) and EXC_RETURN.
extern "C" [[gnu::naked]] void hins_fault_handler() {
  asm volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "mov r1, lr\n"
      "b hins_fault_entry\n");
}

extern "C" void hins_fault_entry(const std::uint32_t* frame, std::uint32_t /*exc_return*/) {
  using namespace hins::m7;
  // A fault (or the watchdog's NMI) while the first one waits for the reset keeps the first record.
  static bool in_fault = false;
  if (in_fault) {
    for (;;) {
    }
  }
  in_fault = true;
  std::uint32_t ipsr;
  asm volatile("mrs %0, ipsr" : "=r"(ipsr));
  FaultRecord& r = g_fault_record;
  const std::uint32_t count = (r.magic == kFaultMagic ? r.count : 0) + 1;
  r.exception = ipsr & 0x1FFu;
  r.cfsr = reg32(scb::kCfsr);
  r.hfsr = reg32(scb::kHfsr);
  r.mmfar = reg32(scb::kMmfar);
  r.bfar = reg32(scb::kBfar);
  r.lr = frame[5];
  r.pc = frame[6];
  r.psr = frame[7];
  r.count = count;
  r.magic = kFaultMagic;
  hins_board_fault_reset(r);
}

extern "C" void hins_default_handler() {
  // An interrupt nobody enabled: treated as a fault.
  asm volatile("b hins_fault_handler");
}

// The core's 16 vectors. SVCall, PendSV and SysTick are weak: a board defines what it uses.
extern "C" {
void hins_svc_handler() __attribute__((weak, alias("hins_default_handler")));
void hins_pendsv_handler() __attribute__((weak, alias("hins_default_handler")));
void hins_systick_handler() __attribute__((weak, alias("hins_default_handler")));
}

using Vector = void (*)();
extern const Vector hins_core_vectors[16];
[[gnu::section(".isr_vector"), gnu::used]] const Vector hins_core_vectors[16] = {
    reinterpret_cast<Vector>(&__stack_top),
    hins_reset_handler,
    hins_fault_handler,  // NMI
    hins_fault_handler,  // HardFault
    hins_fault_handler,  // MemManage
    hins_fault_handler,  // BusFault
    hins_fault_handler,  // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    hins_svc_handler,
    hins_default_handler,  // DebugMonitor
    nullptr,
    hins_pendsv_handler,
    hins_systick_handler,
};
