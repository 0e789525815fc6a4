#include "hins/telemetry/frame_encoders.hpp"

#include <algorithm>
#include <numbers>

namespace hins::telemetry {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double b(bool v) { return v ? 1.0 : 0.0; }
template <class E>
double e(E v) {
  return static_cast<double>(static_cast<std::uint8_t>(v));
}
template <class U>
double modulo(U count, unsigned bits) {
  return static_cast<double>(static_cast<std::uint64_t>(count) & ((std::uint64_t{1} << bits) - 1));
}
double load_pct(std::uint32_t busy_us, std::uint32_t cycle_us) {
  return cycle_us == 0 ? 0.0 : 100.0 * static_cast<double>(busy_us) / static_cast<double>(cycle_us);
}

enum class Kind : std::uint8_t { att, rate, vel, lat, lon, alt };

// The solution frames come in three groups of the same six kinds (NAV leads the selected one).
bool solution_kind(MessageId id, Kind& kind) {
  static constexpr MessageId kFirst[] = {MessageId::att_sel, MessageId::att_aut, MessageId::att_cor};
  for (MessageId first : kFirst) {
    const auto d = static_cast<int>(index_of(id)) - static_cast<int>(index_of(first));
    if (d >= 0 && d < 6) {
      kind = static_cast<Kind>(d);
      return true;
    }
  }
  return false;
}

void solution_values(Kind kind, const ChannelTelemetry& c, double tag, std::array<double, kMaxSignals>& v) {
  switch (kind) {
    case Kind::att: v = {c.euler_rad.x() * kDegPerRad, c.euler_rad.y() * kDegPerRad, c.euler_rad.z() * kDegPerRad, tag}; break;
    case Kind::rate:
      v = {c.omega_ib_b_radps.x() * kDegPerRad, c.omega_ib_b_radps.y() * kDegPerRad,
           c.omega_ib_b_radps.z() * kDegPerRad, tag};
      break;
    case Kind::vel: v = {c.v_ned_mps.x(), c.v_ned_mps.y(), c.v_ned_mps.z(), tag}; break;
    case Kind::lat: v = {c.lat_rad * kDegPerRad, tag}; break;
    case Kind::lon: v = {c.lon_rad * kDegPerRad, tag}; break;
    case Kind::alt: v = {c.h_m, tag}; break;
  }
}

}  // namespace

std::array<double, kMaxSignals> signal_values(MessageId id, const TelemetryInput& in, const LinkStatus& link) {
  std::array<double, kMaxSignals> v{};
  const double tag = static_cast<double>(in.cycle & 0xFu);
  const ChannelTelemetry& aut = in.channel(Channel::autonomous);
  const ChannelTelemetry& cor = in.channel(Channel::corrected);
  Channel channel{};
  Kind kind{};
  if (id != MessageId::nav && solution_channel(id, channel) && solution_kind(id, kind)) {
    solution_values(kind, in.channel(channel), tag, v);
    return v;
  }
  switch (id) {
    case MessageId::nav: {
      const ChannelTelemetry& sel = in.channel(Channel::selected);
      // Modulo 2^40 us, as the signal says; a time before power-up cannot occur.
      v = {modulo(std::max<std::int64_t>(in.tov_us, 0), 40) * 1e-6, e(in.selected_source), b(sel.attitude_valid),
           b(sel.rates_valid), b(sel.velocity_valid), b(sel.position_valid), tag};
      break;
    }
    case MessageId::mode:
      v = {e(in.flight_mode), e(in.selected_source), e(in.roll_state), b(in.in_flight),
           e(aut.mode), b(aut.attitude_valid), b(aut.rates_valid), b(aut.velocity_valid), b(aut.position_valid),
           e(cor.mode), b(cor.attitude_valid), b(cor.rates_valid), b(cor.velocity_valid), b(cor.position_valid)};
      break;
    case MessageId::health:
      v = {static_cast<double>(in.sample_health), b(in.sample_ok), static_cast<double>(link.can.tx_errors),
           static_cast<double>(link.can.rx_errors), b(link.can.bus_off), b(link.can.error_passive),
           b(in.calibration_rejected)};
      break;
    case MessageId::sched: {
      const SchedulerLoad& s = in.scheduler;
      v = {load_pct(s.last_cycle_us, s.cycle_us), load_pct(s.max_cycle_us, s.cycle_us), modulo(s.cycle_overruns, 10),
           modulo(s.task_overruns, 10), modulo(s.missed_ticks, 10)};
      break;
    }
    case MessageId::faults:
      v = {modulo(in.missing_samples, 16), modulo(in.unhealthy_samples, 16), modulo(link.dropped, 16)};
      break;
    case MessageId::saturation:
      v = {static_cast<double>(in.saturated_recent), modulo(in.saturated_samples, 16)};
      break;
    case MessageId::heartbeat:
      v = {static_cast<double>(std::max<std::int64_t>(in.uptime_us, 0) / 1000000), static_cast<double>(in.identity.version_major),
           static_cast<double>(in.identity.version_minor), static_cast<double>(in.identity.version_patch)};
      break;
    case MessageId::checksums:
      v = {modulo(in.identity.config_checksum, 24), modulo(in.identity.calib_checksum, 24)};
      break;
    default: break;  // commands and ACKs: command.hpp
  }
  return v;
}

hal::CanFrame encode_frame(MessageId id, const TelemetryInput& in, const LinkStatus& link, std::uint8_t counter) {
  const auto v = signal_values(id, in, link);
  return pack_frame(message_spec(id), v, counter);
}

}  // namespace hins::telemetry
