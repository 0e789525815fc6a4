#include "hins/m7/semihosting.hpp"

#include <cstring>

namespace hins::m7::semihosting {
namespace {

enum Op : std::uint32_t {
  kOpen = 0x01,
  kClose = 0x02,
  kWrite0 = 0x04,
  kWrite = 0x05,
  kRead = 0x06,
  kGetCmdline = 0x15,
  kExitExtended = 0x20,
};

std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

int open(const char* path, int mode) {
  const std::uint32_t block[3] = {reinterpret_cast<std::uint32_t>(path), static_cast<std::uint32_t>(mode),
                                  static_cast<std::uint32_t>(std::strlen(path))};
  return static_cast<int>(call(kOpen, block));
}

int close(int fd) {
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(fd)};
  return static_cast<int>(call(kClose, block));
}

std::size_t read(int fd, void* buf, std::size_t len) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(fd), reinterpret_cast<std::uint32_t>(buf), len};
  return len - call(kRead, block);  // the call returns the bytes not read
}

std::size_t write(int fd, const void* buf, std::size_t len) {
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(fd), reinterpret_cast<std::uint32_t>(buf), len};
  return len - call(kWrite, block);  // the call returns the bytes not written
}

bool command_line(char* buf, std::size_t cap) {
  std::uint32_t block[2] = {reinterpret_cast<std::uint32_t>(buf), static_cast<std::uint32_t>(cap)};
  return call(kGetCmdline, block) == 0;
}

void write0(const char* text) { call(kWrite0, text); }

void exit(int status) {
  const std::uint32_t block[2] = {0x20026u /* ADP_Stopped_ApplicationExit */, static_cast<std::uint32_t>(status)};
  call(kExitExtended, block);
  for (;;) {
  }
}

}  // namespace hins::m7::semihosting
