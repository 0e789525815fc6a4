#include "hins/sim/lockstep_runner.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>

#include "hins/app/board_firmware.hpp"
#include "hins/drivers/gnss_receiver_driver.hpp"
#include "hins/sim/simulated_gnss_receiver.hpp"
#include "hins/sim/simulated_board.hpp"

#include "hins/sim/allocation_counter.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/injected_sources.hpp"
#include "hins/sim/recording_can_bus.hpp"

namespace hins::sim {

LockstepRunner::LockstepRunner(const app::FirmwareConfig& fw, TaskCostModel cost, CycleInputProvider& provider,
                               RunLogs& logs, std::optional<DeviceBoardSetup> devices,
                               std::optional<GnssReceiverSetup> gnss_receiver)
    : fw_(fw),
      cost_(std::move(cost)),
      provider_(provider),
      logs_(logs),
      devices_(devices),
      gnss_receiver_(gnss_receiver) {}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string failed_chips(const drivers::ReferenceBoardSampleSource::StartReport& r) {
  std::string s;
  for (const auto& c : r.chips) {
    if (c.ok) continue;
    char b[160];
    std::snprintf(b, sizeof b, "%s%s (%s): %s, register 0x%02x read 0x%02x expected 0x%02x", s.empty() ? "" : "; ",
                  c.chip, c.part, c.what, c.reg, c.read, c.expected);
    s += b;
  }
  return s;
}

}  // namespace

LockstepResult LockstepRunner::run() {
  SimClock clock;
  CostModelObserver observer(clock, cost_);
  InjectedSampleSource samples;
  InjectedGnssSource gnss;
  InjectedAltSource alt;
  RecordingCanBus can(clock);
  // On the GNSS byte path the firmware's fixes come from its receiver driver.
  std::unique_ptr<drivers::GnssReceiverDriver> gnss_driver;
  sensing::GnssFixSource* gnss_source = &gnss;
  if (gnss_receiver_) {
    SimulatedGnssReceiver& rx = *gnss_receiver_->receiver;
    gnss_driver = std::make_unique<drivers::GnssReceiverDriver>(rx.serial(), gnss_receiver_->use_pps ? &rx.pps() : nullptr,
                                                                drivers::GnssDriverConfig{});
    if (gnss_driver->start() != hal::Status::ok) throw std::runtime_error("GNSS receiver driver failed to start");
    gnss_source = gnss_driver.get();
  }
  // The firmware object is created once, before the loop (on a board it is a static).
  std::unique_ptr<app::BoardFirmware> board_firmware;
  std::unique_ptr<app::FirmwareApp> injected_firmware;
  app::FirmwareApp* firmware = nullptr;
  if (devices_) {
    board_firmware = std::make_unique<app::BoardFirmware>(fw_, devices_->board->bus(), devices_->config, clock, gnss_source,
                                                          &alt, &observer, &can);
    const auto& report = board_firmware->start_sensors(true);
    if (!report.ok()) throw std::runtime_error("sensor built-in test failed: " + failed_chips(report));
    firmware = &board_firmware->app();
  } else {
    injected_firmware = std::make_unique<app::FirmwareApp>(fw_, app::FirmwarePorts{clock, samples, gnss_source, &alt, &observer, &can});
    firmware = injected_firmware.get();
    // Samples injected after the drivers: there are no chips to test, so every test passed.
    firmware->report_built_in_test(modes::all_tests_passed());
  }
  const app::ConfigCheck check = firmware->init();
  if (!check.ok)
    throw InputError(std::string("firmware configuration: ") + check.field + " must be " + check.allowed);
  observer.bind(firmware->scheduler());

  const std::int64_t period_us = fw_.cycle_us;
  CycleInputs in;
  in.fixes.reserve(16);
  in.alts.reserve(16);
  std::array<NavErrorStats, 3> stats;
  FusionConsistency consistency;
  modes::FlightModeTransition last_transition = firmware->flight_modes().last_transition();
  // Truth of the last few cycles: on the device path the solution is valid a cycle before the tick.
  std::deque<std::pair<std::int64_t, NavRow>> recent_truth;
  LockstepResult r;
  double host_total_us = 0;

  std::uint32_t missed = 0;  // ticks unserved since the last cycle ran ([sim.faults])
  for (std::int64_t k = 1;; ++k) {
    const std::int64_t t_us = k * period_us;
    in.has_sample = false;
    in.tick_missed = false;
    in.fixes.clear();
    in.alts.clear();
    in.truth.reset();
    in.truth_point.reset();
    if (!provider_.next(t_us, in)) break;

    // What reached the seam while ticks went unserved waits for the next cycle that runs.
    if (missed == 0) {
      samples.clear();
      gnss.clear();
      alt.clear();
    }
    if (in.has_sample) samples.set(in.sample);
    for (const auto& f : in.fixes) gnss.push(f);
    for (const auto& a : in.alts) alt.push(a);

    clock.advance_to(t_us);
    if (devices_) devices_->board->advance_to(t_us);
    if (gnss_receiver_ && in.truth_point) gnss_receiver_->receiver->advance_to(t_us, *in.truth_point);
    if (in.tick_missed) {
      ++missed;
      for (const auto& a : in.alts) logs_.alt(a);
      if (in.truth) {
        logs_.truth(*in.truth);
        recent_truth.emplace_back(t_us, *in.truth);
        if (recent_truth.size() > 4) recent_truth.pop_front();
      }
      continue;
    }
    const auto wall0 = std::chrono::steady_clock::now();
    AllocationCounter::start();
    firmware->run_cycle(hal::TickResult{t_us, missed});
    missed = 0;
    r.heap_allocations_in_loop += AllocationCounter::stop();
    const double wall_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall0).count();
    host_total_us += wall_us;
    r.host_max_cycle_us = std::max(r.host_max_cycle_us, wall_us);
    ++r.cycles;
    if (progress_ && k % kProgressCycles == 0) progress_(t_us);

    for (const hal::CanFrame& f : can.take_sent()) logs_.can_frame(f);
    const app::NavOutput& out = firmware->output();
    if (out.sample_ok) logs_.sample(firmware->sample());  // what the firmware navigated on
    for (std::size_t i = 0; i < firmware->fix_count(); ++i) logs_.gnss(firmware->fix(i));  // as decoded
    for (const auto& a : in.alts) logs_.alt(a);
    if (out.sample_ok) logs_.nav(out);  // a cycle without a sample does not advance the solution
    if (out.sample_ok) logs_.roll_corrections(firmware->roll_correction().result());
    if (in.truth) {
      logs_.truth(*in.truth);
      recent_truth.emplace_back(t_us, *in.truth);
      if (recent_truth.size() > 4) recent_truth.pop_front();
    }
    const NavRow* truth = nullptr;
    for (const auto& [tt, row] : recent_truth)
      if (tt == out.t_us) truth = &row;
    const modes::FlightModeTransition& tr = firmware->flight_modes().last_transition();
    if (tr.t_us != last_transition.t_us || tr.to != last_transition.to) {
      r.mode_transitions.push_back({static_cast<double>(tr.t_us) / 1e6, modes::to_string(tr.from), modes::to_string(tr.to),
                                    modes::to_string(tr.reason)});
      last_transition = tr;
    }
    // The filter's verdict on each fix, and (with truth) its NEES after the cycle's updates.
    bool fix_used = false;
    for (std::size_t i = 0; i < firmware->fix_count(); ++i) fix_used = fix_used || firmware->fix_result(i).used();
    NeesEpoch nees{kNaN, kNaN, kNaN};
    if (fix_used && truth != nullptr && out.sample_ok) nees = consistency.add_epoch(firmware->corrected(), *truth);
    for (std::size_t i = 0; i < firmware->fix_count(); ++i) {
      const fusion::UpdateResult& fr = firmware->fix_result(i);
      if (fr.error == fusion::FixError::not_initialised) continue;
      consistency.add_nis(fr);
      const bool last_used = fr.used() && i + 1 == firmware->fix_count();
      logs_.fusion_fix(firmware->fix(i), fr, last_used ? nees : NeesEpoch{kNaN, kNaN, kNaN}, firmware->corrected().filter());
    }
    if (truth != nullptr && out.sample_ok) {
      logs_.errors(out, *truth);
      const app::ChannelOutput* channels[3] = {&out.corrected, &out.autonomous, &out.selected};
      for (int c = 0; c < 3; ++c) {
        const app::ChannelMode m = channels[c]->mode;
        if (app::is_navigating(m))
          stats[static_cast<std::size_t>(c)].add(nav_row(*channels[c], out.t_us), *truth);
      }
    }
  }
  logs_.close();

  const sched::CyclicExecutive& ex = firmware->scheduler();
  r.sim_cycles = ex.cycle_stats();
  r.host_mean_cycle_us = r.cycles ? host_total_us / static_cast<double>(r.cycles) : 0;
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const sched::Task& t = ex.task(i);
    r.tasks.push_back({t.name, t.rate_hz, t.budget_us, ex.task_stats(i), observer.host_times().at(i)});
  }
  r.inputs = firmware->inputs();
  r.abins_enabled = fw_.abins.enabled;
  r.abins_switch_count = firmware->rate_switch().switch_count();
  r.abins_calibration = abins::to_string(firmware->rate_switch().calibration_intake().state);
  r.abins_calibration_check = calib::to_string(firmware->rate_switch().calibration_intake().check);
  r.abins_time_in_abins_s = firmware->rate_switch().time_in_abins_s();
  r.roll_method = roll::to_string(fw_.roll.method);
  r.roll_corrections = firmware->roll_correction().corrections();
  r.roll_rejected = firmware->roll_correction().rejected();
  r.distance_m = provider_.distance_m();
  r.final_flight_mode = modes::to_string(firmware->flight_modes().mode());
  if (firmware->flight_modes().launched())
    r.launch_t_s = static_cast<double>(firmware->flight_modes().launch_time_us()) / 1e6;
  r.corrected_enabled = fw_.corrected.enabled;
  r.fusion_counters = firmware->corrected().filter().counters();
  r.fusion_consistency = consistency.summary();
  r.altitude_aiding_enabled = fw_.altitude_aiding.enabled;
  r.altitude_aiding = firmware->altitude_aiding().counters();
  std::optional<ChannelErrorSummary>* outs[3] = {&r.corrected, &r.autonomous, &r.selected};
  for (std::size_t c = 0; c < 3; ++c)
    if (stats[c].rows() > 0) *outs[c] = stats[c].summary(r.distance_m);
  return r;
}

}  // namespace hins::sim
