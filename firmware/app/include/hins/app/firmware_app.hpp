#pragma once
// The one composition root of the firmware. Every object the flight software uses is a member
// here, and the FirmwareApp itself is allocated once (a static on a board, once at start-up in
// the simulator): nothing is allocated after init.
//
// Ports are the hal-side inputs: the clock, and the sensor-source seam (drivers on a board,
// device models or exact injection in simulation). From the seam on, every build runs this code.
#include <array>
#include <cstdint>

#include "hins/app/autonomous_roll_correction.hpp"
#include "hins/app/firmware_config.hpp"
#include "hins/app/nav_output.hpp"
#include "hins/hal/can.hpp"
#include "hins/hal/clock.hpp"
#include "hins/hal/tick.hpp"
#include "hins/fusion/corrected_channel.hpp"
#include "hins/modes/flight_mode.hpp"
#include "hins/nav/altitude_aiding_loop.hpp"
#include "hins/nav/static_alignment.hpp"
#include "hins/nav/strapdown.hpp"
#include "hins/roll/kinematic_acceleration_estimate.hpp"
#include "hins/sched/cyclic_executive.hpp"
#include "hins/sensing/aiding_samples.hpp"
#include "hins/sensing/cycle_sample.hpp"
#include "hins/telemetry/telemetry_scheduler.hpp"

namespace hins::app {

struct FirmwarePorts {
  const hal::MonotonicClock& clock;
  sensing::CycleSampleSource& samples;
  sensing::GnssFixSource* gnss = nullptr;   // optional
  sensing::AltSource* altimeter = nullptr;  // optional
  sched::TaskObserver* task_observer = nullptr;
  hal::CanBus* can = nullptr;               // telemetry bus; none: frames are not sent
};

// What the platform loaded before init(), for telemetry's identity and health: the checksum
// of its configuration files (CRC-32 of their text), and whether a calibration file it was
// given failed before reaching the firmware (unreadable, or its text checksum wrong), so that
// the nominal values fly.
struct LoadedFiles {
  std::uint32_t config_checksum = 0;
  bool calibration_file_rejected = false;
};

// Counters of what arrived through the ports (health, telemetry, summary).
struct InputCounters {
  std::uint32_t samples = 0;
  std::uint32_t missing_samples = 0;
  std::uint32_t unhealthy_samples = 0;
  std::uint32_t saturated_samples = 0;  // with a channel at full scale (sensing::saturated_channels)
  std::uint32_t caught_up_samples = 0;  // of samples: read for a missed tick's cycle (from the backlog)
  std::uint32_t bridged_intervals = 0;  // intervals no source delivered, interpolated (kInterpolated)
  std::uint32_t gnss_fixes = 0;
  std::uint32_t alt_samples = 0;
  std::uint32_t gnss_fixes_used = 0;     // accepted (or forced) by the corrected channel's filter
  std::uint32_t gnss_fixes_refused = 0;  // rejected, invalid or outside the state history
};

class FirmwareApp {
 public:
  static constexpr std::size_t kTaskCount = 8;
  // The task names, in table order (the simulator's cost model and the logs key on them).
  static constexpr const char* kTaskNames[kTaskCount] = {"sense",  "aiding",         "alignment", "nav_corrected",
                                                         "modes",  "nav_autonomous", "publish",   "telemetry"};

  FirmwareApp(const FirmwareConfig& cfg, const FirmwarePorts& ports);

  // Checks the configuration and the task table once; the firmware refuses to run otherwise.
  ConfigCheck init();

  // The power-up built-in test as the platform ran it (chip IDs, self-tests, calibration file):
  // the flight-mode machine leaves `bit` on it. A platform without chips of its own (the SI seam
  // in simulation) reports every test passed.
  // calibration_ok is the platform's verdict AND the firmware's own: init() computes whether
  // the calibration the configuration asks for is the one that flies (require_calibration).
  void report_built_in_test(const modes::BuiltInTestResult& bit) { bit_ = bit; }
  // Before init().
  void report_loaded_files(const LoadedFiles& files) { loaded_ = files; }
  // After init(): a calibration was given and rejected (file or struct check); nominal values fly.
  bool calibration_rejected() const { return calibration_rejected_; }
  // After init(): the built-in test's calibration verdict as the firmware computed it.
  bool calibration_ok() const { return calibration_ok_; }
  // After init(): the checksums telemetry reports (HINS_CHECKSUMS).
  std::uint32_t config_checksum() const { return loaded_.config_checksum; }
  std::uint32_t calib_checksum() const { return calib_checksum_; }

  // One 100 Hz cycle, released by the tick: runs the task table. After tick.missed missed ticks
  // it first integrates each missed cycle's interval from the source's backlog (the chips'
  // FIFOs), oldest first, at most kMaxCatchUpCycles of them; an interval no source delivers is
  // bridged at the next sample (see sense()). Nothing of this runs when nothing was missed.
  void run_cycle(const hal::TickResult& tick);
  static constexpr std::uint32_t kMaxCatchUpCycles = 16;
  // A gap longer than this many cycles is bridged in this many steps of equal length.
  static constexpr std::int64_t kMaxBridgeSteps = 32;

  const NavOutput& output() const { return output_; }
  // The sample the last cycle navigated on (valid when output().sample_ok): what a flight
  // recorder stores, and what replay feeds back in.
  const sensing::CycleSample& sample() const { return sample_; }
  // The GNSS fixes that reached the firmware in the last cycle (what the recorder logs).
  static constexpr std::size_t kMaxFixesPerCycle = 4;
  std::size_t fix_count() const { return fix_count_; }
  const sensing::GnssFix& fix(std::size_t i) const { return fixes_[i]; }
  const InputCounters& inputs() const { return inputs_; }
  const sched::CyclicExecutive& scheduler() const { return scheduler_; }
  const abins::HybridRateSwitch& rate_switch() const { return rate_switch_; }
  const fusion::CorrectedChannel& corrected() const { return corrected_; }
  // The filter's verdicts on the fixes of the last cycle (fix_count() of them, same order).
  const fusion::UpdateResult& fix_result(std::size_t i) const { return fix_results_[i]; }
  const modes::FlightModeMachine& flight_modes() const { return modes_; }
  const nav::AltitudeAidingLoop& altitude_aiding() const { return alt_loop_; }
  // The autonomous channel's roll correction; its result() is the last cycle's (when output().sample_ok).
  const AutonomousRollCorrection& roll_correction() const { return roll_; }

 private:
  // The task table: rate groups in execution order (see task_table() in firmware_app.cpp).
  static void task_sense(void* self);
  static void task_aiding(void* self);
  static void task_alignment(void* self);
  static void task_nav_corrected(void* self);
  static void task_modes(void* self);
  static void task_nav_autonomous(void* self);
  static void task_publish(void* self);
  static void task_telemetry(void* self);
  std::array<sched::Task, kTaskCount> task_table();

  void sense();
  // The sample just read: bridges the gap since the last integrated one, then takes it.
  void integrate(const sensing::CycleSample& s);
  void take(const sensing::CycleSample& s);
  void note_read(bool got, const sensing::CycleSample& s);
  // Navigates one interval outside the task table (catch-up, bridge): no aiding, no output.
  void navigate_interval(const sensing::CycleSample& s, std::int64_t cycle_end_us);
  void catch_up(std::int64_t cycle_end_us);
  void bridge(const sensing::CycleSample& next);
  void aiding();
  void alignment();
  void nav_corrected();
  void update_modes();
  void nav_autonomous();
  void publish();
  void telemetry();
  void execute(const telemetry::Command& command);

  bool aligning() const { return autonomous_mode_ == ChannelMode::align; }
  bool gnss_valid() const;
  FirmwareConfig cfg_;
  FirmwarePorts ports_;
  std::array<sched::Task, kTaskCount> tasks_;
  sched::StaticCyclicExecutive<kTaskCount> scheduler_;

  std::int64_t cycle_end_us_ = 0;
  bool have_sample_ = false;
  sensing::CycleSample sample_;    // the last integrated sample (the current one when have_sample_)
  sensing::CycleSample incoming_;  // what the source gave this read
  sensing::CycleSample bridged_;
  bool integrated_any_ = false;    // sample_ holds an integrated sample: its t_us ends the integrated time
  nav::ImuIncrement increment_{};

  abins::HybridRateSwitch rate_switch_;
  abins::RateSourceResult rate_;
  nav::ImuIncrement autonomous_increment_{};  // ω_x from the hybrid switch

  nav::StaticAlignment alignment_;
  std::int64_t alignment_start_us_ = 0;  // power-up, or the last start_alignment/reset command
  nav::NavState levelled_;  // the alignment's result, both channels start from it

  fusion::CorrectedChannel corrected_;
  bool fix_used_this_cycle_ = false;
  std::int64_t last_fix_used_us_ = -1;

  modes::BuiltInTestResult bit_;
  LoadedFiles loaded_;
  bool calibration_rejected_ = false;
  bool calibration_ok_ = false;
  std::uint32_t calib_checksum_ = 0;
  modes::FlightModeMachine modes_;

  nav::Strapdown autonomous_;
  AutonomousRollCorrection roll_;
  roll::KinematicAccelerationEstimate lift_acceleration_;  // a_n of the expected lift, from the corrected v
  ChannelMode autonomous_mode_ = ChannelMode::align;
  bool handed_over_ = false;  // the autonomous channel navigates on its own (after launch)
  nav::AltitudeAidingLoop alt_loop_;

  std::array<sensing::GnssFix, kMaxFixesPerCycle> fixes_{};
  std::array<fusion::UpdateResult, kMaxFixesPerCycle> fix_results_{};
  std::size_t fix_count_ = 0;
  static constexpr std::size_t kMaxAltPerCycle = 4;
  std::array<sensing::AltSample, kMaxAltPerCycle> alts_{};
  std::size_t alt_count_ = 0;

  InputCounters inputs_;
  // The saturated channels of the last 10 samples (HINS_SATURATION is sent every 10 cycles).
  std::array<std::uint32_t, 10> saturated_recent_{};
  std::size_t saturated_slot_ = 0;
  NavOutput output_;

  // Telemetry goes to the port's bus, or nowhere when the build has none.
  class DisconnectedCanBus final : public hal::CanBus {
   public:
    hal::Status send(const hal::CanFrame&) override { return hal::Status::not_ready; }
    hal::Status receive(hal::CanFrame&) override { return hal::Status::not_ready; }
    hal::CanErrorCounters error_counters() const override { return {}; }
  };
  DisconnectedCanBus no_bus_;
  telemetry::TelemetryScheduler telemetry_;
  telemetry::TelemetryInput telemetry_in_;
};

}  // namespace hins::app
