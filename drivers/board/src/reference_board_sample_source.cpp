#include "hins/drivers/reference_board_sample_source.hpp"

namespace hins::drivers {

namespace rb = reference_board;

namespace {
constexpr std::uint32_t kTemperatureEveryCycles = 100;  // the arm chips' temperature, 1 Hz

sensing::ChipTiming imu_timing(const rb::Config& c) {
  return {Icm42688::kNominalPeriodUs, Icm42688::kGroupDelaySamples, c.watermark};
}
sensing::ChipTiming accel_timing(const rb::Config& c) {
  return {Adxl35x::kNominalPeriodUs, Adxl35x::kGroupDelaySamples, c.watermark};
}
hal::SpiDevice& spi_of(const ReferenceBoardSampleSource::Bus& b, int slot) {
  return *b.spi[rb::kChips[slot].chip_select];
}

// What a driver's start-up check says, into the chip's report.
template <class Check>
void record(ChipStartReport& r, const Check& c) {
  r.ok = c.ok();
  r.what = to_string(c.error);
  r.reg = c.reg;
  r.read = c.read;
  r.expected = c.expected;
  r.spi = c.spi;
}

// Chip axes to body axes by the board file's mounting.
void to_body(int slot, const double* chip, Eigen::Vector3d& body) {
  for (int k = 0; k < 3; ++k) {
    const rb::SignedAxis a = rb::kChips[slot].chip_axis_in_body[k];
    body[a.axis] = a.sign * chip[k];
  }
}

// The IMU's clipped chip axes (gyro 0..2, accel 3..5) as CycleSample::saturated body-axis bits.
std::uint32_t imu_saturated_in_body(std::uint8_t chip_axes) {
  std::uint32_t bits = 0;
  for (int k = 0; k < 3; ++k) {
    const int body = rb::kChips[rb::kImuSlot].chip_axis_in_body[k].axis;
    if (chip_axes & (1u << k)) bits |= sensing::saturated_gyro(body);
    if (chip_axes & (1u << (3 + k))) bits |= sensing::saturated_acc(body);
  }
  return bits;
}
}  // namespace

void ReferenceBoardSampleSource::FrontEndSink::take(const ImuSample& s) {
  const double v[6] = {s.gyro_radps[0], s.gyro_radps[1], s.gyro_radps[2],
                       s.accel_mps2[0], s.accel_mps2[1], s.accel_mps2[2]};
  slot_.front.push(v, s.saturated_axes);
  ++slot_.status.samples;
  if (s.saturated_axes) ++slot_.status.saturated_samples;
  slot_.status.temperature_c = s.temperature_c;
}

void ReferenceBoardSampleSource::FrontEndSink::take(const AccelSample& s) {
  slot_.front.push(s.mps2.data(), s.saturated_axes);
  ++slot_.status.samples;
  if (s.saturated_axes) ++slot_.status.saturated_samples;
}

ReferenceBoardSampleSource::ReferenceBoardSampleSource(const Bus& bus, const rb::Config& cfg)
    : bus_(bus),
      cfg_(cfg),
      imu_(spi_of(bus, 0), *bus.clock),
      accel_{{Adxl35x(spi_of(bus, 1), *bus.clock), Adxl35x(spi_of(bus, 2), *bus.clock),
              Adxl35x(spi_of(bus, 3), *bus.clock), Adxl35x(spi_of(bus, 4), *bus.clock),
              Adxl35x(spi_of(bus, 5), *bus.clock), Adxl35x(spi_of(bus, 6), *bus.clock)}},
      slots_{
          {Slot{sensing::ChipFrontEnd(6, imu_timing(cfg)), {}}, Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}},
           Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}}, Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}},
           Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}}, Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}},
           Slot{sensing::ChipFrontEnd(3, accel_timing(cfg)), {}}}} {}

const ReferenceBoardSampleSource::StartReport& ReferenceBoardSampleSource::start(bool run_self_tests) {
  for (int slot = 0; slot < kSlots; ++slot) {
    ChipStartReport& r = report_.chips[slot];
    r = ChipStartReport{};
    r.chip = rb::kChips[slot].name;
    bool self_test_failed = false;
    if (slot == rb::kImuSlot) {
      r.part = "ICM-42688-P";
      Icm42688Check c = imu_.init({cfg_.imu_hires_fifo, cfg_.watermark});
      if (c.ok() && run_self_tests) {
        const Icm42688SelfTest st = imu_.self_test();
        c = st.check;
        r.self_tested = true;
        r.self_test_response = st.gyro_response_dps;
        r.rest_norm_g = st.accel_norm_g;
        self_test_failed = !c.ok() && c.error != Icm42688Error::spi;
      }
      record(r, c);
    } else {
      Adxl35x& d = accel_[slot - rb::kFirstAccelSlot];
      r.part = to_string(cfg_.accel_variant);
      Adxl35xCheck c = d.init({cfg_.accel_variant, cfg_.accel_range_code, cfg_.watermark});
      if (c.ok() && run_self_tests) {
        const Adxl35xSelfTest st = d.self_test();
        c = st.check;
        r.self_tested = true;
        r.self_test_response = st.response_g;
        r.rest_norm_g = st.rest_norm_g;
        self_test_failed = !c.ok() && c.error != Adxl35xError::spi;
      }
      record(r, c);
    }
    // A chip that answered but failed its self-test still streams, flagged (its data helps
    // diagnosis); one that did not come up is left out.
    Slot& s = slots_[slot];
    if (self_test_failed) s.status.faults |= kChipSelfTestFailed;
    s.state = r.ok || self_test_failed ? State::running : State::off;
  }
  // All FIFOs start together, after the (long) self-tests, so none has overflowed meanwhile.
  for (int slot = 0; slot < kSlots; ++slot)
    if (slots_[slot].state == State::running) restart_stream(slot);
  return report_;
}

void ReferenceBoardSampleSource::restart_stream(int slot) {
  Slot& s = slots_[slot];
  const hal::Status f = slot == rb::kImuSlot ? imu_.flush_fifo() : accel_[slot - rb::kFirstAccelSlot].flush_fifo();
  // Edges from before the flush belong to samples that are gone.
  hal::EdgeEvent e{};
  for (hal::Status st = irq(slot).read_edge(e); st == hal::Status::ok || st == hal::Status::overflow;
       st = irq(slot).read_edge(e)) {
  }
  s.front.restart(bus_.clock->now_us());
  s.needs_restart = f != hal::Status::ok;
  if (s.needs_restart) {
    ++s.status.spi_errors;
    s.status.faults |= kChipSpiError;
  }
}

bool ReferenceBoardSampleSource::drain(int slot) {
  Slot& s = slots_[slot];
  FrontEndSink sink(s);
  s.front.begin_read(bus_.clock->now_us());
  hal::Status spi = hal::Status::ok;
  bool overflow = false, invalid = false;
  if (slot == rb::kImuSlot) {
    const FifoDrain d = imu_.drain_fifo(sink);
    spi = d.spi;
    overflow = d.overflow;
    invalid = d.invalid;
  } else {
    const AccelDrain d = accel_[slot - rb::kFirstAccelSlot].drain_fifo(sink);
    spi = d.spi;
    overflow = d.overflow;
    invalid = d.invalid;
  }
  s.front.end_read();
  if (spi != hal::Status::ok || invalid) {
    ++s.status.spi_errors;
    s.status.faults |= kChipSpiError;
  }
  if (overflow) {
    ++s.status.fifo_overflows;
    s.status.faults |= kChipFifoOverflow;
  }
  // Any of these leaves the FIFO read position unknown: the indices would no longer match the
  // edges, so the stream starts over.
  if (spi != hal::Status::ok || invalid || overflow) {
    restart_stream(slot);
    return false;
  }
  return true;
}

void ReferenceBoardSampleSource::take_edges(int slot) {
  Slot& s = slots_[slot];
  hal::EdgeEvent e{};
  for (;;) {
    const hal::Status st = irq(slot).read_edge(e);
    if (st != hal::Status::ok && st != hal::Status::overflow) break;
    if (st == hal::Status::overflow) ++s.status.lost_edges;
    if (e.edge == hal::Edge::rising) s.front.edge(e.time_us);
  }
  s.front.finish_cycle();
  if (s.front.missing_edges() != s.counted_missing_edges) {
    s.status.missing_edges += s.front.missing_edges() - s.counted_missing_edges;
    s.counted_missing_edges = s.front.missing_edges();
    s.status.faults |= kChipMissingEdge;
  }
  if (s.front.timeline_restarts() != s.counted_timeline_restarts) {
    s.status.timeline_restarts += s.front.timeline_restarts() - s.counted_timeline_restarts;
    s.counted_timeline_restarts = s.front.timeline_restarts();
  }
}

void ReferenceBoardSampleSource::service(int slot, std::int64_t now_us) {
  Slot& s = slots_[slot];
  s.status.faults &= kChipSelfTestFailed;
  if (s.state == State::off) {
    s.status.faults |= kChipNotStarted;
    return;
  }
  bool was_reset = false;
  const hal::Status rs =
      slot == rb::kImuSlot ? imu_.check_reset(was_reset) : accel_[slot - rb::kFirstAccelSlot].check_reset(was_reset);
  if (rs != hal::Status::ok) {
    ++s.status.spi_errors;
    s.status.faults |= kChipSpiError;
    s.needs_restart = true;
    return;
  }
  if (was_reset) {
    ++s.status.resets;
    s.status.faults |= kChipReset;
    const bool ok =
        slot == rb::kImuSlot ? imu_.reconfigure().ok() : accel_[slot - rb::kFirstAccelSlot].reconfigure().ok();
    if (!ok) {
      ++s.status.spi_errors;
      s.status.faults |= kChipSpiError;
    }
    s.state = State::warming;
    s.warm_until_us = now_us + cfg_.warmup_us;
    return;
  }
  if (s.state == State::warming) {
    s.status.faults |= kChipWarmingUp;
    if (now_us < s.warm_until_us) return;
    s.state = State::running;
    restart_stream(slot);
    return;
  }
  if (s.needs_restart) {
    restart_stream(slot);
    return;
  }
  if (!drain(slot)) return;
  take_edges(slot);
  if (s.front.stuck()) {
    ++s.status.stuck_cycles;
    s.status.faults |= kChipStuck;
  }
  s.status.period_us = s.front.timeline().period_us();
  if (slot != rb::kImuSlot && cycles_ % kTemperatureEveryCycles == 0) {
    double t = 0;
    if (accel_[slot - rb::kFirstAccelSlot].read_temperature(t) == hal::Status::ok) s.status.temperature_c = t;
  }
}

bool ReferenceBoardSampleSource::window(int slot, std::int64_t from_us, std::int64_t to_us, double* out,
                                        std::uint8_t& saturated_axes) {
  Slot& s = slots_[slot];
  if (s.state != State::running || (s.status.faults & (kChipStuck | kChipNotStarted))) {
    s.status.faults |= kChipNoData;
    ++s.status.no_data_cycles;
    return false;
  }
  sensing::WindowQuality q;
  if (!s.front.average(from_us, to_us, out, q)) {
    s.status.faults |= kChipUnlocked | kChipNoData;
    ++s.status.no_data_cycles;
    return false;
  }
  if (q.saturated_axes) s.status.faults |= kChipSaturated;
  saturated_axes = q.saturated_axes;
  if (q.extrapolated_us > cfg_.max_extrapolation_us) {
    s.status.faults |= kChipNoData;
    ++s.status.no_data_cycles;
    return false;
  }
  return true;
}

bool ReferenceBoardSampleSource::read(std::int64_t cycle_end_us, sensing::CycleSample& out) {
  const std::int64_t now = bus_.clock->now_us();
  // After missed ticks the firmware reads each missed cycle's interval in turn: the FIFOs were
  // drained by the first read, the later ones average what the front ends already hold.
  if (cycles_ == 0 || now != serviced_us_) {
    for (int slot = 0; slot < kSlots; ++slot) service(slot, now);
    ++cycles_;
    serviced_us_ = now;
  }
  out = sensing::CycleSample{};
  out.t_us = cycle_end_us - cfg_.output_latency_us;
  out.dt_us = cfg_.cycle_us;
  const std::int64_t from = out.t_us - out.dt_us;

  double imu[6] = {};
  std::uint8_t clipped = 0;
  const bool imu_ok = window(rb::kImuSlot, from, out.t_us, imu, clipped);
  if (imu_ok) {
    to_body(rb::kImuSlot, imu, out.gyro_radps);
    to_body(rb::kImuSlot, imu + 3, out.acc_mps2);
    out.saturated |= imu_saturated_in_body(clipped);
    if (clipped) out.health |= sensing::kImuSaturated;
  } else {
    out.health |= sensing::kImuMissing;
  }

  std::array<std::array<double, 3>, 6> chip{};
  std::array<bool, 6> chip_ok{};
  std::array<std::uint8_t, 6> chip_clipped{};
  for (int c = 0; c < 6; ++c) {
    chip_ok[c] = window(rb::kFirstAccelSlot + c, from, out.t_us, chip[c].data(), chip_clipped[c]);
    for (int k = 0; k < 3; ++k) out.b_mps2[3 * c + k] = chip[c][k];
  }
  out.has_chip_axes = true;
  for (int i = 0; i < sensing::kRedundantChannels; ++i) {
    const rb::ChannelEntry& ch = rb::kChannels[i];
    const int c = ch.slot - rb::kFirstAccelSlot;
    if (!chip_ok[c]) out.health |= sensing::kRedundantMissing;
    out.a_mps2[i] = rb::channel_sign(ch) * chip[c][ch.chip_axis];
    if (chip_ok[c] && (chip_clipped[c] & (1u << ch.chip_axis))) out.saturated |= sensing::saturated_channel(i);
  }
  // A clipped chip axis that is no channel shows in that chip's status (kChipSaturated) only.
  if (out.saturated & sensing::kSaturatedRedundantMask) out.health |= sensing::kRedundantSaturated;
  // Without the IMU there is nothing the strapdown may integrate: the cycle has no sample.
  return imu_ok;
}

}  // namespace hins::drivers
