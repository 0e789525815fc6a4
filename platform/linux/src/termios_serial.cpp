#include "hins/platform/termios_serial.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace hins::platform {

TermiosSerial::~TermiosSerial() {
  if (fd_ >= 0) ::close(fd_);
}

bool TermiosSerial::speed_code(std::uint32_t baud, unsigned& code) {
  switch (baud) {
    case 9600: code = B9600; return true;
    case 19200: code = B19200; return true;
    case 38400: code = B38400; return true;
    case 57600: code = B57600; return true;
    case 115200: code = B115200; return true;
    case 230400: code = B230400; return true;
    case 460800: code = B460800; return true;
    case 921600: code = B921600; return true;
    default: return false;
  }
}

bool TermiosSerial::open(const std::string& path, std::uint32_t baud) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    error_ = std::strerror(errno);
    return false;
  }
  if (!isatty(fd_)) {
    error_ = "not a tty";
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  if (set_baud(baud) != hal::Status::ok) {
    error_ = "cannot set " + std::to_string(baud) + " baud (" + std::strerror(errno) + ")";
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  tcflush(fd_, TCIOFLUSH);
  return true;
}

hal::Status TermiosSerial::set_baud(std::uint32_t baud) {
  if (fd_ < 0) return hal::Status::not_ready;
  unsigned code = 0;
  if (!speed_code(baud, code)) return hal::Status::invalid_arg;
  termios t{};
  if (tcgetattr(fd_, &t) != 0) return hal::Status::io_error;
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, static_cast<speed_t>(code));
  cfsetospeed(&t, static_cast<speed_t>(code));
  if (tcsetattr(fd_, TCSANOW, &t) != 0) return hal::Status::io_error;
  baud_ = baud;
  return hal::Status::ok;
}

hal::Status TermiosSerial::read(std::uint8_t* buf, std::size_t cap, std::size_t& n) {
  n = 0;
  if (fd_ < 0) return hal::Status::not_ready;
  flush_pending();
  const ssize_t r = ::read(fd_, buf, cap);
  if (r > 0) {
    n = static_cast<std::size_t>(r);
    return hal::Status::ok;
  }
  if (r == 0 || errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return hal::Status::ok;
  return hal::Status::io_error;
}

void TermiosSerial::flush_pending() {
  while (pending_ > 0) {
    const ssize_t w = ::write(fd_, tx_.data(), pending_);
    if (w <= 0) return;
    const auto done = static_cast<std::size_t>(w);
    std::memmove(tx_.data(), tx_.data() + done, pending_ - done);
    pending_ -= done;
  }
}

hal::Status TermiosSerial::write(const std::uint8_t* buf, std::size_t len) {
  if (fd_ < 0) return hal::Status::not_ready;
  flush_pending();
  if (len > tx_.size() - pending_) return hal::Status::busy;
  std::memcpy(tx_.data() + pending_, buf, len);
  pending_ += len;
  flush_pending();
  return hal::Status::ok;
}

}  // namespace hins::platform
