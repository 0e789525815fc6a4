#pragma once
// Analog Devices ADXL355 / ADXL357 over SPI: one redundant accelerometer chip on an arm. The two
// parts share the register map and the part ID, so the variant comes from the board file and is
// verified by physics: the self-test response in g and the 1 g norm at rest only come out right
// with the variant's sensitivity (a 357 read as a 355 shows 0.2 g of gravity).
// Configured for ODR 1000 Hz (4000/2^2; the ODR is 4000/2^n, there is no 100 Hz), high-pass off,
// FIFO watermark on INT1. OS-free: no heap, no exceptions.
#include <array>
#include <cstdint>

#include "hins/hal/clock.hpp"
#include "hins/hal/spi.hpp"
#include "hins/hal/status.hpp"

namespace hins::drivers {

enum class Adxl35xVariant : std::uint8_t { adxl355, adxl357 };
const char* to_string(Adxl35xVariant v);

struct Adxl35xConfig {
  Adxl35xVariant variant = Adxl35xVariant::adxl355;
  // RANGE bits 1:0: 1, 2, 3 = ±2/4/8 g (ADXL355) or ±10/20/40 g (ADXL357). The largest by default:
  // at 0.4 m and 360 deg/s the arm chips see ≈2.6 g (HIGH-SPIN-NOTES item 7).
  std::uint8_t range_code = 3;
  int watermark = 5;  // x,y,z sets; half a 10 ms cycle
};

// Full scale and sensitivity of a variant/range ("Specifications": sensitivity).
struct Adxl35xScale {
  double full_scale_g;
  double lsb_per_g;
};
Adxl35xScale scale_of(Adxl35xVariant v, std::uint8_t range_code);

enum class Adxl35xError : std::uint8_t {
  none,
  spi,
  wrong_id,  // DEVID_AD / DEVID_MST / PARTID differ (0xFF / 0x00: nothing answers)
  config_mismatch,
  no_data,
  self_test_failed,
  variant_mismatch,  // |g| at rest is off by the 355/357 sensitivity ratio: wrong part fitted
  not_at_rest,
};
const char* to_string(Adxl35xError e);

struct Adxl35xCheck {
  Adxl35xError error = Adxl35xError::none;
  std::uint8_t reg = 0;
  std::uint8_t read = 0;
  std::uint8_t expected = 0;
  hal::Status spi = hal::Status::ok;
  bool ok() const { return error == Adxl35xError::none; }
};

struct Adxl35xSelfTest {
  Adxl35xCheck check;
  std::array<double, 3> response_g{};  // self-test on − off, per axis
  double rest_norm_g = 0;              // |a| with self-test off, at rest
};

struct AccelSample {  // one x,y,z set, chip axes, SI
  std::array<double, 3> mps2{};
  std::uint8_t saturated_axes = 0;  // bit k: chip axis k at full scale
};

class AccelSampleSink {
 public:
  virtual ~AccelSampleSink() = default;
  virtual void take(const AccelSample& s) = 0;
};

struct AccelDrain {
  hal::Status spi = hal::Status::ok;
  int samples = 0;
  bool overflow = false;  // FIFO_OVR: samples were lost
  bool invalid = false;   // an entry without its x marker where one belongs, or the empty flag
};

class Adxl35x {
 public:
  Adxl35x(hal::SpiDevice& spi, const hal::MonotonicClock& clock) : spi_(spi), clock_(clock) {}

  // Identify, reset, configure, read back, measurement mode; waits for the filter to settle.
  Adxl35xCheck init(const Adxl35xConfig& cfg);
  // After an unexpected reset: configure and measure again, without waiting.
  Adxl35xCheck reconfigure();
  // Electrostatic self-test and the 1 g norm at rest; needs the vehicle at rest.
  Adxl35xSelfTest self_test();

  hal::Status flush_fifo();
  AccelDrain drain_fifo(AccelSampleSink& sink);
  // True when the configuration registers no longer hold what init wrote (the chip reset).
  hal::Status check_reset(bool& was_reset);
  hal::Status read_temperature(double& celsius);

  static constexpr double kNominalPeriodUs = 1000.0;  // ODR 1000 Hz
  // ODR_LPF = 0010 (1000 Hz, low-pass 250 Hz): group delay of the decimation and low-pass
  // filters in output samples ("Filter" section). NOMINAL: to be confirmed against the data
  // sheet and the bench delay test (docs/board.md).
  static constexpr double kGroupDelaySamples = 2.0;

 private:
  hal::Status read(std::uint8_t reg, std::uint8_t* data, int n);
  hal::Status write(std::uint8_t reg, std::uint8_t value);
  Adxl35xCheck write_configuration();
  Adxl35xCheck average_data(int samples, std::array<double, 3>& g);
  void wait_us(std::int64_t us) const;

  hal::SpiDevice& spi_;
  const hal::MonotonicClock& clock_;
  Adxl35xConfig cfg_{};
};

}  // namespace hins::drivers
