#pragma once
// TDK ICM-42688-P over SPI: the IMU triad at O. Configured for 1 kHz gyro and accel in
// low-noise mode, ±2000 dps / ±16 g, FIFO in stream mode (20-bit packets by default), and INT1
// pulsing once when the FIFO holds `watermark` records. OS-free: no heap, no exceptions; every
// step returns what it read so that a wrong or missing chip is named at start-up.
#include <array>
#include <cstdint>

#include "hins/hal/clock.hpp"
#include "hins/hal/spi.hpp"
#include "hins/hal/status.hpp"

namespace hins::drivers {

struct Icm42688Config {
  bool hires_fifo = true;  // 20-bit FIFO words: 19-bit gyro, 18-bit accel (HIGH-SPIN-NOTES item 10)
  int watermark = 5;       // records; half a 10 ms cycle, so the edge falls mid-cycle
};

enum class Icm42688Error : std::uint8_t {
  none,
  spi,              // a transfer failed
  wrong_id,         // WHO_AM_I is not 0x47 (0xFF / 0x00: nothing answers)
  no_reset_done,    // soft reset did not report RESET_DONE
  config_mismatch,  // a configuration register reads back differently
  no_data,          // no data-ready within the timeout
  self_test_failed,
  not_at_rest,  // self-test needs rest: |accel| ≠ 1 g or gyro offset too large
};
const char* to_string(Icm42688Error e);

struct Icm42688Check {
  Icm42688Error error = Icm42688Error::none;
  std::uint8_t reg = 0;       // register involved
  std::uint8_t read = 0;      // what it read
  std::uint8_t expected = 0;  // what it should read
  hal::Status spi = hal::Status::ok;
  bool ok() const { return error == Icm42688Error::none; }
};

struct Icm42688SelfTest {
  Icm42688Check check;
  std::array<double, 3> gyro_response_dps{}, gyro_expected_dps{};
  std::array<double, 3> accel_response_g{}, accel_expected_g{};
  double accel_norm_g = 0;     // at rest, self-test off
  double gyro_offset_dps = 0;  // largest axis at rest
};

struct ImuSample {  // one FIFO record, chip axes, SI
  std::array<double, 3> gyro_radps{};
  std::array<double, 3> accel_mps2{};
  double temperature_c = 0;
  std::uint8_t saturated_axes = 0;  // bit k at full scale: gyro x,y,z = 0..2, accel x,y,z = 3..5
};

class ImuSampleSink {
 public:
  virtual ~ImuSampleSink() = default;
  virtual void take(const ImuSample& s) = 0;
};

struct FifoDrain {
  hal::Status spi = hal::Status::ok;
  int samples = 0;
  bool overflow = false;  // packets were lost: sample indices no longer match the edges
  bool invalid = false;   // a packet with an unexpected header or an invalid-sample marker
};

class Icm42688 {
 public:
  Icm42688(hal::SpiDevice& spi, const hal::MonotonicClock& clock) : spi_(spi), clock_(clock) {}

  // Soft reset, identify, configure, read back, sensors on; waits for the gyro start-up.
  Icm42688Check init(const Icm42688Config& cfg);
  // After an unexpected reset (the chip is at its defaults): configure and switch on without
  // waiting. The first samples after this are start-up transients for the caller to discard.
  Icm42688Check reconfigure();
  // Factory self-test against the chip's own trim codes, at the flight configuration (the
  // pass criteria are ratios, independent of full scale). Needs the vehicle at rest.
  Icm42688SelfTest self_test();

  // Empties the FIFO; sample indices restart with the next sample.
  hal::Status flush_fifo();
  // Reads every record the FIFO holds, oldest first, into the sink.
  FifoDrain drain_fifo(ImuSampleSink& sink);
  // True when the chip has reset itself since the last call (INT_STATUS RESET_DONE).
  hal::Status check_reset(bool& was_reset);
  hal::Status read_temperature(double& celsius);

  static constexpr double kNominalPeriodUs = 1000.0;  // ODR 1 kHz
  // UI filter 1st order, bandwidth index 1 (max(400 Hz, ODR)/4) at ODR 1 kHz: group delay in
  // output samples of the whole digital chain (AAF §5.3 + UI filter §5.5, DS-000347 signal path).
  // NOMINAL: to be confirmed against the datasheet table and the bench delay test (docs/board.md).
  static constexpr double kGroupDelaySamples = 1.5;

 private:
  hal::Status read(std::uint8_t reg, std::uint8_t* data, int n);
  hal::Status write(std::uint8_t reg, std::uint8_t value);
  Icm42688Check write_configuration();
  Icm42688Check average_data(int samples, std::array<double, 3>& gyro_dps, std::array<double, 3>& accel_g);
  void wait_us(std::int64_t us) const;

  hal::SpiDevice& spi_;
  const hal::MonotonicClock& clock_;
  Icm42688Config cfg_{};
  std::uint16_t lost_baseline_ = 0;  // FIFO_LOST_PKT after the last flush
};

}  // namespace hins::drivers
