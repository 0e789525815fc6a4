#pragma once
// hal::SpiDevice on a spidev node (/dev/spidevB.C: one chip select each). One SPI_IOC_MESSAGE
// transfer per call: chip select asserted for the whole exchange, released after it
// (cs_change = 0), at the configured mode, clock and word size.
#include <cstdint>
#include <string>

#include "hins/hal/spi.hpp"

namespace hins::platform {

struct SpiSettings {
  std::uint8_t mode = 3;            // ICM-42688-P and ADXL355 both accept mode 0 and 3
  std::uint32_t speed_hz = 8'000'000;
  std::uint8_t bits_per_word = 8;
};

class SpidevDevice final : public hal::SpiDevice {
 public:
  SpidevDevice() = default;
  ~SpidevDevice() override;
  SpidevDevice(const SpidevDevice&) = delete;
  SpidevDevice& operator=(const SpidevDevice&) = delete;
  // Opens and configures the node; false with error() set (errno text) when it cannot.
  bool open(const std::string& path, const SpiSettings& s);
  hal::Status transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) override;
  const std::string& error() const { return error_; }
  std::uint32_t failed_transfers() const { return failed_; }

 private:
  int fd_ = -1;
  SpiSettings s_;
  std::string error_;
  std::uint32_t failed_ = 0;
};

}  // namespace hins::platform
