// The C and C++ runtime pieces a heap-free, exit-free image needs, each one a trap or a no-op
// on purpose (docs/cortex-m7.md, "No heap"):
// - operator delete: a class with a virtual destructor has a deleting destructor in its vtable,
//   and that references operator delete even though nothing is ever allocated with new (there
//   is no operator new in any image; the link checks it). Reaching it means memory corruption:
//   it traps, the fault is recorded, the watchdog resets.
// - atexit: static objects register their destructors (-fno-use-cxa-atexit makes that a plain
//   atexit call instead of __cxa_atexit); a flight image never exits, so nothing is recorded.
//   newlib's atexit may grow its table with malloc: this one keeps it out.
// - abort: the library's last resort, a fault like any other.
#include <cstddef>

extern "C" {
int atexit(void (*)()) { return 0; }
[[noreturn]] void abort() {
  asm volatile("udf #1");
  for (;;) {
  }
}
}

[[noreturn]] static void trap_delete() {
  asm volatile("udf #2");
  for (;;) {
  }
}

void operator delete(void*) noexcept { trap_delete(); }
void operator delete(void*, std::size_t) noexcept { trap_delete(); }
