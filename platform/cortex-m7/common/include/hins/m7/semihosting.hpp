#pragma once
// Arm semihosting (the "Semihosting for AArch32 and AArch64" specification, v2): a BKPT 0xAB
// hands an operation to the debugger or emulator (qemu-system-arm -semihosting). Used by the
// qemu images only: for the recorded flight's files, the command line and the exit status. On
// a board without a debugger attached BKPT escalates to a HardFault, so flight images for
// hardware do not call this.
#include <cstddef>
#include <cstdint>

namespace hins::m7::semihosting {

inline constexpr int kModeReadBinary = 1;   // "rb"
inline constexpr int kModeWriteBinary = 5;  // "wb"

// File handle, or -1.
int open(const char* path, int mode);
int close(int fd);
// Bytes actually transferred (the operations report what was not).
std::size_t read(int fd, void* buf, std::size_t len);
std::size_t write(int fd, const void* buf, std::size_t len);
// The text after -semihosting-config ...,arg=A,arg=B: "A B" (at most cap - 1 characters).
bool command_line(char* buf, std::size_t cap);
void write0(const char* text);  // to the emulator's stdout
[[noreturn]] void exit(int status);  // SYS_EXIT_EXTENDED: the emulator exits with status

}  // namespace hins::m7::semihosting
