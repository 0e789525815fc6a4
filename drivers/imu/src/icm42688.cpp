#include "hins/drivers/icm42688.hpp"

#include "hins/drivers/icm42688_registers.hpp"

namespace hins::drivers {

namespace reg = icm42688;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kG = 9.80665;    // the g of the datasheet's LSB/g
constexpr int kBurstPackets = 8;  // packets per SPI transfer: bounds the stack buffer

std::int32_t be16(const std::uint8_t* p) { return static_cast<std::int16_t>((p[0] << 8) | p[1]); }
// 20-bit word of a high-resolution packet: [19:12], [11:4] and the 4-bit extension (§6.1).
std::int32_t be20(const std::uint8_t* p, std::uint8_t low4) {
  const std::int32_t u = (static_cast<std::int32_t>(p[0]) << 12) | (p[1] << 4) | (low4 & 0x0F);
  return (u & 0x80000) ? u - 0x100000 : u;
}
bool at_limit(std::int32_t v, std::int32_t max) { return v >= max || v <= -max; }

void flag_saturated(ImuSample& s, int axis, bool gyro, bool accel) {
  const unsigned bits = (gyro ? 1u << axis : 0u) | (accel ? 1u << (3 + axis) : 0u);
  s.saturated_axes = static_cast<std::uint8_t>(s.saturated_axes | bits);
}
}  // namespace

const char* to_string(Icm42688Error e) {
  switch (e) {
    case Icm42688Error::none:
      return "ok";
    case Icm42688Error::spi:
      return "SPI transfer failed";
    case Icm42688Error::wrong_id:
      return "wrong WHO_AM_I (not an ICM-42688-P)";
    case Icm42688Error::no_reset_done:
      return "soft reset not confirmed";
    case Icm42688Error::config_mismatch:
      return "configuration register reads back wrong";
    case Icm42688Error::no_data:
      return "no data-ready";
    case Icm42688Error::self_test_failed:
      return "self-test response out of limits";
    case Icm42688Error::not_at_rest:
      return "self-test needs rest";
  }
  return "unknown";
}

hal::Status Icm42688::read(std::uint8_t address, std::uint8_t* data, int n) {
  std::uint8_t buf[33] = {};
  if (n > 32) return hal::Status::invalid_arg;
  buf[0] = static_cast<std::uint8_t>(reg::kReadFlag | address);
  const hal::Status s = spi_.transfer(buf, buf, static_cast<std::size_t>(n + 1));
  for (int i = 0; i < n; ++i) data[i] = buf[i + 1];
  return s;
}

hal::Status Icm42688::write(std::uint8_t address, std::uint8_t value) {
  std::uint8_t buf[2] = {static_cast<std::uint8_t>(address & 0x7F), value};
  return spi_.transfer(buf, buf, 2);
}

void Icm42688::wait_us(std::int64_t us) const {
  const hal::TimeUs t0 = clock_.now_us();
  while (clock_.now_us() - t0 < us) {
  }
}

Icm42688Check Icm42688::init(const Icm42688Config& cfg) {
  cfg_ = cfg;
  Icm42688Check c;
  std::uint8_t v = 0;
  // Identify before touching anything: a wrong chip on this chip select must not be reset.
  if ((c.spi = write(reg::REG_BANK_SEL, 0)) != hal::Status::ok ||
      (c.spi = read(reg::WHO_AM_I, &v, 1)) != hal::Status::ok) {
    c.error = Icm42688Error::spi;
    return c;
  }
  if (v != reg::kWhoAmIValue) return {Icm42688Error::wrong_id, reg::WHO_AM_I, v, reg::kWhoAmIValue};
  // DEVICE_CONFIG register description: wait 1 ms after a soft reset before any other access.
  if ((c.spi = write(reg::DEVICE_CONFIG, reg::SOFT_RESET)) != hal::Status::ok) {
    c.error = Icm42688Error::spi;
    return c;
  }
  wait_us(1000);
  if ((c.spi = read(reg::INT_STATUS, &v, 1)) != hal::Status::ok) {
    c.error = Icm42688Error::spi;
    return c;
  }
  if (!(v & reg::INT_STATUS_RESET_DONE))
    return {Icm42688Error::no_reset_done, reg::INT_STATUS, v, reg::INT_STATUS_RESET_DONE};
  c = reconfigure();
  if (!c.ok()) return c;
  // Gyro start-up time (§3.1 specifications, tens of ms) plus margin before data is trusted.
  wait_us(50000);
  return c;
}

Icm42688Check Icm42688::reconfigure() {
  Icm42688Check c = write_configuration();
  if (!c.ok()) return c;
  // Sensors on last: the PWR_MGMT0 description forbids register writes for 200 µs after it.
  if ((c.spi = write(reg::PWR_MGMT0, reg::PWR_GYRO_ACCEL_LN)) != hal::Status::ok) c.error = Icm42688Error::spi;
  return c;
}

Icm42688Check Icm42688::write_configuration() {
  Icm42688Check c;
  std::uint8_t gyro1 = 0, accel1 = 0;
  if ((c.spi = write(reg::REG_BANK_SEL, 0)) != hal::Status::ok ||
      (c.spi = read(reg::GYRO_CONFIG1, &gyro1, 1)) != hal::Status::ok ||
      (c.spi = read(reg::ACCEL_CONFIG1, &accel1, 1)) != hal::Status::ok) {
    c.error = Icm42688Error::spi;
    return c;
  }
  const auto wm = static_cast<unsigned>(cfg_.watermark);
  struct Setting {
    std::uint8_t address, value;
  };
  const Setting settings[] = {
      {reg::INTF_CONFIG0, reg::INTF_CONFIG0_VALUE},
      {reg::GYRO_CONFIG0, static_cast<std::uint8_t>(reg::GYRO_FS_2000DPS | reg::ODR_1KHZ)},
      {reg::ACCEL_CONFIG0, static_cast<std::uint8_t>(reg::ACCEL_FS_16G | reg::ODR_1KHZ)},
      // UI filters 1st order (least delay); the other bits of these registers keep their reset
      // values (reserved bits must not change).
      {reg::GYRO_CONFIG1, static_cast<std::uint8_t>(gyro1 & ~0x0C)},
      {reg::ACCEL_CONFIG1, static_cast<std::uint8_t>(accel1 & ~0x18)},
      {reg::GYRO_ACCEL_CONFIG0, 0x11},  // both UI filters at bandwidth index 1: max(400, ODR)/4
      {reg::FIFO_CONFIG1,
       static_cast<std::uint8_t>((cfg_.hires_fifo ? reg::FIFO_HIRES_EN : 0) | reg::FIFO_TEMP_GYRO_ACCEL_EN)},
      {reg::FIFO_CONFIG2, static_cast<std::uint8_t>(wm & 0xFF)},
      {reg::FIFO_CONFIG3, static_cast<std::uint8_t>((wm >> 8) & 0x0F)},
      {reg::INT_CONFIG, reg::INT1_PULSED_PUSH_PULL_HIGH},
      {reg::INT_CONFIG1, reg::INT_CONFIG1_VALUE},
      {reg::INT_SOURCE0, reg::FIFO_THS_INT1_EN},
      {reg::FIFO_CONFIG, reg::FIFO_MODE_STREAM},
  };
  for (const Setting& s : settings) {
    if ((c.spi = write(s.address, s.value)) != hal::Status::ok) {
      c.error = Icm42688Error::spi;
      return c;
    }
  }
  for (const Setting& s : settings) {
    std::uint8_t v = 0;
    if ((c.spi = read(s.address, &v, 1)) != hal::Status::ok) {
      c.error = Icm42688Error::spi;
      return c;
    }
    if (v != s.value) return {Icm42688Error::config_mismatch, s.address, v, s.value};
  }
  return c;
}

// The lost-packet counter is read back after the flush as the baseline a drain compares with:
// whether the chip clears it on the flush, on a read, or never, a change means packets were
// lost since, and every loss leads to another flush.
hal::Status Icm42688::flush_fifo() {
  hal::Status s = write(reg::SIGNAL_PATH_RESET, reg::FIFO_FLUSH);
  std::uint8_t b[2] = {};
  if (s == hal::Status::ok) s = read(reg::FIFO_LOST_PKT0, b, 2);
  if (s == hal::Status::ok) lost_baseline_ = static_cast<std::uint16_t>(b[0] | (b[1] << 8));
  return s;
}

hal::Status Icm42688::check_reset(bool& was_reset) {
  std::uint8_t v = 0;
  const hal::Status s = read(reg::INT_STATUS, &v, 1);
  was_reset = s == hal::Status::ok && (v & reg::INT_STATUS_RESET_DONE);
  return s;
}

hal::Status Icm42688::read_temperature(double& celsius) {
  std::uint8_t b[2] = {};
  const hal::Status s = read(reg::TEMP_DATA1, b, 2);
  if (s == hal::Status::ok) celsius = be16(b) / reg::kTempLsbPerC + reg::kTempOffsetC;
  return s;
}

FifoDrain Icm42688::drain_fifo(ImuSampleSink& sink) {
  FifoDrain d;
  std::uint8_t b[2] = {};
  if ((d.spi = read(reg::FIFO_COUNTH, b, 2)) != hal::Status::ok) return d;
  const int records = (b[0] << 8) | b[1];
  if ((d.spi = read(reg::FIFO_LOST_PKT0, b, 2)) != hal::Status::ok) return d;
  if (static_cast<std::uint16_t>(b[0] | (b[1] << 8)) != lost_baseline_) {
    d.overflow = true;
    return d;
  }
  const int size = cfg_.hires_fifo ? reg::kPacket4Bytes : reg::kPacket3Bytes;
  const std::uint8_t header = cfg_.hires_fifo ? reg::HEADER_PACKET4 : reg::HEADER_PACKET3;
  std::uint8_t buf[1 + kBurstPackets * reg::kPacket4Bytes];
  for (int done = 0; done < records;) {
    const int n = records - done < kBurstPackets ? records - done : kBurstPackets;
    for (auto& x : buf) x = 0;
    buf[0] = reg::kReadFlag | reg::FIFO_DATA;
    if ((d.spi = spi_.transfer(buf, buf, static_cast<std::size_t>(1 + n * size))) != hal::Status::ok) return d;
    for (int k = 0; k < n; ++k) {
      const std::uint8_t* p = buf + 1 + k * size;
      if (p[0] != header) {
        d.invalid = true;
        return d;
      }
      ImuSample s;
      std::int32_t a[3], g[3];
      if (cfg_.hires_fifo) {
        for (int i = 0; i < 3; ++i) {
          a[i] = be20(p + 1 + 2 * i, p[17 + i] >> 4);
          g[i] = be20(p + 7 + 2 * i, p[17 + i]);
          if (a[i] == reg::kInvalid20 || g[i] == reg::kInvalid20) d.invalid = true;
          s.accel_mps2[i] = (a[i] >> 2) / reg::kAccelLsbPerG18 * kG;
          s.gyro_radps[i] = (g[i] >> 1) / reg::kGyroLsbPerDps19 * kRadPerDeg;
          flag_saturated(s, i, at_limit(g[i] >> 1, (1 << 18) - 1), at_limit(a[i] >> 2, (1 << 17) - 1));
        }
        s.temperature_c = be16(p + 13) / reg::kTempLsbPerC + reg::kTempOffsetC;
      } else {
        for (int i = 0; i < 3; ++i) {
          a[i] = be16(p + 1 + 2 * i);
          g[i] = be16(p + 7 + 2 * i);
          if (a[i] == -32768 || g[i] == -32768) d.invalid = true;
          s.accel_mps2[i] = a[i] / reg::kAccelLsbPerG16 * kG;
          s.gyro_radps[i] = g[i] / reg::kGyroLsbPerDps16 * kRadPerDeg;
          flag_saturated(s, i, at_limit(g[i], 32767), at_limit(a[i], 32767));
        }
        s.temperature_c = static_cast<std::int8_t>(p[13]) / reg::kFifoTemp8LsbPerC + reg::kTempOffsetC;
      }
      if (d.invalid) return d;
      sink.take(s);
      ++d.samples;
    }
    done += n;
  }
  return d;
}

}  // namespace hins::drivers
