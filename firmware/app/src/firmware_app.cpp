#include "hins/app/firmware_app.hpp"

#include "hins/nav/attitude.hpp"

namespace hins::app {

// The task table, read at a glance. Budgets are per run, in microseconds of the 10 ms cycle;
// their sum for tasks that can share a cycle must fit the period (checked by init()).
//   name            rate  phase  budget  what
//   sense           100     0    1500    one SI sample per channel from the seam; hybrid gyro/ABINS rate
//   aiding          100     0     300    drain GNSS fixes and altimeter samples
//   alignment       100     0     300    levelling at rest; at its end both channels start
//   nav_corrected   100     0    1500    corrected channel: compensated strapdown, covariance, fixes
//   modes           100     0     100    flight-mode machine (BIT, align, ready, launch, GNSS lost)
//   nav_autonomous  100     0    2500    autonomous channel: slaved until launch, then inertial + altitude loop
//   publish         100     0     300    NavOutput for the recorder (the selected solution)
//   telemetry       100     0     800    the CAN frames due this cycle, one ground command (docs/telemetry.md)
std::array<sched::Task, FirmwareApp::kTaskCount> FirmwareApp::task_table() {
  return {{
      {kTaskNames[0], 100, 0, 1500, &FirmwareApp::task_sense, this},
      {kTaskNames[1], 100, 0, 300, &FirmwareApp::task_aiding, this},
      {kTaskNames[2], 100, 0, 300, &FirmwareApp::task_alignment, this},
      {kTaskNames[3], 100, 0, 1500, &FirmwareApp::task_nav_corrected, this},
      {kTaskNames[4], 100, 0, 100, &FirmwareApp::task_modes, this},
      {kTaskNames[5], 100, 0, 2500, &FirmwareApp::task_nav_autonomous, this},
      {kTaskNames[6], 100, 0, 300, &FirmwareApp::task_publish, this},
      {kTaskNames[7], 100, 0, 800, &FirmwareApp::task_telemetry, this},
  }};
}

FirmwareApp::FirmwareApp(const FirmwareConfig& cfg, const FirmwarePorts& ports)
    : cfg_(cfg),
      ports_(ports),
      tasks_(task_table()),
      scheduler_(tasks_, ports.clock, 1000000u / cfg.cycle_us, ports.task_observer),
      roll_(cfg.roll),
      telemetry_(ports.can != nullptr ? *ports.can : static_cast<hal::CanBus&>(no_bus_)) {}

ConfigCheck FirmwareApp::init() {
  ConfigCheck c = check_config(cfg_);
  if (!c.ok) return c;
  const sched::TableCheck t = scheduler_.validate();
  if (t.error != sched::TableError::ok) return {false, "task table", "a valid table (see firmware_app.cpp)"};
  if (!telemetry::check_schedule(telemetry::default_schedule()).ok)
    return {false, "telemetry schedule", "a schedule within the bus-load budget"};
  const abins::AbinsCheck a = rate_switch_.init(cfg_.abins);
  if (!a.ok()) return {false, "abins.geometry", abins::to_string(a.rule)};
  // Honest health: what flies is computed from what was given, never assumed.
  const abins::CalibrationState cal = rate_switch_.calibration_intake().state;
  calibration_rejected_ = loaded_.calibration_file_rejected || cal == abins::CalibrationState::rejected;
  calibration_ok_ = cal == abins::CalibrationState::calibrated || !cfg_.require_calibration;
  calib_checksum_ = cal == abins::CalibrationState::calibrated ? cfg_.abins.module_calibration.crc : 0;
  alignment_.reset();
  roll_.reset();
  autonomous_mode_ = ChannelMode::align;
  handed_over_ = false;
  corrected_.stop();
  modes_.reset(cfg_.modes, ports_.clock.now_us());
  alt_loop_.reset(cfg_.altitude_aiding);
  return {};
}

void FirmwareApp::run_cycle(const hal::TickResult& tick) {
  // Missed ticks lose no motion: each missed cycle's interval, oldest first, from the source's
  // backlog (docs/navigation.md, "Missed ticks and missing samples").
  const std::uint32_t n = tick.missed < kMaxCatchUpCycles ? tick.missed : kMaxCatchUpCycles;
  for (std::uint32_t k = n; k > 0; --k)
    catch_up(tick.tick_time_us - static_cast<std::int64_t>(k) * static_cast<std::int64_t>(cfg_.cycle_us));
  cycle_end_us_ = tick.tick_time_us;
  scheduler_.run_cycle(tick.missed);
}

void FirmwareApp::task_sense(void* self) { static_cast<FirmwareApp*>(self)->sense(); }
void FirmwareApp::task_aiding(void* self) { static_cast<FirmwareApp*>(self)->aiding(); }
void FirmwareApp::task_alignment(void* self) { static_cast<FirmwareApp*>(self)->alignment(); }
void FirmwareApp::task_nav_corrected(void* self) { static_cast<FirmwareApp*>(self)->nav_corrected(); }
void FirmwareApp::task_modes(void* self) { static_cast<FirmwareApp*>(self)->update_modes(); }
void FirmwareApp::task_nav_autonomous(void* self) { static_cast<FirmwareApp*>(self)->nav_autonomous(); }
void FirmwareApp::task_publish(void* self) { static_cast<FirmwareApp*>(self)->publish(); }
void FirmwareApp::task_telemetry(void* self) { static_cast<FirmwareApp*>(self)->telemetry(); }

void FirmwareApp::note_read(bool got, const sensing::CycleSample& s) {
  saturated_slot_ = (saturated_slot_ + 1) % saturated_recent_.size();
  saturated_recent_[saturated_slot_] = got ? sensing::saturated_channels(s) : 0;
  if (!got) {
    ++inputs_.missing_samples;
    return;
  }
  ++inputs_.samples;
  if (s.health != 0) ++inputs_.unhealthy_samples;
  if (saturated_recent_[saturated_slot_] != 0) ++inputs_.saturated_samples;
}

void FirmwareApp::sense() {
  const bool got = ports_.samples.read(cycle_end_us_, incoming_);
  note_read(got, incoming_);
  if (!got) {
    have_sample_ = false;
    return;
  }
  integrate(incoming_);
}

void FirmwareApp::integrate(const sensing::CycleSample& s) {
  // A gap since the last integrated sample (dropped samples, missed ticks past the backlog):
  // the strapdown, the coning term and the hybrid switch would otherwise lose its motion and
  // pair the sample with a stale predecessor. Only while navigating: levelling takes no
  // invented samples.
  if (integrated_any_ && is_navigating(autonomous_mode_) && s.t_us - s.dt_us > sample_.t_us) bridge(s);
  take(s);
}

void FirmwareApp::take(const sensing::CycleSample& s) {
  sample_ = s;
  have_sample_ = true;
  integrated_any_ = true;
  // The seam carries interval averages over (t - dt, t]; increments are average * dt exactly,
  // which is what an integrating IMU delivers (HIGH-SPIN-NOTES item 1).
  const double dt_s = static_cast<double>(sample_.dt_us) * 1e-6;
  increment_.dt_s = dt_s;
  increment_.dtheta_rad = sample_.gyro_radps * dt_s;
  increment_.dv_mps = sample_.acc_mps2 * dt_s;
  // The autonomous channel's rates: the hybrid switch (eq. (3) pairs above abins.switch_dps).
  rate_ = rate_switch_.update(sample_);
  autonomous_increment_ = increment_;
  autonomous_increment_.dtheta_rad = rate_.omega_b_radps * dt_s;
}

void FirmwareApp::navigate_interval(const sensing::CycleSample& s, std::int64_t cycle_end_us) {
  const std::int64_t end = cycle_end_us_;
  const std::size_t fixes = fix_count_, alts = alt_count_;
  cycle_end_us_ = cycle_end_us;
  fix_count_ = 0;  // aiding waits for the tick's own cycle
  alt_count_ = 0;
  take(s);
  alignment();
  nav_corrected();
  update_modes();
  nav_autonomous();
  cycle_end_us_ = end;
  fix_count_ = fixes;
  alt_count_ = alts;
}

void FirmwareApp::catch_up(std::int64_t cycle_end_us) {
  cycle_end_us_ = cycle_end_us;
  const bool got = ports_.samples.read(cycle_end_us, incoming_);
  note_read(got, incoming_);
  if (!got) return;  // gone from the backlog too: bridged at the next sample
  ++inputs_.caught_up_samples;
  if (integrated_any_ && is_navigating(autonomous_mode_) && incoming_.t_us - incoming_.dt_us > sample_.t_us)
    bridge(incoming_);
  navigate_interval(incoming_, cycle_end_us);
}

void FirmwareApp::bridge(const sensing::CycleSample& next) {
  const sensing::CycleSample prev = sample_;
  const std::int64_t from = prev.t_us, gap = next.t_us - next.dt_us - prev.t_us;
  const auto period = static_cast<std::int64_t>(cfg_.cycle_us);
  std::int64_t steps = (gap + period / 2) / period;
  if (steps < 1) steps = 1;
  if (steps > kMaxBridgeSteps) steps = kMaxBridgeSteps;
  const std::int64_t latency = cycle_end_us_ - next.t_us;  // the seam's lag behind the tick
  // Each source's value is an interval average, i.e. the rate at the interval's centre for a
  // linear motion: interpolate linearly between the two centres.
  const double c_prev = static_cast<double>(prev.t_us) - 0.5 * static_cast<double>(prev.dt_us);
  const double c_next = static_cast<double>(next.t_us) - 0.5 * static_cast<double>(next.dt_us);
  for (std::int64_t j = 1; j <= steps; ++j) {
    const std::int64_t t0 = from + gap * (j - 1) / steps, t1 = from + gap * j / steps;
    const double w = (0.5 * static_cast<double>(t0 + t1) - c_prev) / (c_next - c_prev);
    sensing::CycleSample& b = bridged_;
    b = sensing::CycleSample{};
    b.t_us = t1;
    b.dt_us = t1 - t0;
    b.gyro_radps = prev.gyro_radps + w * (next.gyro_radps - prev.gyro_radps);
    b.acc_mps2 = prev.acc_mps2 + w * (next.acc_mps2 - prev.acc_mps2);
    for (int i = 0; i < sensing::kRedundantChannels; ++i)
      b.a_mps2[i] = prev.a_mps2[i] + w * (next.a_mps2[i] - prev.a_mps2[i]);
    b.has_chip_axes = prev.has_chip_axes && next.has_chip_axes;
    if (b.has_chip_axes)
      for (int i = 0; i < sensing::kChipAxes; ++i) b.b_mps2[i] = prev.b_mps2[i] + w * (next.b_mps2[i] - prev.b_mps2[i]);
    b.health = prev.health | next.health | sensing::kInterpolated;
    b.saturated = prev.saturated | next.saturated;
    ++inputs_.bridged_intervals;
    navigate_interval(b, t1 + latency);
  }
}

void FirmwareApp::aiding() {
  fix_count_ = 0;
  if (ports_.gnss != nullptr) {
    sensing::GnssFix fix;
    while (fix_count_ < kMaxFixesPerCycle && ports_.gnss->poll(cycle_end_us_, fix)) {
      fixes_[fix_count_++] = fix;
      ++inputs_.gnss_fixes;
    }
  }
  alt_count_ = 0;
  if (ports_.altimeter != nullptr) {
    sensing::AltSample a;
    while (alt_count_ < kMaxAltPerCycle && ports_.altimeter->poll(cycle_end_us_, a)) {
      alts_[alt_count_++] = a;
      ++inputs_.alt_samples;
    }
  }
}

void FirmwareApp::alignment() {
  if (!have_sample_ || !aligning()) return;  // a missing sample is flagged, never levelled on as rest
  // A launch (or any fault) before the levelling finished: the attitude is unknown, and
  // levelling on the boost would make it wrong. Refuse to navigate.
  if (modes_.mode() == modes::FlightMode::fault) {
    autonomous_mode_ = ChannelMode::align_failed;
    return;
  }
  alignment_.add(increment_);
  // The rest ends duration_s after its start (power-up, t = 0 on the firmware clock, or a ground
  // command), however late the first sample came (the sensors' self-tests take time):
  // levelling must not see the launch.
  const auto align_us = static_cast<std::int64_t>(cfg_.alignment.duration_s * 1e6 + 0.5);
  if (sample_.t_us < alignment_start_us_ + align_us) return;
  const AlignmentConfig& a = cfg_.alignment;
  // Too few samples at rest to level (sensors late or missing): refuse to navigate rather
  // than level on the launch.
  if (!alignment_.solve(a.lat_rad, a.lon_rad, a.h_m, a.yaw_rad, levelled_)) {
    autonomous_mode_ = ChannelMode::align_failed;
    return;
  }
  autonomous_.reset(levelled_);
  autonomous_mode_ = ChannelMode::gyro;
  alt_loop_.reset(cfg_.altitude_aiding);
  // An invalid filter configuration was refused by init(); start() cannot fail here.
  if (cfg_.corrected.enabled) (void)corrected_.start(levelled_, sample_.t_us, cfg_.corrected.filter);
}

void FirmwareApp::nav_corrected() {
  fix_used_this_cycle_ = false;
  if (have_sample_) corrected_.step(increment_, sample_.t_us);
  for (std::size_t i = 0; i < fix_count_; ++i) {
    fix_results_[i] = corrected_.fuse(fixes_[i]);  // not_initialised before the channel runs
    if (fix_results_[i].error == fusion::FixError::not_initialised) continue;
    if (fix_results_[i].used()) {
      fix_used_this_cycle_ = true;
      last_fix_used_us_ = cycle_end_us_;
      ++inputs_.gnss_fixes_used;
    } else {
      ++inputs_.gnss_fixes_refused;
    }
  }
}

void FirmwareApp::update_modes() {
  modes::FlightModeInputs in;
  in.t_us = cycle_end_us_;
  in.bit = bit_;
  in.bit.calibration_ok = bit_.calibration_ok && calibration_ok_;
  in.imu_sample = have_sample_;
  if (have_sample_) in.f_b_mps2 = sample_.acc_mps2;
  in.alignment_done = is_navigating(autonomous_mode_);
  in.gnss_fix_used = fix_used_this_cycle_;
  modes_.update(in);
}

namespace {
// The autonomous channel navigates on the roll-axis rate the hybrid switch chose.
ChannelMode navigating_on(abins::RateSource source) {
  return source == abins::RateSource::abins ? ChannelMode::abins : ChannelMode::gyro;
}
}  // namespace

void FirmwareApp::nav_autonomous() {
  if (!have_sample_ || !is_navigating(autonomous_mode_)) return;
  // The seed's hand-over (SEED-METHOD.md chapter 4): on the ground the autonomous channel is the
  // corrected one; from the launch on it is inertial, so that no receiver fault after launch can
  // reach it. The launch is confirmed only launch_persistence_s later, so the channel stops
  // following at the first sample of a launch-like run and integrates it on its own; a knock
  // that does not persist hands it back to the corrected state. The state taken over is the
  // corrected one at the launch itself, not one a fix has moved since.
  if (!handed_over_ && corrected_.running()) {
    if (!modes_.launched() && !modes_.launch_pending()) {
      autonomous_.mutable_state() = corrected_.state();
      autonomous_mode_ = navigating_on(rate_.source);
      return;
    }
  }
  handed_over_ = modes_.launched() || !corrected_.running();
  autonomous_.update(roll_.condition(autonomous_increment_));
  nav::NavState& s = autonomous_.mutable_state();
  for (std::size_t i = 0; i < alt_count_; ++i) (void)alt_loop_.add_sample(s, sample_.t_us, alts_[i]);
  alt_loop_.correct(s, sample_.t_us, autonomous_increment_.dt_s);
  // The roll measurement's expected lift carries the Coriolis tilt 2 Omega x v (0.26 deg at
  // 400 m/s), so its velocity's error tilts it: -0.00065 deg per m/s north. While GNSS is valid
  // the corrected velocity gives it, and its change over 4 s the manoeuvre's acceleration (a
  // 3 m/s^2 turn tilts the lift 17 deg); the channel's own position and velocity take no fix.
  const bool gnss = gnss_valid();
  lift_acceleration_.update(sample_.t_us, corrected_.state().v_ned_mps, gnss);
  // An interpolated interval carries no measurement of the lift's phase (the lateral signal
  // turns 3.6 deg per cycle at 360 deg/s): the roll correction waits for a measured one.
  if ((sample_.health & sensing::kInterpolated) == 0)
    roll_.correct(sample_, gnss ? corrected_.state().v_ned_mps : s.v_ned_mps, lift_acceleration_, s);
  autonomous_mode_ = navigating_on(rate_.source);
}

bool FirmwareApp::gnss_valid() const {
  if (!corrected_.running() || last_fix_used_us_ < 0) return false;
  return static_cast<double>(cycle_end_us_ - last_fix_used_us_) * 1e-6 < cfg_.modes.gnss_lost_after_s;
}

namespace {

// While aligning: the configured position at rest and the levelling so far.
nav::NavState aligning_state(const nav::StaticAlignment& alignment, const AlignmentConfig& c) {
  nav::NavState s;
  if (!alignment.solve(c.lat_rad, c.lon_rad, c.h_m, c.yaw_rad, s)) {
    s.lat_rad = c.lat_rad;
    s.lon_rad = c.lon_rad;
    s.h_m = c.h_m;
  }
  return s;
}

void set_channel(ChannelOutput& out, ChannelMode mode, const nav::NavState& s) {
  out.mode = mode;
  out.state = s;
  out.euler_rad = nav::euler_from_dcm(s.q_nb.toRotationMatrix());
}

}  // namespace

void FirmwareApp::publish() {
  // The solution is valid at the end of the sample's interval, which on the device path lags
  // the tick by a cycle (the chips' filters still hold the newest samples at the tick).
  output_.t_us = have_sample_ ? sample_.t_us : cycle_end_us_;
  output_.sample_ok = have_sample_;
  output_.sample_health = have_sample_ ? sample_.health : 0;
  output_.flight_mode = modes_.mode();
  output_.launch_t_us = modes_.launch_time_us();
  output_.gnss_valid = gnss_valid();
  output_.altitude_aided = handed_over_ && alt_loop_.active(output_.t_us);

  const bool navigating = is_navigating(autonomous_mode_);
  const nav::NavState a = navigating ? autonomous_.state() : aligning_state(alignment_, cfg_.alignment);
  set_channel(output_.autonomous, autonomous_mode_, a);
  if (!cfg_.corrected.enabled) {
    output_.corrected.mode = ChannelMode::off;
  } else if (corrected_.running()) {
    set_channel(output_.corrected, ChannelMode::gyro, corrected_.state());  // gyros, never ABINS
  } else {
    set_channel(output_.corrected, autonomous_mode_, a);  // aligning (or failed): the same levelling
  }

  // The seed's recommendation: position and velocity from the corrected channel while GNSS is
  // valid, from the autonomous one otherwise; attitude from the autonomous channel always (its
  // roll comes from ABINS and the extremum correction, the corrected channel's from the x-gyro,
  // whose scale factor the filter only learns slowly). Without ABINS and roll correction (the
  // standard INS) the autonomous roll runs away instead, and the corrected attitude is taken
  // while GNSS is valid (docs/navigation.md).
  nav::NavState sel = a;
  output_.selected_position = navigating ? PositionSource::autonomous : PositionSource::none;
  if (navigating && output_.gnss_valid) {
    const nav::NavState& c = corrected_.state();
    sel.lat_rad = c.lat_rad;
    sel.lon_rad = c.lon_rad;
    sel.h_m = c.h_m;
    sel.v_ned_mps = c.v_ned_mps;
    output_.selected_position = PositionSource::corrected;
    const bool hybrid = cfg_.abins.enabled || cfg_.roll.method != roll::RollCorrectionMethod::off;
    if (!hybrid) sel.q_nb = c.q_nb;
  }
  set_channel(output_.selected, autonomous_mode_, sel);
}

namespace {

telemetry::AttitudeMode attitude_mode(ChannelMode m) {
  switch (m) {
    case ChannelMode::off: return telemetry::AttitudeMode::off;
    case ChannelMode::align:
    case ChannelMode::align_failed: return telemetry::AttitudeMode::align;
    case ChannelMode::gyro: return telemetry::AttitudeMode::gyro;
    case ChannelMode::abins: return telemetry::AttitudeMode::abins;
  }
  return telemetry::AttitudeMode::off;
}

telemetry::SolutionSource solution_source(PositionSource p) {
  switch (p) {
    case PositionSource::none: return telemetry::SolutionSource::none;
    case PositionSource::corrected: return telemetry::SolutionSource::corrected;
    case PositionSource::autonomous: return telemetry::SolutionSource::autonomous;
  }
  return telemetry::SolutionSource::none;
}

telemetry::FlightMode flight_mode(modes::FlightMode m) {
  switch (m) {
    case modes::FlightMode::bit: return telemetry::FlightMode::built_in_test;
    case modes::FlightMode::align: return telemetry::FlightMode::alignment;
    case modes::FlightMode::ready: return telemetry::FlightMode::ready;
    case modes::FlightMode::flight: return telemetry::FlightMode::flight;
    case modes::FlightMode::gnss_lost: return telemetry::FlightMode::flight_gnss_lost;
    case modes::FlightMode::fault: return telemetry::FlightMode::fault;
  }
  return telemetry::FlightMode::fault;
}

void fill_channel(const ChannelOutput& c, const Eigen::Vector3d& rates, telemetry::ChannelTelemetry& t) {
  t.mode = attitude_mode(c.mode);
  const bool nav = is_navigating(c.mode);
  t.attitude_valid = nav;
  t.rates_valid = nav;
  t.velocity_valid = nav;
  t.position_valid = nav;
  t.lat_rad = c.state.lat_rad;
  t.lon_rad = c.state.lon_rad;
  t.h_m = c.state.h_m;
  t.v_ned_mps = c.state.v_ned_mps;
  t.euler_rad = c.euler_rad;
  t.omega_ib_b_radps = rates;
}

}  // namespace

void FirmwareApp::telemetry() {
  telemetry::TelemetryInput& in = telemetry_in_;
  const sched::CycleStats& cs = scheduler_.cycle_stats();
  in.cycle = static_cast<std::uint32_t>(scheduler_.cycle_index());
  in.tov_us = output_.t_us;
  in.uptime_us = cycle_end_us_;
  const Eigen::Vector3d rates = have_sample_ ? sample_.gyro_radps : Eigen::Vector3d::Zero();
  fill_channel(output_.selected, rates, in.channel(telemetry::Channel::selected));
  fill_channel(output_.autonomous, rates, in.channel(telemetry::Channel::autonomous));
  fill_channel(output_.corrected, rates, in.channel(telemetry::Channel::corrected));
  in.selected_source = solution_source(output_.selected_position);
  in.flight_mode = flight_mode(output_.flight_mode);
  in.in_flight = modes_.launched();
  in.sample_ok = output_.sample_ok;
  in.sample_health = output_.sample_health;
  in.missing_samples = inputs_.missing_samples;
  in.unhealthy_samples = inputs_.unhealthy_samples;
  in.saturated_recent = 0;
  for (std::uint32_t m : saturated_recent_) in.saturated_recent |= m;
  in.saturated_samples = inputs_.saturated_samples;
  in.scheduler.cycle_us = cfg_.cycle_us;
  in.scheduler.last_cycle_us = cs.last_cycle_us;
  in.scheduler.max_cycle_us = cs.max_cycle_us;
  in.scheduler.cycle_overruns = cs.cycle_overruns;
  std::uint32_t task_overruns = 0;
  for (std::size_t i = 0; i < scheduler_.size(); ++i) task_overruns += scheduler_.task_stats(i).overruns;
  in.scheduler.task_overruns = task_overruns;
  in.scheduler.missed_ticks = cs.missed_ticks;
  in.calibration_rejected = calibration_rejected_;
  in.identity.version_major = HINS_VERSION_MAJOR;
  in.identity.version_minor = HINS_VERSION_MINOR;
  in.identity.version_patch = HINS_VERSION_PATCH;
  in.identity.config_checksum = loaded_.config_checksum;
  in.identity.calib_checksum = calib_checksum_;
  telemetry_.send_due(in);
  // Ground commands are judged on the in_flight the MODE frame reports; set_mode is refused as
  // unsupported (forcing an attitude source would outlast the ground and override the switch).
  const telemetry::CommandConditions conditions{
      !in.in_flight, telemetry::command_bit(telemetry::CommandCode::start_alignment) |
                         telemetry::command_bit(telemetry::CommandCode::reset)};
  if (const auto command = telemetry_.service_commands(conditions)) execute(*command);
}

// An accepted ground command (docs/telemetry.md), on the ground only (before the launch). The
// alignment restarts at rest from now, and with it both channels and the flight modes (which
// pass the stored built-in test again and clear a fault latched on the ground); reset also
// restarts the hybrid switch (its state and switch counters, checked at init()). The input
// counters stay: they count since power-up, and receivers take differences.
void FirmwareApp::execute(const telemetry::Command& command) {
  switch (command.code) {
    case telemetry::CommandCode::reset:
      static_cast<void>(rate_switch_.init(cfg_.abins));
      [[fallthrough]];
    case telemetry::CommandCode::start_alignment:
      alignment_.reset();
      autonomous_mode_ = ChannelMode::align;
      alignment_start_us_ = cycle_end_us_;
      corrected_.stop();
      last_fix_used_us_ = -1;
      handed_over_ = false;
      alt_loop_.reset(cfg_.altitude_aiding);
      modes_.reset(cfg_.modes, cycle_end_us_);
      roll_.reset();
      lift_acceleration_.reset();
      return;
    case telemetry::CommandCode::set_mode: return;  // not in the executable set above
  }
}

}  // namespace hins::app
