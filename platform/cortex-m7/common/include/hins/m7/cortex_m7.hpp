#pragma once
// Cortex-M7 core registers this platform touches (Armv7-M ARM, DDI0403E: SCB, SysTick, NVIC,
// CPACR), and the platform's hooks between the common startup and a board.
#include <cstdint>

namespace hins::m7 {

inline volatile std::uint32_t& reg32(std::uintptr_t addr) { return *reinterpret_cast<volatile std::uint32_t*>(addr); }

namespace scb {
inline constexpr std::uintptr_t kCpacr = 0xE000ED88;  // coprocessor access: CP10/CP11 = FPU
inline constexpr std::uintptr_t kVtor = 0xE000ED08;
inline constexpr std::uintptr_t kAircr = 0xE000ED0C;
inline constexpr std::uintptr_t kShcsr = 0xE000ED24;  // enables MemManage/BusFault/UsageFault
inline constexpr std::uintptr_t kCfsr = 0xE000ED28;   // configurable fault status (MMFSR|BFSR|UFSR)
inline constexpr std::uintptr_t kHfsr = 0xE000ED2C;
inline constexpr std::uintptr_t kMmfar = 0xE000ED34;
inline constexpr std::uintptr_t kBfar = 0xE000ED38;
inline constexpr std::uintptr_t kCcr = 0xE000ED14;    // DIV_0_TRP, UNALIGN_TRP
}  // namespace scb

namespace systick {
inline constexpr std::uintptr_t kCsr = 0xE000E010;
inline constexpr std::uintptr_t kRvr = 0xE000E014;
inline constexpr std::uintptr_t kCvr = 0xE000E018;
inline constexpr std::uint32_t kEnable = 1u << 0, kTickInt = 1u << 1, kClkSourceCpu = 1u << 2;
}  // namespace systick

namespace nvic {
inline constexpr std::uintptr_t kIser0 = 0xE000E100;
}

inline void enable_irq() { asm volatile("cpsie i" ::: "memory"); }
inline void disable_irq() { asm volatile("cpsid i" ::: "memory"); }
inline void wait_for_interrupt() { asm volatile("wfi" ::: "memory"); }

// What the fault handler recorded before the watchdog reset (kept across the reset in .noinit).
struct FaultRecord {
  std::uint32_t magic;  // kFaultMagic when the record is valid
  std::uint32_t exception;  // IPSR of the handler: 3 HardFault, 4 MemManage, 5 BusFault, 6 UsageFault, 2 NMI
  std::uint32_t cfsr, hfsr, mmfar, bfar;
  std::uint32_t pc, lr, psr;  // the faulting context's stacked registers
  std::uint32_t count;        // faults recorded since the record was last cleared
};
inline constexpr std::uint32_t kFaultMagic = 0xFA017ED5u;

// The record of the fault that caused the last reset, or nullptr after a clean power-up. Valid
// until clear_fault_record().
const FaultRecord* last_fault();
void clear_fault_record();

// The deepest the stack has been since the reset (the startup paints it; this finds the first
// word overwritten), and its size from the linker script.
std::uint32_t stack_high_water_bytes();
std::uint32_t stack_size_bytes();

}  // namespace hins::m7

// Board hooks (each board defines them; C linkage so the startup's assembly can name them).
extern "C" {
// The image's entry, called by the startup after the static constructors. Never returns.
int hins_main();
// After a fault was recorded: make the watchdog bite soon and never kick it again. Never returns.
[[noreturn]] void hins_board_fault_reset(const hins::m7::FaultRecord& record);
}
