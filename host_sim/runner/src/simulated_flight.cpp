#include "hins/sim/simulated_flight.hpp"

#include <algorithm>
#include <cmath>

#include "hins/sim/simulated_board.hpp"
#include "hins/sim/simulated_gnss_receiver.hpp"

namespace hins::sim {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// The cycle ending at t_us is one of the `count` cycles from at_s on ([sim.faults]).
bool in_burst(std::int64_t t_us, double at_s, std::uint32_t count, std::int64_t cycle_us) {
  if (at_s < 0 || count == 0) return false;
  const std::int64_t from = std::llround(at_s * 1e6);
  return t_us > from - cycle_us && t_us <= from - cycle_us + static_cast<std::int64_t>(count) * cycle_us;
}
}

NavRow truth_row(const TruthPoint& p) {
  return NavRow{p.t_s, p.lat_rad * kRadToDeg, p.lon_rad * kRadToDeg, p.h_m, p.v_ned_mps,
                p.roll_rad * kRadToDeg, p.pitch_rad * kRadToDeg, p.yaw_rad * kRadToDeg};
}

void TruthMotionSignal::at(double t_s, Eigen::Vector3d& omega_ib_b, Eigen::Vector3d& domega_b,
                           Eigen::Vector3d& f_O_b) const {
  const TruthPoint p = started_ ? truth_.at(std::clamp(t_s, begin_s_, end_s_)) : truth_.initial();
  omega_ib_b = p.omega_ib_b_radps;
  domega_b = p.domega_ib_b_radps2;
  f_O_b = p.f_b_mps2;
}

SimulatedFlight::SimulatedFlight(const Scenario& s)
    : truth_(s.trajectory),
      sensors_(s.sensors, s.seed),
      motion_(truth_),
      last_(truth_.initial()),
      faults_(s.faults),
      cycle_us_(s.firmware.cycle_us) {
  if (s.gnss_path.bytes) {
    SimulatedGnssReceiverConfig rc;
    rc.model = sensors_.applied_config().gnss;  // the same errors (none in exact mode) as the suite
    rc.claim = accuracy_claim(s.sensors.gnss);  // and the accuracy the receiver claims
    rc.baud = s.gnss_path.baud;
    rc.corrupt_byte_probability = s.gnss_path.corrupt_byte_probability;
    receiver_ = std::make_unique<SimulatedGnssReceiver>(rc, s.seed);
    use_pps_ = s.gnss_path.pps;
  }
  if (s.sensor_source != SensorSource::devices) return;
  SimulatedBoardSpec spec = SimulatedBoardSpec::with_clock_spread(s.devices.clock_offset_max,
                                                                  s.devices.clock_drift_max_per_s, s.seed);
  spec.arm_length_m = s.devices.arm_m;
  spec.accel_adxl357 = s.devices.adxl357;
  spec.noise = s.devices.noise;
  spec.seed = s.seed;
  board_ = std::make_unique<SimulatedBoard>(motion_, spec);
  board_config_.arm_length_m = s.devices.arm_m;
  board_config_.accel_variant =
      s.devices.adxl357 ? drivers::Adxl35xVariant::adxl357 : drivers::Adxl35xVariant::adxl355;
}

SimulatedFlight::~SimulatedFlight() = default;

std::optional<GnssReceiverSetup> SimulatedFlight::gnss_receiver_setup() {
  if (!receiver_) return std::nullopt;
  return GnssReceiverSetup{receiver_.get(), use_pps_};
}

std::optional<DeviceBoardSetup> SimulatedFlight::device_setup() {
  if (!board_) return std::nullopt;
  return DeviceBoardSetup{board_.get(), board_config_};
}

bool SimulatedFlight::next(std::int64_t t_us, CycleInputs& in) {
  if (truth_.done()) return false;
  const TruthInterval& iv = truth_.next_interval();
  motion_.set_interval(iv.t_begin_s, iv.t_end_s);
  in.t_us = t_us;
  if (!board_) {  // seam (b): the sample is injected; on the device path the drivers make it
    in.sample = sensors_.measure(iv, t_us);
    in.has_sample = !in_burst(t_us, faults_.dropped_samples_at_s, faults_.dropped_samples, cycle_us_);
  }
  in.tick_missed = in_burst(t_us, faults_.missed_ticks_at_s, faults_.missed_ticks, cycle_us_);
  sensing::GnssFix fix;
  if (!receiver_ && sensors_.gnss(iv.end, t_us, fix)) in.fixes.push_back(fix);
  in.truth_point = iv.end;
  sensing::AltSample alt;
  if (sensors_.altimeter(iv.end, t_us, alt)) in.alts.push_back(alt);
  distance_m_ += (iv.end.r_e_m - last_.r_e_m).norm();
  last_ = iv.end;
  in.truth = truth_row(iv.end);
  return true;
}

}  // namespace hins::sim
