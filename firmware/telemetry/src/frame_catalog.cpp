#include "hins/telemetry/frame_catalog.hpp"

#include "hins/telemetry/command.hpp"

namespace hins::telemetry {
namespace {

template <class E>
constexpr ValueName named(E e) {
  return {static_cast<std::int32_t>(e), to_string(e)};
}

constexpr ValueName kSourceNames[] = {named(SolutionSource::none), named(SolutionSource::autonomous),
                                      named(SolutionSource::corrected)};
constexpr ValueName kAttitudeModeNames[] = {named(AttitudeMode::off), named(AttitudeMode::align),
                                            named(AttitudeMode::gyro), named(AttitudeMode::abins)};
constexpr ValueName kFlightModeNames[] = {
    named(FlightMode::built_in_test), named(FlightMode::alignment), named(FlightMode::ready),
    named(FlightMode::launch),        named(FlightMode::flight),    named(FlightMode::flight_gnss_lost),
    named(FlightMode::fault)};
constexpr ValueName kRollStateNames[] = {
    named(RollCorrectionState::inactive), named(RollCorrectionState::acquiring),
    named(RollCorrectionState::locked), named(RollCorrectionState::lost)};
constexpr ValueName kCommandNames[] = {named(CommandCode::start_alignment), named(CommandCode::reset),
                                       named(CommandCode::set_mode)};
constexpr ValueName kReasonNames[] = {
    named(RefusalReason::none),          named(RefusalReason::in_flight),
    named(RefusalReason::bad_checksum),  named(RefusalReason::bad_sequence),
    named(RefusalReason::unknown_command), named(RefusalReason::bad_argument),
    named(RefusalReason::bad_length),    named(RefusalReason::unsupported)};

constexpr SignalSpec flag(const char* name, std::uint8_t bit, const char* comment) {
  return {name, bit, 1, false, 1, 0, "", comment};
}
constexpr SignalSpec count(const char* name, std::uint8_t bit, std::uint8_t length, const char* comment) {
  return {name, bit, length, false, 1, 0, "", comment};
}
constexpr SignalSpec kTag = count("tag", kTagStartBit, 4,
                                  "cycle tag: low 4 bits of the cycle index; the NAV frame with this tag "
                                  "gives the time of validity");

constexpr SignalSpec kNav[] = {
    {"tov", 0, 40, false, 0.000001, 0, "s",
     "time of validity of the selected solution, firmware clock (since power-up), modulo 2^40 us"},
    {"source", 40, 2, false, 1, 0, "", "channel the selected solution comes from", kSourceNames},
    flag("attitude_valid", 42, "the ATT frames of this cycle may be used"),
    flag("rates_valid", 43, "the RATE frames of this cycle may be used"),
    flag("velocity_valid", 44, "the VEL frames of this cycle may be used"),
    flag("position_valid", 45, "the LAT, LON and ALT frames of this cycle may be used"),
    kTag,
};
constexpr SignalSpec kAttitude[] = {
    {"roll", 0, 16, true, 0.01, 0, "deg", "ZYX Euler roll of body FRD wrt local NED"},
    {"pitch", 16, 15, true, 0.01, 0, "deg", "ZYX Euler pitch"},
    {"yaw", 31, 16, true, 0.01, 0, "deg", "ZYX Euler yaw (heading), -180..180"},
    kTag,
};
constexpr SignalSpec kRate[] = {
    {"p", 0, 16, true, 0.1, 0, "deg/s", "body rate about x (the spin axis)"},
    {"q", 16, 16, true, 0.05, 0, "deg/s", "body rate about y"},
    {"r", 32, 16, true, 0.05, 0, "deg/s", "body rate about z"},
    kTag,
};
constexpr SignalSpec kVelocity[] = {
    {"vn", 0, 16, true, 0.05, 0, "m/s", "velocity north, relative to the Earth"},
    {"ve", 16, 16, true, 0.05, 0, "m/s", "velocity east"},
    {"vd", 32, 16, true, 0.05, 0, "m/s", "velocity down"},
    kTag,
};
constexpr SignalSpec kLatitude[] = {
    {"lat", 0, 32, true, 0.00000005, 0, "deg", "WGS-84 geodetic latitude (0.56 cm north-south)"},
    kTag,
};
constexpr SignalSpec kLongitude[] = {
    {"lon", 0, 33, true, 0.00000005, 0, "deg", "WGS-84 longitude (0.56 cm east-west at the equator)"},
    kTag,
};
constexpr SignalSpec kAltitude[] = {
    {"h", 0, 28, true, 0.01, 0, "m", "height above the WGS-84 ellipsoid"},
    kTag,
};
constexpr SignalSpec kMode[] = {
    {"flight_mode", 0, 4, false, 1, 0, "", "flight mode", kFlightModeNames},
    {"source", 4, 2, false, 1, 0, "", "channel the selected solution comes from", kSourceNames},
    {"roll_state", 6, 3, false, 1, 0, "", "roll-correction state", kRollStateNames},
    flag("in_flight", 9, "commands are refused while set"),
    {"aut_mode", 10, 3, false, 1, 0, "", "attitude mode of the autonomous channel", kAttitudeModeNames},
    flag("aut_attitude_valid", 13, "autonomous channel: attitude valid"),
    flag("aut_rates_valid", 14, "autonomous channel: rates valid"),
    flag("aut_velocity_valid", 15, "autonomous channel: velocity valid"),
    flag("aut_position_valid", 16, "autonomous channel: position valid"),
    {"cor_mode", 17, 3, false, 1, 0, "", "attitude mode of the corrected channel", kAttitudeModeNames},
    flag("cor_attitude_valid", 20, "corrected channel: attitude valid"),
    flag("cor_rates_valid", 21, "corrected channel: rates valid"),
    flag("cor_velocity_valid", 22, "corrected channel: velocity valid"),
    flag("cor_position_valid", 23, "corrected channel: position valid"),
};
constexpr SignalSpec kHealth[] = {
    count("sample_health", 0, 32, "health bits of this cycle's sensor sample (0 = all healthy)"),
    flag("sample_ok", 32, "this cycle had a sensor sample"),
    count("can_tx_errors", 33, 8, "CAN transmit error counter (TEC)"),
    count("can_rx_errors", 41, 8, "CAN receive error counter (REC)"),
    flag("can_bus_off", 49, "the CAN controller is bus-off"),
    flag("can_error_passive", 50, "the CAN controller is error-passive"),
    flag("calibration_rejected", 51,
         "a calibration file was given but failed its check (checksum, format, range): nominal values fly"),
};
constexpr SignalSpec kSched[] = {
    {"cycle_load", 0, 11, false, 0.1, 0, "%", "last cycle's task time / cycle period (saturates at 204.7)"},
    {"max_cycle_load", 11, 11, false, 0.1, 0, "%", "largest cycle load since start-up"},
    count("cycle_overruns", 22, 10, "cycles longer than the period, modulo 1024"),
    count("task_overruns", 32, 10, "task runs over their budget (all tasks), modulo 1024"),
    count("missed_ticks", 42, 10, "ticks that passed unserved, modulo 1024"),
};
constexpr SignalSpec kFaults[] = {
    count("missing_samples", 0, 16, "cycles without a sensor sample, modulo 65536"),
    count("unhealthy_samples", 16, 16, "cycles whose sample had health bits set, modulo 65536"),
    count("tlm_dropped", 32, 16, "telemetry frames the CAN bus refused, modulo 65536"),
};
constexpr SignalSpec kSaturation[] = {
    count("saturated", 0, 32,
          "channels at full scale in any sample of the last 10 cycles: bits 0-8 redundant a1..a9, 16-18 gyro "
          "x/y/z, 19-21 IMU accelerometer x/y/z (body axes); 0 = none"),
    count("saturated_samples", 32, 16, "cycles whose sample had a channel at full scale, modulo 65536"),
};
constexpr SignalSpec kHeartbeat[] = {
    {"uptime", 0, 24, false, 1, 0, "s", "time since power-up"},
    count("version_major", 24, 8, "firmware version"),
    count("version_minor", 32, 8, "firmware version"),
    count("version_patch", 40, 8, "firmware version"),
};
constexpr SignalSpec kChecksums[] = {
    count("config_checksum", 0, 24, "low 24 bits of the configuration checksum"),
    count("calib_checksum", 24, 24, "low 24 bits of the calibration checksum"),
};
constexpr SignalSpec kCommand[] = {
    {"command", 0, 8, false, 1, 0, "", "what to do", kCommandNames},
    count("sequence", 8, 8, "previous command's sequence + 1 (mod 256); any for the first"),
    count("argument", 16, 32,
          "start_alignment: 0; reset: 0x52534554 (RSET); set_mode: 0 automatic, 1 gyro, 2 abins"),
};
constexpr SignalSpec kAck[] = {
    {"command", 0, 8, false, 1, 0, "", "the command byte as received", kCommandNames},
    count("sequence", 8, 8, "the sequence number as received"),
    flag("accepted", 16, "1: executed; 0: refused, see reason"),
    {"reason", 17, 4, false, 1, 0, "", "why the command was refused", kReasonNames},
    count("next_sequence", 21, 8, "sequence number the next command must carry"),
};

using D = Direction;
using M = MessageId;
constexpr MessageSpec kCatalog[kMessageCount] = {
    {M::command, "HINS_COMMAND", 0x080, D::rx, 0, 0, false, kCommand, "command from the ground station"},
    {M::command_ack, "HINS_COMMAND_ACK", 0x081, D::tx, 0, 0, true, kAck, "answer to each COMMAND frame"},
    {M::nav, "HINS_NAV", 0x100, D::tx, 1, 0, true, kNav,
     "selected solution: time of validity and validity of the frames with the same tag"},
    {M::att_sel, "HINS_ATT_SEL", 0x101, D::tx, 1, 0, true, kAttitude, "selected solution: attitude"},
    {M::rate_sel, "HINS_RATE_SEL", 0x102, D::tx, 1, 0, true, kRate, "selected solution: body rates"},
    {M::vel_sel, "HINS_VEL_SEL", 0x103, D::tx, 1, 0, true, kVelocity, "selected solution: velocity NED"},
    {M::lat_sel, "HINS_LAT_SEL", 0x104, D::tx, 1, 0, true, kLatitude, "selected solution: latitude"},
    {M::lon_sel, "HINS_LON_SEL", 0x105, D::tx, 1, 0, true, kLongitude, "selected solution: longitude"},
    {M::alt_sel, "HINS_ALT_SEL", 0x106, D::tx, 1, 0, true, kAltitude, "selected solution: height"},
    {M::mode, "HINS_MODE", 0x110, D::tx, 10, 0, true, kMode, "flight mode, channel modes and validity"},
    {M::health, "HINS_HEALTH", 0x111, D::tx, 10, 5, true, kHealth, "sensor sample health, CAN controller state"},
    {M::sched, "HINS_SCHED", 0x112, D::tx, 10, 5, true, kSched, "scheduler load and overruns"},
    {M::faults, "HINS_FAULTS", 0x113, D::tx, 100, 1, true, kFaults, "fault counters"},
    {M::saturation, "HINS_SATURATION", 0x114, D::tx, 10, 5, true, kSaturation,
     "which sensor channels clipped: the per-channel word behind sample_health's saturation bits"},
    {M::att_aut, "HINS_ATT_AUT", 0x121, D::tx, 10, 1, true, kAttitude, "autonomous channel: attitude"},
    {M::rate_aut, "HINS_RATE_AUT", 0x122, D::tx, 10, 2, true, kRate, "autonomous channel: body rates"},
    {M::vel_aut, "HINS_VEL_AUT", 0x123, D::tx, 10, 3, true, kVelocity, "autonomous channel: velocity NED"},
    {M::lat_aut, "HINS_LAT_AUT", 0x124, D::tx, 10, 4, true, kLatitude, "autonomous channel: latitude"},
    {M::lon_aut, "HINS_LON_AUT", 0x125, D::tx, 10, 4, true, kLongitude, "autonomous channel: longitude"},
    {M::alt_aut, "HINS_ALT_AUT", 0x126, D::tx, 10, 4, true, kAltitude, "autonomous channel: height"},
    {M::att_cor, "HINS_ATT_COR", 0x131, D::tx, 10, 6, true, kAttitude, "corrected channel: attitude"},
    {M::rate_cor, "HINS_RATE_COR", 0x132, D::tx, 10, 7, true, kRate, "corrected channel: body rates"},
    {M::vel_cor, "HINS_VEL_COR", 0x133, D::tx, 10, 8, true, kVelocity, "corrected channel: velocity NED"},
    {M::lat_cor, "HINS_LAT_COR", 0x134, D::tx, 10, 9, true, kLatitude, "corrected channel: latitude"},
    {M::lon_cor, "HINS_LON_COR", 0x135, D::tx, 10, 9, true, kLongitude, "corrected channel: longitude"},
    {M::alt_cor, "HINS_ALT_COR", 0x136, D::tx, 10, 9, true, kAltitude, "corrected channel: height"},
    {M::heartbeat, "HINS_HEARTBEAT", 0x1F0, D::tx, 100, 2, true, kHeartbeat, "uptime and firmware version"},
    {M::checksums, "HINS_CHECKSUMS", 0x1F1, D::tx, 100, 3, true, kChecksums,
     "configuration and calibration checksums"},
};

constexpr bool catalog_in_id_order() {
  for (std::size_t i = 0; i < kMessageCount; ++i)
    if (index_of(kCatalog[i].id) != i) return false;
  return true;
}
static_assert(catalog_in_id_order(), "kCatalog must list the messages in MessageId order");

}  // namespace

std::span<const MessageSpec, kMessageCount> message_catalog() { return kCatalog; }

const MessageSpec& message_spec(MessageId id) { return kCatalog[index_of(id)]; }

const MessageSpec* find_message(std::uint32_t can_id) {
  for (const MessageSpec& m : kCatalog)
    if (m.can_id == can_id) return &m;
  return nullptr;
}

bool solution_channel(MessageId id, Channel& out) {
  const auto i = index_of(id);
  if (i >= index_of(M::nav) && i <= index_of(M::alt_sel)) {
    out = Channel::selected;
  } else if (i >= index_of(M::att_aut) && i <= index_of(M::alt_aut)) {
    out = Channel::autonomous;
  } else if (i >= index_of(M::att_cor) && i <= index_of(M::alt_cor)) {
    out = Channel::corrected;
  } else {
    return false;
  }
  return true;
}

}  // namespace hins::telemetry
