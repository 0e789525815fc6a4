#include "hins/platform/spidev.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace hins::platform {

SpidevDevice::~SpidevDevice() {
  if (fd_ >= 0) ::close(fd_);
}

bool SpidevDevice::open(const std::string& path, const SpiSettings& s) {
  s_ = s;
  fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) {
    error_ = std::strerror(errno);
    return false;
  }
  std::uint8_t mode = s.mode;
  std::uint8_t bits = s.bits_per_word;
  std::uint32_t speed = s.speed_hz;
  if (ioctl(fd_, SPI_IOC_WR_MODE, &mode) != 0 || ioctl(fd_, SPI_IOC_WR_BITS_PER_WORD, &bits) != 0 ||
      ioctl(fd_, SPI_IOC_WR_MAX_SPEED_HZ, &speed) != 0) {
    error_ = std::string("not a spidev device (") + std::strerror(errno) + ")";
    ::close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

hal::Status SpidevDevice::transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) {
  if (fd_ < 0) return hal::Status::not_ready;
  if (len == 0) return hal::Status::ok;
  if (len > 4096) return hal::Status::invalid_arg;  // spidev's default bufsiz
  spi_ioc_transfer t{};
  t.tx_buf = reinterpret_cast<std::uintptr_t>(tx);
  t.rx_buf = reinterpret_cast<std::uintptr_t>(rx);
  t.len = static_cast<std::uint32_t>(len);
  t.speed_hz = s_.speed_hz;
  t.bits_per_word = s_.bits_per_word;
  t.cs_change = 0;  // release chip select after the transfer
  if (ioctl(fd_, SPI_IOC_MESSAGE(1), &t) < 0) {
    ++failed_;
    return hal::Status::io_error;
  }
  return hal::Status::ok;
}

}  // namespace hins::platform
