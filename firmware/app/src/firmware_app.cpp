#include "hins/app/firmware_app.hpp"

#include "hins/nav/attitude.hpp"

namespace hins::app {

// The task table, read at a glance. Budgets are per run, in microseconds of the 10 ms cycle;
// their sum for tasks that can share a cycle must fit the period (checked by init()).
//   name            rate  phase  budget  what
//   sense           100     0    1500    one SI sample per channel from the seam; hybrid gyro/ABINS rate
//   nav_autonomous  100     0    2500    alignment, then the strapdown step
//   aiding          100     0     500    drain GNSS fixes and altimeter samples
//   publish         100     0     300    NavOutput for the recorder
//   telemetry       100     0     800    the CAN frames due this cycle (docs/telemetry.md)
std::array<sched::Task, FirmwareApp::kTaskCount> FirmwareApp::task_table() {
  return {{
      {kTaskNames[0], 100, 0, 1500, &FirmwareApp::task_sense, this},
      {kTaskNames[1], 100, 0, 2500, &FirmwareApp::task_nav_autonomous, this},
      {kTaskNames[2], 100, 0, 500, &FirmwareApp::task_aiding, this},
      {kTaskNames[3], 100, 0, 300, &FirmwareApp::task_publish, this},
      {kTaskNames[4], 100, 0, 800, &FirmwareApp::task_telemetry, this},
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
  alignment_.reset();
  roll_.reset();
  autonomous_mode_ = ChannelMode::align;
  return {};
}

void FirmwareApp::run_cycle(const hal::TickResult& tick) {
  cycle_end_us_ = tick.tick_time_us;
  scheduler_.run_cycle(tick.missed);
}

void FirmwareApp::task_sense(void* self) { static_cast<FirmwareApp*>(self)->sense(); }
void FirmwareApp::task_nav_autonomous(void* self) { static_cast<FirmwareApp*>(self)->nav_autonomous(); }
void FirmwareApp::task_aiding(void* self) { static_cast<FirmwareApp*>(self)->aiding(); }
void FirmwareApp::task_publish(void* self) { static_cast<FirmwareApp*>(self)->publish(); }
void FirmwareApp::task_telemetry(void* self) { static_cast<FirmwareApp*>(self)->telemetry(); }

void FirmwareApp::sense() {
  have_sample_ = ports_.samples.read(cycle_end_us_, sample_);
  if (!have_sample_) {
    ++inputs_.missing_samples;
    return;
  }
  ++inputs_.samples;
  if (sample_.health != 0) ++inputs_.unhealthy_samples;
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

void FirmwareApp::nav_autonomous() {
  if (!have_sample_) return;  // a missing sample is flagged, never integrated as zero motion
  if (autonomous_mode_ == ChannelMode::align_failed) return;
  if (autonomous_mode_ == ChannelMode::align) {
    alignment_.add(autonomous_increment_);
    // The rest ends duration_s after power-up (t = 0 on the firmware clock), however late the
    // first sample came (the sensors' self-tests take time): levelling must not see the launch.
    const auto align_us = static_cast<std::int64_t>(cfg_.alignment.duration_s * 1e6 + 0.5);
    if (sample_.t_us >= align_us) {
      nav::NavState s;
      const AlignmentConfig& a = cfg_.alignment;
      // Too few samples at rest to level (sensors late or missing): refuse to navigate rather
      // than level on the launch.
      if (alignment_.solve(a.lat_rad, a.lon_rad, a.h_m, a.yaw_rad, s)) {
        autonomous_.reset(s);
        autonomous_mode_ = ChannelMode::gyro;
      } else {
        autonomous_mode_ = ChannelMode::align_failed;
      }
    }
    return;
  }
  autonomous_.update(roll_.condition(autonomous_increment_));
  roll_.correct(sample_, autonomous_.state().v_ned_mps, autonomous_.mutable_state());
  autonomous_mode_ = rate_.source == abins::RateSource::abins ? ChannelMode::abins : ChannelMode::gyro;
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
  if (ports_.altimeter != nullptr) {
    while (ports_.altimeter->poll(cycle_end_us_, last_alt_)) ++inputs_.alt_samples;
  }
}

void FirmwareApp::publish() {
  // The solution is valid at the end of the sample's interval, which on the device path lags
  // the tick by a cycle (the chips' filters still hold the newest samples at the tick).
  output_.t_us = have_sample_ ? sample_.t_us : cycle_end_us_;
  output_.sample_ok = have_sample_;
  output_.sample_health = have_sample_ ? sample_.health : 0;
  ChannelOutput& a = output_.autonomous;
  a.mode = autonomous_mode_;
  if (autonomous_mode_ == ChannelMode::align || autonomous_mode_ == ChannelMode::align_failed) {
    // While aligning, publish the configured position at rest and the levelling so far.
    const AlignmentConfig& c = cfg_.alignment;
    nav::NavState s;
    if (!alignment_.solve(c.lat_rad, c.lon_rad, c.h_m, c.yaw_rad, s)) {
      s.lat_rad = c.lat_rad;
      s.lon_rad = c.lon_rad;
      s.h_m = c.h_m;
    }
    a.state = s;
  } else {
    a.state = autonomous_.state();
  }
  a.euler_rad = nav::euler_from_dcm(a.state.q_nb.toRotationMatrix());
  // Until GNSS fusion lands there is no corrected channel: the selected solution is the
  // autonomous one (the seed's rule for GNSS-invalid, and autonomous attitude always).
  output_.corrected.mode = ChannelMode::off;
  output_.selected = a;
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
  in.selected_source =
      is_navigating(output_.selected.mode) ? telemetry::SolutionSource::autonomous : telemetry::SolutionSource::none;
  in.flight_mode = is_navigating(output_.autonomous.mode) ? telemetry::FlightMode::flight : telemetry::FlightMode::alignment;
  in.in_flight = is_navigating(output_.autonomous.mode);
  in.sample_ok = output_.sample_ok;
  in.sample_health = output_.sample_health;
  in.missing_samples = inputs_.missing_samples;
  in.unhealthy_samples = inputs_.unhealthy_samples;
  in.scheduler.cycle_us = cfg_.cycle_us;
  in.scheduler.last_cycle_us = cs.last_cycle_us;
  in.scheduler.max_cycle_us = cs.max_cycle_us;
  in.scheduler.cycle_overruns = cs.cycle_overruns;
  std::uint32_t task_overruns = 0;
  for (std::size_t i = 0; i < scheduler_.size(); ++i) task_overruns += scheduler_.task_stats(i).overruns;
  in.scheduler.task_overruns = task_overruns;
  in.scheduler.missed_ticks = cs.missed_ticks;
  in.identity.version_major = 0;
  in.identity.version_minor = 1;
  in.identity.version_patch = 0;
  telemetry_.send_due(in);
}

}  // namespace hins::app
