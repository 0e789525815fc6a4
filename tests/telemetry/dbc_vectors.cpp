// Writes test vectors for the DBC agreement check (dbc_check/check_dbc.js): frames the
// firmware's encoders produced, each with the values that went in, stated here on their own
// (not through the encoders' tables), and the resolution they must come back within.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "hins/telemetry/command.hpp"
#include "hins/telemetry/frame_encoders.hpp"
#include "telemetry_test_input.hpp"

namespace {

using namespace hins::telemetry;
using Expect = std::vector<std::pair<std::string, std::pair<double, double>>>;  // name -> (value, tolerance)

constexpr double kDeg = 180.0 / std::numbers::pi;
double flag(bool b) { return b ? 1 : 0; }
std::pair<double, double> exact(double v) { return {v, 0}; }
std::pair<double, double> within(double v, double step) { return {v, step / 2 * (1 + 1e-9)}; }

// kind: the message's place in its group (ATT, RATE, VEL, LAT, LON, ALT).
Expect solution(std::size_t kind, const ChannelTelemetry& c, std::uint32_t cycle) {
  Expect e;
  switch (kind) {
    case 0: e = {{"roll", within(c.euler_rad.x() * kDeg, 0.01)}, {"pitch", within(c.euler_rad.y() * kDeg, 0.01)},
                 {"yaw", within(c.euler_rad.z() * kDeg, 0.01)}}; break;
    case 1: e = {{"p", within(c.omega_ib_b_radps.x() * kDeg, 0.1)}, {"q", within(c.omega_ib_b_radps.y() * kDeg, 0.05)},
                 {"r", within(c.omega_ib_b_radps.z() * kDeg, 0.05)}}; break;
    case 2: e = {{"vn", within(c.v_ned_mps.x(), 0.05)}, {"ve", within(c.v_ned_mps.y(), 0.05)},
                 {"vd", within(c.v_ned_mps.z(), 0.05)}}; break;
    case 3: e = {{"lat", within(c.lat_rad * kDeg, 5e-8)}}; break;
    case 4: e = {{"lon", within(c.lon_rad * kDeg, 5e-8)}}; break;
    default: e = {{"h", within(c.h_m, 0.01)}}; break;
  }
  e.push_back({"tag", exact(cycle % 16)});
  return e;
}

Expect expected(MessageId id, const TelemetryInput& in, const LinkStatus& link) {
  const ChannelTelemetry& sel = in.channel(Channel::selected);
  const ChannelTelemetry& aut = in.channel(Channel::autonomous);
  const ChannelTelemetry& cor = in.channel(Channel::corrected);
  auto num = [](auto e) { return exact(static_cast<double>(e)); };
  switch (id) {
    case MessageId::nav:
      return {{"tov", within(static_cast<double>(in.tov_us) * 1e-6, 1e-6)}, {"source", num(in.selected_source)},
              {"attitude_valid", exact(flag(sel.attitude_valid))}, {"rates_valid", exact(flag(sel.rates_valid))},
              {"velocity_valid", exact(flag(sel.velocity_valid))}, {"position_valid", exact(flag(sel.position_valid))},
              {"tag", exact(in.cycle % 16)}};
    case MessageId::mode:
      return {{"flight_mode", num(in.flight_mode)}, {"source", num(in.selected_source)},
              {"roll_state", num(in.roll_state)}, {"in_flight", exact(flag(in.in_flight))},
              {"aut_mode", num(aut.mode)}, {"aut_attitude_valid", exact(flag(aut.attitude_valid))},
              {"aut_rates_valid", exact(flag(aut.rates_valid))}, {"aut_velocity_valid", exact(flag(aut.velocity_valid))},
              {"aut_position_valid", exact(flag(aut.position_valid))}, {"cor_mode", num(cor.mode)},
              {"cor_attitude_valid", exact(flag(cor.attitude_valid))}, {"cor_rates_valid", exact(flag(cor.rates_valid))},
              {"cor_velocity_valid", exact(flag(cor.velocity_valid))},
              {"cor_position_valid", exact(flag(cor.position_valid))}};
    case MessageId::health:
      return {{"sample_health", num(in.sample_health)}, {"sample_ok", exact(flag(in.sample_ok))},
              {"can_tx_errors", num(link.can.tx_errors)}, {"can_rx_errors", num(link.can.rx_errors)},
              {"can_bus_off", exact(flag(link.can.bus_off))}, {"can_error_passive", exact(flag(link.can.error_passive))}};
    case MessageId::sched:
      return {{"cycle_load", within(100.0 * in.scheduler.last_cycle_us / in.scheduler.cycle_us, 0.1)},
              {"max_cycle_load", within(100.0 * in.scheduler.max_cycle_us / in.scheduler.cycle_us, 0.1)},
              {"cycle_overruns", num(in.scheduler.cycle_overruns % 1024)},
              {"task_overruns", num(in.scheduler.task_overruns % 1024)},
              {"missed_ticks", num(in.scheduler.missed_ticks % 1024)}};
    case MessageId::faults:
      return {{"missing_samples", num(in.missing_samples % 65536)}, {"unhealthy_samples", num(in.unhealthy_samples % 65536)},
              {"tlm_dropped", num(link.dropped % 65536)}};
    case MessageId::saturation:
      return {{"saturated", num(in.saturated_recent)}, {"saturated_samples", num(in.saturated_samples % 65536)}};
    case MessageId::heartbeat:
      return {{"uptime", num(in.uptime_us / 1000000)}, {"version_major", num(in.identity.version_major)},
              {"version_minor", num(in.identity.version_minor)}, {"version_patch", num(in.identity.version_patch)}};
    case MessageId::checksums:
      return {{"config_checksum", num(in.identity.config_checksum & 0xFFFFFF)},
              {"calib_checksum", num(in.identity.calib_checksum & 0xFFFFFF)}};
    default: {
      Channel c{};
      solution_channel(id, c);
      const MessageId first = c == Channel::selected     ? MessageId::att_sel
                              : c == Channel::autonomous ? MessageId::att_aut
                                                         : MessageId::att_cor;
      return solution(index_of(id) - index_of(first), in.channel(c), in.cycle);
    }
  }
}

nlohmann::json vector_of(const hins::hal::CanFrame& f, const Expect& e, int counter) {
  nlohmann::json j;
  j["id"] = f.id;
  j["name"] = message_spec(find_message(f.id)->id).name;
  j["data"] = std::vector<int>(f.data.begin(), f.data.end());
  j["counter"] = counter;
  for (const auto& [name, vt] : e) j["expect"][name] = {vt.first, vt.second};
  std::vector<std::string> names;
  for (const SignalSpec& s : find_message(f.id)->signals) names.push_back(s.name);
  j["signals"] = names;
  return j;
}

// Inputs spanning the ranges: the sample flight, a south-western extreme, an eastern one.
std::vector<TelemetryInput> inputs() {
  std::vector<TelemetryInput> v;
  for (std::uint32_t k : {0u, 7u, 123u}) v.push_back(testing::sample_input(k));
  TelemetryInput sw = testing::sample_input(44);
  for (ChannelTelemetry& c : sw.channels) {
    c.lat_rad = -89.99999987 / kDeg, c.lon_rad = -179.99999993 / kDeg, c.h_m = -432.109;
    c.v_ned_mps = {-1600.02, 1234.56, -0.07};
    c.euler_rad = {-179.996 / kDeg, -89.994 / kDeg, -179.993 / kDeg};
    c.omega_ib_b_radps = {-2000.04 / kDeg, -1600.01 / kDeg, 1599.97 / kDeg};
    c.mode = AttitudeMode::align;
    c.attitude_valid = c.rates_valid = c.velocity_valid = c.position_valid = false;
  }
  sw.selected_source = SolutionSource::none;
  sw.flight_mode = FlightMode::alignment;
  sw.in_flight = false;
  sw.roll_state = RollCorrectionState::lost;
  sw.tov_us = (std::int64_t{1} << 40) - 1;
  sw.sample_health = 0xFFFFFFFFu;
  sw.saturated_recent = 0xFFFFFFFFu;
  sw.saturated_samples = 65537;
  sw.scheduler = {10000, 20400, 9999, 1023, 1025, 4000000000ull};
  v.push_back(sw);
  TelemetryInput east = testing::sample_input(61);
  for (ChannelTelemetry& c : east.channels) {
    c.lat_rad = 89.99999991 / kDeg, c.lon_rad = 179.99999991 / kDeg, c.h_m = 1342000.123;
    c.euler_rad = {179.994 / kDeg, 89.996 / kDeg, 179.994 / kDeg};
  }
  east.identity = {255, 0, 9, 0xFFFFFFFFu, 0x01000001u};
  v.push_back(east);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: telemetry_dbc_vectors OUT.json\n";
    return 2;
  }
  nlohmann::json frames = nlohmann::json::array();
  int counter = 0;
  for (const TelemetryInput& in : inputs()) {
    LinkStatus link;
    link.can = {static_cast<std::uint8_t>(in.cycle * 7 % 256), 255, in.cycle % 2 == 1, in.cycle % 3 == 0, 0};
    link.dropped = 70000 + in.cycle;
    for (const MessageSpec& m : message_catalog()) {
      if (m.period_cycles == 0) continue;
      counter = (counter + 5) % 16;
      frames.push_back(vector_of(encode_frame(m.id, in, link, static_cast<std::uint8_t>(counter)),
                                 expected(m.id, in, link), counter));
    }
  }
  for (const Command& c : {Command{CommandCode::start_alignment, 0, 0}, Command{CommandCode::reset, 255, kResetKey},
                           Command{CommandCode::set_mode, 17, 2}}) {
    frames.push_back(vector_of(encode_command(c), {{"command", exact(static_cast<double>(c.code))},
                                                   {"sequence", exact(c.sequence)},
                                                   {"argument", exact(c.argument)}},
                               -1));
  }
  // An ACK for every reason (the last one, unsupported, the highest code), and an acceptance.
  std::vector<CommandAck> acks{CommandAck{1, 255, true, RefusalReason::none, 0}};
  for (int r = 1; r <= static_cast<int>(RefusalReason::unsupported); ++r)
    acks.push_back({static_cast<std::uint8_t>(r % 3 + 1), static_cast<std::uint8_t>(190 + 9 * r), false,
                    static_cast<RefusalReason>(r), static_cast<std::uint8_t>(191 + 9 * r)});
  int ack_counter = 9;
  for (const CommandAck& a : acks) {
    ack_counter = (ack_counter + 1) % 16;
    frames.push_back(vector_of(encode_ack(a, static_cast<std::uint8_t>(ack_counter)),
                               {{"command", exact(a.command)}, {"sequence", exact(a.sequence)},
                                {"accepted", exact(flag(a.accepted))},
                                {"reason", exact(static_cast<double>(a.reason))},
                                {"next_sequence", exact(a.next_sequence)}},
                               ack_counter));
  }
  std::ofstream out(argv[1]);
  out << nlohmann::json{{"frames", frames}}.dump(1) << '\n';
  if (!out) {
    std::cerr << "telemetry_dbc_vectors: cannot write " << argv[1] << '\n';
    return 1;
  }
  std::cout << "wrote " << frames.size() << " frames to " << argv[1] << '\n';
  return 0;
}
