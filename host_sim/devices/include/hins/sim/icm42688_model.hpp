#pragma once
// Register-level model of a TDK ICM-42688-P on SPI (DS-000347 register map, user banks 0-2):
// WHO_AM_I, soft reset and RESET_DONE, PWR_MGMT0, GYRO/ACCEL_CONFIG0 (full scale, ODR),
// INTF_CONFIG0 (count in records or bytes, endianness), the 2 kB FIFO in stream mode with
// 16-byte (16-bit) or 20-byte (20-bit) packets, FIFO_LOST_PKT, the watermark interrupt on INT1
// as a pulse (8 or 100 µs, polarity from INT_CONFIG), INT_STATUS, data and temperature
// registers, self-test with factory trim codes. Samples run on the chip's own oscillator through
// the decimation stand-in with the driver's delay; quantised and saturated like the chip. Its
// input is integrated at every catch-up (RunningIntegral), never asked about the past.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <random>

#include "hins/hal/spi.hpp"
#include "hins/sim/chip_oscillator.hpp"
#include "hins/sim/decimation_chain.hpp"
#include "hins/sim/simulated_clock.hpp"
#include "hins/sim/simulated_irq_line.hpp"

namespace hins::sim {

struct Icm42688ModelSpec {
  OscillatorSpec oscillator{};
  bool noise = true;
  double gyro_noise_dps_rthz = 2.8e-3;  // datasheet typical
  double accel_noise_g_rthz = 70e-6;
  std::uint64_t seed = 2;
  std::array<std::uint8_t, 3> gyro_st_code{60, 62, 58};   // bank 1 XG/YG/ZG_ST_DATA
  std::array<std::uint8_t, 3> accel_st_code{55, 57, 53};  // bank 2 XA/YA/ZA_ST_DATA
  double temperature_c = 25.0;
  IrqCapture irq{};
};

class Icm42688Model final : public hal::SpiDevice, public LazyDevice {
 public:
  // Angular rate (rad/s) and specific force (m/s²) along the chip's x, y, z at true time t.
  using Stimulus = std::function<void(double t_s, Eigen::Vector3d& omega, Eigen::Vector3d& f)>;

  Icm42688Model(const SimulatedClock& clock, Stimulus stimulus, const Icm42688ModelSpec& spec);

  hal::Status transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) override;
  void run_until_us(hal::TimeUs t_us) override;
  SimulatedIrqLine& int1() { return int1_; }

  // Faults.
  void set_who_am_i(std::uint8_t v) { who_am_i_ = v; }
  void set_absent(bool absent) { absent_ = absent; }
  void fail_transfers(int n) { fail_transfers_ += n; }
  void set_bus_broken(bool broken) { bus_broken_ = broken; }
  void freeze_output(bool frozen) { frozen_ = frozen; }
  void power_glitch();
  void set_self_test_scale(double s) { st_scale_ = s; }
  void set_temperature_c(double c) { spec_.temperature_c = c; }

  // Introspection.
  std::uint8_t reg(int bank, std::uint8_t address) const { return banks_[bank][address & 0x7F]; }
  double group_delay_samples() const { return chain_.group_delay_samples(); }

 private:
  void reset_registers();
  DecimationChain::Values input(double t_s) const;  // the filter's input (dps, g), self-test included
  void make_sample(const DecimationChain::Values& input_average, double t1_s);
  void push_packet(double t_s, const std::array<double, 6>& y);
  std::uint8_t read_register(std::uint8_t address);
  void write_register(std::uint8_t address, std::uint8_t value);
  std::uint8_t& r0(std::uint8_t address) { return banks_[0][address]; }
  bool sensors_on() const { return (banks_[0][0x4E] & 0x0F) == 0x0F; }
  int fifo_level() const;  // in the unit of the watermark and count (records or bytes)

  const SimulatedClock& clock_;
  Stimulus stimulus_;
  Icm42688ModelSpec spec_;
  ChipOscillator osc_;
  DecimationChain chain_;
  RunningIntegral integral_;
  SimulatedIrqLine int1_;
  std::mt19937_64 rng_;
  std::array<std::array<std::uint8_t, 128>, 5> banks_{};
  std::deque<std::deque<std::uint8_t>> fifo_;  // packets, front partly read
  int fifo_bytes_ = 0;
  std::uint16_t lost_packets_ = 0;
  DecimationChain::Values last_y_{};
  std::array<std::int16_t, 7> data_{};  // temperature, accel x,y,z, gyro x,y,z (16-bit registers)
  std::uint8_t int_status_ = 0;
  std::uint8_t who_am_i_ = 0x47;
  double st_scale_ = 1.0;
  std::uint64_t ticks_ = 0;
  bool absent_ = false, bus_broken_ = false, frozen_ = false, was_on_ = false;
  int fail_transfers_ = 0;
};

}  // namespace hins::sim
