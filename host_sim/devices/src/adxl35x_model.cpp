#include "hins/sim/allocation_counter.hpp"
#include "hins/sim/adxl35x_model.hpp"

#include <algorithm>
#include <cmath>

#include "hins/drivers/adxl35x.hpp"

namespace hins::sim {

namespace {
constexpr double kG = 9.80665;
// Register addresses (ADXL354/ADXL355 Rev. D "Register Map"); the model keeps its own copy of
// the map so that a wrong address in the driver shows up as a failing test.
constexpr std::uint8_t kStatus = 0x04, kFifoEntries = 0x05, kTemp2 = 0x06, kTemp1 = 0x07, kXData3 = 0x08,
                       kZData1 = 0x10, kFifoData = 0x11, kFilter = 0x28, kFifoSamples = 0x29, kIntMap = 0x2A,
                       kRange = 0x2C, kPowerCtl = 0x2D, kSelfTest = 0x2E, kReset = 0x2F;
constexpr int kFifoCapacity = 96;
// Decimation stand-in with a flat pass band (half-band [−1 9 9 −1]/16): 2.0 samples of delay,
// the number the driver compensates (one source: the driver's constant, checked here).
constexpr std::array<double, 4> kTaps = {-1.0 / 16, 9.0 / 16, 9.0 / 16, -1.0 / 16};
static_assert(0.5 + 0.5 * (kTaps.size() - 1) == drivers::Adxl35x::kGroupDelaySamples,
              "the ADXL35x model's filter delay must be the one the driver compensates");
}  // namespace

Adxl35xModel::Adxl35xModel(const SimulatedClock& clock, Stimulus stimulus, const Adxl35xModelSpec& spec)
    : clock_(clock),
      stimulus_(std::move(stimulus)),
      spec_(spec),
      osc_(spec.oscillator),
      chain_({kTaps.begin(), kTaps.end()}),
      integral_(0.0),
      int1_(clock, *this, spec.irq),
      rng_(spec.seed) {
  reset_registers();
  integral_ = RunningIntegral(osc_.next_tick_s() - osc_.period_at(osc_.next_tick_s()));
}

void Adxl35xModel::reset_registers() {
  regs_.fill(0);
  regs_[0x00] = 0xAD;
  regs_[0x01] = 0x1D;
  regs_[0x02] = 0xED;
  regs_[0x03] = 0x01;
  regs_[0x27] = 0x01;
  regs_[kFifoSamples] = 0x60;
  regs_[kRange] = 0x81;
  regs_[kPowerCtl] = 0x01;  // standby
  fifo_.clear();
  fifo_byte_ = 0;
  data_ = {};
  was_measuring_ = false;
  osc_.set_nominal_period(1.0 / 4000.0);  // FILTER = 0: ODR 4000 Hz
  update_int1(clock_.peek_us() * 1e-6);
}

void Adxl35xModel::power_glitch() {
  run_until_us(clock_.peek_us());
  reset_registers();
}

double Adxl35xModel::lsb_per_g() const {
  const int code = std::max(1, regs_[kRange] & 0x03);
  const double lsb355[3] = {256000.0, 128000.0, 64000.0}, lsb357[3] = {51200.0, 25600.0, 12800.0};
  return spec_.adxl357 ? lsb357[code - 1] : lsb355[code - 1];
}

void Adxl35xModel::update_int1(double t_s) {
  const bool active = (regs_[kIntMap] & 0x02) && static_cast<int>(fifo_.size()) >= regs_[kFifoSamples];
  const bool active_high = regs_[kRange] & 0x40;
  int1_.drive(t_s, active_high ? active : !active);
}

DecimationChain::Values Adxl35xModel::input_g(double t_s) const {
  const bool self_test = (regs_[kSelfTest] & 0x03) == 0x03;
  const Eigen::Vector3d f = stimulus_(t_s) / kG;
  DecimationChain::Values v{};
  for (int k = 0; k < 3; ++k) v[k] = f[k] + (self_test ? st_scale_ * spec_.self_test_g[k] : 0.0);
  return v;
}

void Adxl35xModel::run_until_us(hal::TimeUs t_us) {
  const double t_s = static_cast<double>(t_us) * 1e-6;
  auto input = [this](double t) { return input_g(t); };
  while (osc_.next_tick_s() <= t_s) {
    const double t1 = osc_.next_tick_s();
    integral_.integrate_to(input, t1);
    const DecimationChain::Values average = integral_.take();
    if (measuring()) make_sample(average, t1);
    was_measuring_ = measuring();
    osc_.advance();
  }
  integral_.integrate_to(input, t_s);
}

void Adxl35xModel::make_sample(const DecimationChain::Values& input_average, double t1_s) {
  if (!was_measuring_) chain_.reset();
  const DecimationChain::Values y = chain_.push(input_average);
  const double odr = 1.0 / osc_.spec().nominal_period_s;
  const double density =
      spec_.noise_density_g_rthz >= 0 ? spec_.noise_density_g_rthz : (spec_.adxl357 ? 80e-6 : 22.5e-6);
  std::normal_distribution<double> noise(0.0, density * std::sqrt(0.39 * odr));  // LPF at ODR/4
  const double lsb = lsb_per_g();
  const std::array<double, 3> full_scale_g_by_code355 = {2.0, 4.0, 8.0}, full_scale_g_by_code357 = {10.0, 20.0, 40.0};
  const int code = std::max(1, regs_[kRange] & 0x03);
  const double fs_g = spec_.adxl357 ? full_scale_g_by_code357[code - 1] : full_scale_g_by_code355[code - 1];
  const auto fs_code = static_cast<std::int32_t>(std::min(fs_g * lsb, 524287.0));
  if (!frozen_) {
    for (int k = 0; k < 3; ++k) {
      const double g = y[k] + (spec_.noise ? noise(rng_) : 0.0);
      data_[k] = std::clamp(static_cast<std::int32_t>(std::lround(g * lsb)), -fs_code, fs_code);
    }
  }
  regs_[kStatus] |= 0x01;  // DATA_RDY
  if (static_cast<int>(fifo_.size()) + 3 > kFifoCapacity) {
    // Overrun: the oldest set is lost and FIFO_OVR latches until STATUS is read.
    fifo_.erase(fifo_.begin(), fifo_.begin() + 3);
    fifo_byte_ = 0;
    regs_[kStatus] |= 0x04;
  }
  for (int k = 0; k < 3; ++k) {
    const std::int32_t v = data_[k];
    fifo_.push_back({static_cast<std::uint8_t>((v >> 12) & 0xFF), static_cast<std::uint8_t>((v >> 4) & 0xFF),
                     static_cast<std::uint8_t>(((v & 0x0F) << 4) | (k == 0 ? 0x01 : 0x00))});
  }
  update_int1(t1_s);
}

std::uint8_t Adxl35xModel::read_register(std::uint8_t a) {
  if (a <= 0x02 && id_override_[a] >= 0) return static_cast<std::uint8_t>(id_override_[a]);
  if (a == kStatus) {
    std::uint8_t s = regs_[kStatus] & 0x05;
    if (static_cast<int>(fifo_.size()) >= regs_[kFifoSamples]) s |= 0x02;  // FIFO_FULL (watermark)
    regs_[kStatus] &= static_cast<std::uint8_t>(~0x05);                    // DATA_RDY, FIFO_OVR clear on read
    return s;
  }
  if (a == kFifoEntries) return static_cast<std::uint8_t>(fifo_.size());
  if (a == kTemp2 || a == kTemp1) {
    const auto raw = static_cast<int>(std::lround(1885.0 - 9.05 * (spec_.temperature_c - 25.0)));
    return static_cast<std::uint8_t>(a == kTemp2 ? (raw >> 8) & 0x0F : raw & 0xFF);
  }
  if (a >= kXData3 && a <= kZData1) {
    const std::int32_t v = data_[(a - kXData3) / 3];
    const int byte = (a - kXData3) % 3;
    return static_cast<std::uint8_t>(byte == 0 ? (v >> 12) & 0xFF : byte == 1 ? (v >> 4) & 0xFF : (v & 0x0F) << 4);
  }
  if (a == kFifoData) {
    if (fifo_.empty()) return fifo_byte_++ % 3 == 2 ? 0x02 : 0x00;  // empty indicator in byte 3
    const std::uint8_t b = fifo_.front()[fifo_byte_++];
    if (fifo_byte_ == 3) {
      fifo_.pop_front();
      fifo_byte_ = 0;
      update_int1(clock_.peek_us() * 1e-6);
    }
    return b;
  }
  return regs_[a & 0x3F];
}

void Adxl35xModel::write_register(std::uint8_t a, std::uint8_t v) {
  if (a == kReset) {
    if (v == 0x52) reset_registers();
    return;
  }
  if (a < 0x1E || a > kSelfTest) return;  // read-only
  regs_[a] = v;
  if (a == kFilter) osc_.set_nominal_period(std::ldexp(1.0 / 4000.0, v & 0x0F));  // ODR = 4000 / 2^n
  update_int1(clock_.peek_us() * 1e-6);
}

hal::Status Adxl35xModel::transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) {
  const NotCountedScope simulated_hardware;  // its allocations are not the firmware's
  if (len == 0) return hal::Status::invalid_arg;
  if (bus_broken_ || fail_transfers_ > 0) {
    if (fail_transfers_ > 0) --fail_transfers_;
    return hal::Status::io_error;
  }
  if (absent_) {
    std::fill(rx, rx + len, 0xFF);
    return hal::Status::ok;
  }
  run_until_us(clock_.peek_us());
  auto a = static_cast<std::uint8_t>(tx[0] >> 1);
  const bool is_read = tx[0] & 0x01;
  rx[0] = 0;
  for (std::size_t i = 1; i < len; ++i) {
    if (is_read) {
      rx[i] = read_register(a);
    } else {
      write_register(a, tx[i]);
      rx[i] = 0;
    }
    if (a != kFifoData) a = static_cast<std::uint8_t>((a + 1) & 0x3F);
  }
  return hal::Status::ok;
}

}  // namespace hins::sim
