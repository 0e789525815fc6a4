#pragma once
// hal::SerialPort on a tty through termios: raw mode (no echo, no line discipline, 8N1, no
// flow control), non-blocking reads and writes. Bytes the kernel's output queue cannot take at
// once wait in a fixed buffer and go out on the next calls; write() answers busy only when that
// buffer cannot take the whole message, so a message is never half sent.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "hins/hal/serial.hpp"

namespace hins::platform {

class TermiosSerial final : public hal::SerialPort {
 public:
  TermiosSerial() = default;
  ~TermiosSerial() override;
  TermiosSerial(const TermiosSerial&) = delete;
  TermiosSerial& operator=(const TermiosSerial&) = delete;
  bool open(const std::string& path, std::uint32_t baud);
  hal::Status set_baud(std::uint32_t baud) override;
  hal::Status read(std::uint8_t* buf, std::size_t cap, std::size_t& n) override;
  hal::Status write(const std::uint8_t* buf, std::size_t len) override;
  const std::string& error() const { return error_; }
  std::uint32_t baud() const { return baud_; }
  std::size_t pending_tx() const { return pending_; }
  // The termios speed constant of a baud rate; false for one termios does not have.
  static bool speed_code(std::uint32_t baud, unsigned& code);

 private:
  void flush_pending();
  int fd_ = -1;
  std::uint32_t baud_ = 0;
  std::string error_;
  std::array<std::uint8_t, 1024> tx_{};
  std::size_t pending_ = 0;
};

}  // namespace hins::platform
