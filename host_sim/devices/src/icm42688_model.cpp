#include "hins/sim/allocation_counter.hpp"
#include "hins/sim/icm42688_model.hpp"

#include <algorithm>
#include <cmath>

#include "hins/drivers/icm42688.hpp"

namespace hins::sim {

namespace {
constexpr double kG = 9.80665;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
// Bank 0 addresses (DS-000347 register map), the model's own reading of it.
constexpr std::uint8_t kDeviceConfig = 0x11, kIntConfig = 0x14, kFifoConfig = 0x16, kTempData1 = 0x1D,
                       kGyroDataZ0 = 0x2A, kIntStatus = 0x2D, kFifoCountH = 0x2E, kFifoCountL = 0x2F, kFifoData = 0x30,
                       kSignalPathReset = 0x4B, kIntfConfig0 = 0x4C, kPwrMgmt0 = 0x4E, kGyroConfig0 = 0x4F,
                       kAccelConfig0 = 0x50, kFifoConfig1 = 0x5F, kFifoConfig2 = 0x60, kFifoConfig3 = 0x61,
                       kIntConfig1 = 0x64, kIntSource0 = 0x65, kFifoLostPkt0 = 0x6C, kFifoLostPkt1 = 0x6D,
                       kSelfTestConfig = 0x70, kWhoAmI = 0x75, kBankSel = 0x76;
constexpr int kFifoCapacityBytes = 2048;
// Decimation stand-in ([1 2 1]/4 after the interval average): 1.5 samples of delay, the
// number the driver compensates (one source: the driver's constant, checked here).
constexpr std::array<double, 3> kTaps = {0.25, 0.5, 0.25};
static_assert(0.5 + 0.5 * (kTaps.size() - 1) == drivers::Icm42688::kGroupDelaySamples,
              "the ICM-42688-P model's filter delay must be the one the driver compensates");

double odr_hz(std::uint8_t code) {
  constexpr double kOdr[16] = {1000, 32000, 16000, 8000, 4000, 2000,  1000,   200,
                               100,  50,    25,    12.5, 6.25, 3.125, 1.5625, 500};
  return kOdr[code & 0x0F];
}
std::int32_t quantise(double v, double lsb_per_unit, std::int32_t limit) {
  return std::clamp(static_cast<std::int32_t>(std::lround(v * lsb_per_unit)), -limit, limit);
}
}  // namespace

Icm42688Model::Icm42688Model(const SimulatedClock& clock, Stimulus stimulus, const Icm42688ModelSpec& spec)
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

void Icm42688Model::reset_registers() {
  for (auto& b : banks_) b.fill(0);
  const std::pair<std::uint8_t, std::uint8_t> defaults[] = {
      {0x13, 0x05}, {kIntfConfig0, 0x30}, {0x4D, 0x91}, {kGyroConfig0, 0x06}, {kAccelConfig0, 0x06}, {0x51, 0x16},
      {0x52, 0x11}, {0x53, 0x0D},         {0x54, 0x23}, {kIntConfig1, 0x10},  {kIntSource0, 0x10}};
  for (const auto& [a, v] : defaults) r0(a) = v;
  for (int i = 0; i < 3; ++i) {
    banks_[1][0x5F + i] = spec_.gyro_st_code[i];
    banks_[2][0x3B + i] = spec_.accel_st_code[i];
  }
  fifo_.clear();
  fifo_bytes_ = 0;
  lost_packets_ = 0;
  data_ = {};
  int_status_ = 0x10;  // RESET_DONE
  was_on_ = false;
  osc_.set_nominal_period(1.0 / odr_hz(r0(kGyroConfig0)));
  int1_.drive(clock_.peek_us() * 1e-6, true);  // active low after reset: idles high
}

void Icm42688Model::power_glitch() {
  run_until_us(clock_.peek_us());
  reset_registers();
}

int Icm42688Model::fifo_level() const {
  return (banks_[0][kIntfConfig0] & 0x40) ? static_cast<int>(fifo_.size()) : fifo_bytes_;
}

DecimationChain::Values Icm42688Model::input(double t_s) const {
  const std::uint8_t st = banks_[0][kSelfTestConfig];
  Eigen::Vector3d w, f;
  stimulus_(t_s, w, f);
  DecimationChain::Values v{};
  for (int k = 0; k < 3; ++k) {
    // Self-test response at the chip's trim code: 2620/2^(3 − FS_SEL) · 1.01^(code − 1) LSB,
    // i.e. 2620/131.072 dps and 2620/16384 g for code 1.
    const double g_st =
        (st & (1 << k)) ? st_scale_ * 2620.0 / 131.072 * std::pow(1.01, banks_[1][0x5F + k] - 1.0) : 0.0;
    const double a_st = ((st & (8 << k)) && (st & 0x40))
                            ? st_scale_ * 2620.0 / 16384.0 * std::pow(1.01, banks_[2][0x3B + k] - 1.0)
                            : 0.0;
    v[k] = w[k] * kDegPerRad + g_st;
    v[3 + k] = f[k] / kG + a_st;
  }
  return v;
}

void Icm42688Model::run_until_us(hal::TimeUs t_us) {
  const double t_s = static_cast<double>(t_us) * 1e-6;
  auto in = [this](double t) { return input(t); };
  while (osc_.next_tick_s() <= t_s) {
    const double t1 = osc_.next_tick_s();
    integral_.integrate_to(in, t1);
    const DecimationChain::Values average = integral_.take();
    if (sensors_on()) make_sample(average, t1);
    was_on_ = sensors_on();
    osc_.advance();
    ++ticks_;
  }
  integral_.integrate_to(in, t_s);
}

void Icm42688Model::make_sample(const DecimationChain::Values& input_average, double t1_s) {
  if (!was_on_) chain_.reset();
  DecimationChain::Values y = chain_.push(input_average);
  const double odr = 1.0 / osc_.spec().nominal_period_s;
  std::normal_distribution<double> gyro_noise(0.0, spec_.gyro_noise_dps_rthz * std::sqrt(0.39 * odr));
  std::normal_distribution<double> accel_noise(0.0, spec_.accel_noise_g_rthz * std::sqrt(0.39 * odr));
  for (int k = 0; k < 3 && spec_.noise; ++k) {
    y[k] += gyro_noise(rng_);
    y[3 + k] += accel_noise(rng_);
  }
  if (frozen_) y = last_y_;  // stuck: the output repeats
  last_y_ = y;
  const double gyro_fs = 2000.0 / (1 << (r0(kGyroConfig0) >> 5));
  const double accel_fs = 16.0 / (1 << ((r0(kAccelConfig0) >> 5) & 0x03));
  data_[0] = static_cast<std::int16_t>(quantise(spec_.temperature_c - 25.0, 132.48, 32767));
  for (int k = 0; k < 3; ++k) {
    data_[1 + k] = static_cast<std::int16_t>(quantise(y[3 + k], 32768.0 / accel_fs, 32767));
    data_[4 + k] = static_cast<std::int16_t>(quantise(y[k], 32768.0 / gyro_fs, 32767));
  }
  int_status_ |= 0x08;  // DATA_RDY
  if ((r0(kFifoConfig) >> 6) != 0 && (r0(kFifoConfig1) & 0x03)) push_packet(t1_s, y);
}

void Icm42688Model::push_packet(double t_s, const std::array<double, 6>& y) {
  const bool hires = r0(kFifoConfig1) & 0x10;
  std::deque<std::uint8_t> p;
  const auto tmst =
      static_cast<std::uint16_t>(static_cast<std::uint64_t>(ticks_ * osc_.spec().nominal_period_s * 1e6) & 0xFFFF);
  if (hires) {
    // 20-bit words at ±16 g / ±2000 dps: 18-bit accel (bits 1:0 = 0), 19-bit gyro (bit 0 = 0).
    std::int32_t a[3], g[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = 4 * quantise(y[3 + k], 8192.0, (1 << 17) - 1);
      g[k] = 2 * quantise(y[k], 262144.0 / 2000.0, (1 << 18) - 1);
    }
    const std::int32_t temp = quantise(spec_.temperature_c - 25.0, 132.48, 32767);
    p = {0x78};
    for (const std::int32_t* v : {a, g})
      for (int k = 0; k < 3; ++k) {
        p.push_back(static_cast<std::uint8_t>((v[k] >> 12) & 0xFF));
        p.push_back(static_cast<std::uint8_t>((v[k] >> 4) & 0xFF));
      }
    p.push_back(static_cast<std::uint8_t>((temp >> 8) & 0xFF));
    p.push_back(static_cast<std::uint8_t>(temp & 0xFF));
    p.push_back(static_cast<std::uint8_t>(tmst >> 8));
    p.push_back(static_cast<std::uint8_t>(tmst & 0xFF));
    for (int k = 0; k < 3; ++k) p.push_back(static_cast<std::uint8_t>(((a[k] & 0x0F) << 4) | (g[k] & 0x0F)));
  } else {
    p = {0x68};
    for (int k = 1; k <= 6; ++k) {
      const std::int16_t v = data_[k];
      p.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
      p.push_back(static_cast<std::uint8_t>(v & 0xFF));
    }
    p.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(quantise(spec_.temperature_c - 25.0, 2.07, 127))));
    p.push_back(static_cast<std::uint8_t>(tmst >> 8));
    p.push_back(static_cast<std::uint8_t>(tmst & 0xFF));
  }
  // Stream mode: a full FIFO loses its oldest packets and counts them (FIFO_LOST_PKT).
  while (!fifo_.empty() && fifo_bytes_ + static_cast<int>(p.size()) > kFifoCapacityBytes) {
    fifo_bytes_ -= static_cast<int>(fifo_.front().size());
    fifo_.pop_front();
    ++lost_packets_;
    int_status_ |= 0x02;  // FIFO_FULL
  }
  fifo_bytes_ += static_cast<int>(p.size());
  fifo_.push_back(std::move(p));
  // Watermark: with FIFO_WM_GT_TH = 0 the interrupt fires when the level becomes equal to it,
  // with 1 on every sample at or above it. INT1 is modelled in pulse mode.
  const int wm = ((r0(kFifoConfig3) & 0x0F) << 8) | r0(kFifoConfig2);
  const bool gt = r0(kFifoConfig1) & 0x20;
  const int level = fifo_level();
  if (wm > 0 && (gt ? level >= wm : level == wm)) {
    int_status_ |= 0x04;  // FIFO_THS
    if (r0(kIntSource0) & 0x04) {
      const bool active_high = r0(kIntConfig) & 0x01;
      const double width_s = (r0(kIntConfig1) & 0x40) ? 8e-6 : 100e-6;
      int1_.drive(t_s, active_high);
      int1_.drive(t_s + width_s, !active_high);
    }
  }
}

std::uint8_t Icm42688Model::read_register(std::uint8_t a) {
  if (a == kBankSel) return r0(kBankSel);
  const int bank = r0(kBankSel) & 0x07;
  if (bank != 0) return banks_[bank < 5 ? bank : 0][a];
  const bool big_endian_data = r0(kIntfConfig0) & 0x10, big_endian_count = r0(kIntfConfig0) & 0x20;
  switch (a) {
    case kIntStatus: {
      const std::uint8_t v = int_status_;
      int_status_ = 0;
      return v;
    }
    case kFifoCountH:
    case kFifoCountL: {
      const int level = fifo_level();
      const bool high = (a == kFifoCountH) == big_endian_count;
      return static_cast<std::uint8_t>(high ? (level >> 8) & 0xFF : level & 0xFF);
    }
    case kFifoData: {
      if (fifo_.empty()) return 0xFF;
      const std::uint8_t b = fifo_.front().front();
      fifo_.front().pop_front();
      --fifo_bytes_;
      if (fifo_.front().empty()) fifo_.pop_front();
      return b;
    }
    case kFifoLostPkt0:
      return static_cast<std::uint8_t>(lost_packets_ & 0xFF);
    case kFifoLostPkt1:
      return static_cast<std::uint8_t>(lost_packets_ >> 8);
    case kWhoAmI:
      return who_am_i_;
    default:
      break;
  }
  if (a >= kTempData1 && a <= kGyroDataZ0) {
    const std::int16_t v = data_[(a - kTempData1) / 2];
    const bool high = ((a - kTempData1) % 2 == 0) == big_endian_data;
    return static_cast<std::uint8_t>(high ? (v >> 8) & 0xFF : v & 0xFF);
  }
  return r0(a);
}

void Icm42688Model::write_register(std::uint8_t a, std::uint8_t v) {
  if (a == kBankSel) {
    r0(kBankSel) = v & 0x07;
    return;
  }
  const int bank = r0(kBankSel) & 0x07;
  if (bank != 0) {
    if (bank < 5) banks_[bank][a] = v;
    return;
  }
  if (a == kDeviceConfig) {
    if (v & 0x01) reset_registers();
    return;
  }
  if (a == kSignalPathReset) {
    if (v & 0x02) {  // FIFO_FLUSH
      fifo_.clear();
      fifo_bytes_ = 0;
      lost_packets_ = 0;
    }
    return;
  }
  if ((a >= kTempData1 && a <= 0x3F) || a == kFifoLostPkt0 || a == kFifoLostPkt1 || a == kWhoAmI) return;  // read-only
  r0(a) = v;
  if (a == kGyroConfig0) osc_.set_nominal_period(1.0 / odr_hz(v));
  if (a == kIntConfig) int1_.drive(clock_.peek_us() * 1e-6, !(v & 0x01));  // idle level
}

hal::Status Icm42688Model::transfer(const std::uint8_t* tx, std::uint8_t* rx, std::size_t len) {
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
  auto a = static_cast<std::uint8_t>(tx[0] & 0x7F);
  const bool is_read = tx[0] & 0x80;
  rx[0] = 0;
  for (std::size_t i = 1; i < len; ++i) {
    if (is_read) {
      rx[i] = read_register(a);
    } else {
      write_register(a, tx[i]);
      rx[i] = 0;
    }
    if (a != kFifoData) a = static_cast<std::uint8_t>((a + 1) & 0x7F);
  }
  return hal::Status::ok;
}

}  // namespace hins::sim
