#pragma once
// Register-level model of an ADXL355 / ADXL357 on SPI (ADXL354/ADXL355 Rev. D, ADXL356/ADXL357
// Rev. A register map): ID registers, RESET, FILTER (ODR 4000/2^n), RANGE, POWER_CTL, the
// 96-entry FIFO with x markers, FIFO_SAMPLES watermark on INT1 (level, polarity INT_POL),
// STATUS (DATA_RDY, FIFO_FULL, FIFO_OVR), 20-bit data, temperature, self-test. Its samples run
// on its own imperfect oscillator through the decimation stand-in with the driver's delay; it
// quantises to 20 bits and saturates at the range. It catches up lazily on every access and
// integrates its input at every catch-up, so its stimulus is only asked about times after the
// last one (RunningIntegral).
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

struct Adxl35xModelSpec {
  bool adxl357 = false;
  OscillatorSpec oscillator{};
  bool noise = true;
  double noise_density_g_rthz = -1;  // < 0: the variant's typical (22.5 µg/√Hz, 80 µg/√Hz)
  std::uint64_t seed = 1;
  std::array<double, 3> self_test_g{0.3, 0.3, 1.5};  // output change with ST1 + ST2
  double temperature_c = 25.0;
  IrqCapture irq{};
};

class Adxl35xModel final : public hal::SpiDevice, public LazyDevice {
 public:
  // Specific force along the chip's x, y, z (m/s²) at true time t.
  using Stimulus = std::function<Eigen::Vector3d(double t_s)>;

  Adxl35xModel(const SimulatedClock& clock, Stimulus stimulus, const Adxl35xModelSpec& spec);

  hal::Status transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) override;
  void run_until_us(hal::TimeUs t_us) override;
  SimulatedIrqLine& int1() { return int1_; }

  // Faults.
  void set_id(std::uint8_t reg, std::uint8_t value) { id_override_[reg] = value; }  // reg 0..2
  void set_absent(bool absent) { absent_ = absent; }                                // nothing answers: MISO reads 0xFF
  void fail_transfers(int n) { fail_transfers_ += n; }                              // the next n transfers fail
  void set_bus_broken(bool broken) { bus_broken_ = broken; }
  void freeze_output(bool frozen) { frozen_ = frozen; }  // outputs repeat: stuck data
  void power_glitch();                                   // the chip resets itself
  void set_self_test_scale(double s) { st_scale_ = s; }
  void set_temperature_c(double c) { spec_.temperature_c = c; }

  // Introspection.
  std::uint8_t reg(std::uint8_t address) const { return regs_[address & 0x3F]; }
  int fifo_entries() const { return static_cast<int>(fifo_.size()); }
  double group_delay_samples() const { return chain_.group_delay_samples(); }

 private:
  void reset_registers();
  DecimationChain::Values input_g(double t_s) const;  // the filter's input: stimulus plus self-test
  void make_sample(const DecimationChain::Values& input_average, double t1_s);
  void update_int1(double t_s);
  std::uint8_t read_register(std::uint8_t address);
  void write_register(std::uint8_t address, std::uint8_t value);
  bool measuring() const { return !(regs_[0x2D] & 0x01); }
  double lsb_per_g() const;

  const SimulatedClock& clock_;
  Stimulus stimulus_;
  Adxl35xModelSpec spec_;
  ChipOscillator osc_;
  DecimationChain chain_;
  RunningIntegral integral_;
  SimulatedIrqLine int1_;
  std::mt19937_64 rng_;
  std::array<std::uint8_t, 64> regs_{};
  std::array<std::int32_t, 3> data_{};            // latest raw 20-bit words
  std::deque<std::array<std::uint8_t, 3>> fifo_;  // entries of 3 bytes
  int fifo_byte_ = 0;                             // bytes of the front entry already read
  std::array<int, 3> id_override_{-1, -1, -1};
  double st_scale_ = 1.0;
  bool absent_ = false, bus_broken_ = false, frozen_ = false, was_measuring_ = false;
  int fail_transfers_ = 0;
};

}  // namespace hins::sim
