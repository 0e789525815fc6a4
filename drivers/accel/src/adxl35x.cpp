#include "hins/drivers/adxl35x.hpp"

#include "hins/drivers/adxl35x_registers.hpp"

namespace hins::drivers {

namespace reg = adxl35x;

namespace {
constexpr double kG = 9.80665;  // the g of the data sheet's LSB/g
constexpr int kBurstSets = 8;   // x,y,z sets per SPI transfer: bounds the stack buffer

// One 20-bit two's-complement axis word, left-justified in 3 bytes.
std::int32_t word20(const std::uint8_t* p) {
  const std::int32_t u = (static_cast<std::int32_t>(p[0]) << 12) | (p[1] << 4) | (p[2] >> 4);
  return (u & 0x80000) ? u - 0x100000 : u;
}
}  // namespace

const char* to_string(Adxl35xVariant v) { return v == Adxl35xVariant::adxl355 ? "ADXL355" : "ADXL357"; }

const char* to_string(Adxl35xError e) {
  switch (e) {
    case Adxl35xError::none:
      return "ok";
    case Adxl35xError::spi:
      return "SPI transfer failed";
    case Adxl35xError::wrong_id:
      return "wrong device ID (not an ADXL355/ADXL357)";
    case Adxl35xError::config_mismatch:
      return "configuration register reads back wrong";
    case Adxl35xError::no_data:
      return "no data-ready";
    case Adxl35xError::self_test_failed:
      return "self-test response out of limits";
    case Adxl35xError::variant_mismatch:
      return "1 g at rest reads off by the ADXL355/357 ratio";
    case Adxl35xError::not_at_rest:
      return "self-test needs rest";
  }
  return "unknown";
}

Adxl35xScale scale_of(Adxl35xVariant v, std::uint8_t range_code) {
  const int i = (range_code < 1 || range_code > 3) ? 0 : range_code - 1;
  // ADXL355: 3.9 / 7.8 / 15.6 µg/LSB; ADXL357: 19.5 / 39 / 78 µg/LSB.
  constexpr Adxl35xScale k355[3] = {{2.0, 256000.0}, {4.0, 128000.0}, {8.0, 64000.0}};
  constexpr Adxl35xScale k357[3] = {{10.0, 51200.0}, {20.0, 25600.0}, {40.0, 12800.0}};
  return v == Adxl35xVariant::adxl355 ? k355[i] : k357[i];
}

hal::Status Adxl35x::read(std::uint8_t address, std::uint8_t* data, int n) {
  std::uint8_t buf[33] = {};
  if (n > 32) return hal::Status::invalid_arg;
  buf[0] = static_cast<std::uint8_t>((address << 1) | 1);
  const hal::Status s = spi_.transfer(buf, buf, static_cast<std::size_t>(n + 1));
  for (int i = 0; i < n; ++i) data[i] = buf[i + 1];
  return s;
}

hal::Status Adxl35x::write(std::uint8_t address, std::uint8_t value) {
  std::uint8_t buf[2] = {static_cast<std::uint8_t>(address << 1), value};
  return spi_.transfer(buf, buf, 2);
}

void Adxl35x::wait_us(std::int64_t us) const {
  const hal::TimeUs t0 = clock_.now_us();
  while (clock_.now_us() - t0 < us) {
  }
}

Adxl35xCheck Adxl35x::init(const Adxl35xConfig& cfg) {
  cfg_ = cfg;
  Adxl35xCheck c;
  std::uint8_t id[3] = {};
  if ((c.spi = read(reg::DEVID_AD, id, 3)) != hal::Status::ok) {
    c.error = Adxl35xError::spi;
    return c;
  }
  const std::uint8_t expected[3] = {reg::kDevIdAd, reg::kDevIdMst, reg::kPartId};
  for (std::uint8_t i = 0; i < 3; ++i) {
    if (id[i] != expected[i])
      return {Adxl35xError::wrong_id, static_cast<std::uint8_t>(reg::DEVID_AD + i), id[i], expected[i]};
  }
  // RESET: writing 0x52 is a power-on reset; the part is in standby with defaults afterwards.
  if ((c.spi = write(reg::RESET, reg::kResetCode)) != hal::Status::ok) {
    c.error = Adxl35xError::spi;
    return c;
  }
  wait_us(10000);
  c = reconfigure();
  if (!c.ok()) return c;
  wait_us(20000);  // the digital filters settle over a few output periods after leaving standby
  return c;
}

Adxl35xCheck Adxl35x::reconfigure() { return write_configuration(); }

Adxl35xCheck Adxl35x::write_configuration() {
  Adxl35xCheck c;
  struct Setting {
    std::uint8_t address, value;
  };
  // POWER_CTL last: the filter and range settings are written in standby.
  const Setting settings[] = {
      {reg::FILTER, reg::FILTER_HPF_OFF_ODR_1000},
      {reg::FIFO_SAMPLES, static_cast<std::uint8_t>(3 * cfg_.watermark)},
      {reg::INT_MAP, reg::INT_MAP_FULL_EN1},
      {reg::SYNC, 0x00},  // internal clock, no external synchronisation
      {reg::RANGE, static_cast<std::uint8_t>(reg::RANGE_INT_POL_HIGH | (cfg_.range_code & 0x03))},
      {reg::POWER_CTL, reg::POWER_MEASURE},
  };
  for (const Setting& s : settings) {
    if ((c.spi = write(s.address, s.value)) != hal::Status::ok) {
      c.error = Adxl35xError::spi;
      return c;
    }
  }
  std::uint8_t v[6] = {};
  if ((c.spi = read(reg::FILTER, v, 6)) != hal::Status::ok) {
    c.error = Adxl35xError::spi;
    return c;
  }
  for (int i = 0; i < 6; ++i) {
    if (v[i] != settings[i].value) return {Adxl35xError::config_mismatch, settings[i].address, v[i], settings[i].value};
  }
  return c;
}

hal::Status Adxl35x::check_reset(bool& was_reset) {
  std::uint8_t v[6] = {};
  const hal::Status s = read(reg::FILTER, v, 6);
  const std::uint8_t expected[6] = {reg::FILTER_HPF_OFF_ODR_1000,
                                    static_cast<std::uint8_t>(3 * cfg_.watermark),
                                    reg::INT_MAP_FULL_EN1,
                                    0x00,
                                    static_cast<std::uint8_t>(reg::RANGE_INT_POL_HIGH | (cfg_.range_code & 0x03)),
                                    reg::POWER_MEASURE};
  was_reset = false;
  for (int i = 0; i < 6 && s == hal::Status::ok; ++i) was_reset = was_reset || v[i] != expected[i];
  return s;
}

hal::Status Adxl35x::read_temperature(double& celsius) {
  std::uint8_t b[2] = {};
  const hal::Status s = read(reg::TEMP2, b, 2);
  const int raw = ((b[0] & 0x0F) << 8) | b[1];
  if (s == hal::Status::ok) celsius = reg::kTempInterceptC + (raw - reg::kTempInterceptLsb) / reg::kTempSlopeLsbPerC;
  return s;
}

// The FIFO has no flush command: read it empty and discard, then clear FIFO_OVR (STATUS read).
hal::Status Adxl35x::flush_fifo() {
  std::uint8_t entries = 0, status = 0;
  hal::Status s = read(reg::FIFO_ENTRIES, &entries, 1);
  std::uint8_t buf[1 + 3 * reg::kFifoEntries] = {};
  buf[0] = static_cast<std::uint8_t>((reg::FIFO_DATA << 1) | 1);
  const int n = (entries & 0x7F) < reg::kFifoEntries ? (entries & 0x7F) : reg::kFifoEntries;
  if (s == hal::Status::ok && n > 0) s = spi_.transfer(buf, buf, static_cast<std::size_t>(1 + 3 * n));
  if (s == hal::Status::ok) s = read(reg::STATUS, &status, 1);
  return s;
}

AccelDrain Adxl35x::drain_fifo(AccelSampleSink& sink) {
  AccelDrain d;
  std::uint8_t head[2] = {};  // STATUS, FIFO_ENTRIES
  if ((d.spi = read(reg::STATUS, head, 2)) != hal::Status::ok) return d;
  if (head[0] & reg::STATUS_FIFO_OVR) {
    d.overflow = true;
    return d;
  }
  const int sets = (head[1] & 0x7F) / 3;
  const Adxl35xScale sc = scale_of(cfg_.variant, cfg_.range_code);
  const auto full_scale = static_cast<std::int32_t>(sc.full_scale_g * sc.lsb_per_g);
  std::uint8_t buf[1 + kBurstSets * 9];
  for (int done = 0; done < sets;) {
    const int n = sets - done < kBurstSets ? sets - done : kBurstSets;
    for (auto& x : buf) x = 0;
    buf[0] = static_cast<std::uint8_t>((reg::FIFO_DATA << 1) | 1);
    if ((d.spi = spi_.transfer(buf, buf, static_cast<std::size_t>(1 + 9 * n))) != hal::Status::ok) return d;
    for (int k = 0; k < n; ++k) {
      AccelSample s;
      for (int i = 0; i < 3; ++i) {
        const std::uint8_t* p = buf + 1 + 9 * k + 3 * i;
        const bool marker = p[2] & reg::ENTRY_X_MARKER;
        if ((p[2] & reg::ENTRY_EMPTY) || marker != (i == 0)) {
          d.invalid = true;
          return d;
        }
        const std::int32_t raw = word20(p);
        s.mps2[i] = raw / sc.lsb_per_g * kG;
        if (raw >= full_scale || raw <= -full_scale) s.saturated_axes = static_cast<std::uint8_t>(s.saturated_axes | (1u << i));
      }
      sink.take(s);
      ++d.samples;
    }
    done += n;
  }
  return d;
}

}  // namespace hins::drivers
