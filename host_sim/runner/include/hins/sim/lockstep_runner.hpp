#pragma once
// The lockstep runner: one firmware cycle per simulated 10 ms tick. Each cycle the input
// provider (a simulated flight, or a recording being replayed) supplies that cycle's sensor
// sample, aiding measurements and truth; the runner injects them at the seam, moves the
// simulated clock to the tick, runs the firmware's cycle with heap allocations counted, and
// logs what went in and what came out.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hins/app/firmware_app.hpp"
#include "hins/drivers/reference_board.hpp"
#include "hins/sim/fusion_consistency.hpp"
#include "hins/sim/nav_error_stats.hpp"
#include "hins/sim/run_logs.hpp"
#include "hins/sim/task_cost_model.hpp"
#include "hins/sim/truth_point.hpp"

namespace hins::sim {

struct CycleInputs {
  std::int64_t t_us = 0;
  bool has_sample = false;
  sensing::CycleSample sample;
  std::vector<sensing::GnssFix> fixes;  // reaching the firmware at this cycle
  std::vector<sensing::AltSample> alts;
  std::optional<NavRow> truth;          // instantaneous truth at t_us, when known
  std::optional<TruthPoint> truth_point;  // the same, in full (for byte-level device models)
  // This cycle's tick goes unserved (an injected timing fault): the world advances, the
  // firmware's cycle does not run; the next served tick reports it in TickResult::missed.
  bool tick_missed = false;
};

class CycleInputProvider {
 public:
  virtual ~CycleInputProvider() = default;
  // Fills the inputs of the cycle ending at t_us; false when the flight or recording is over.
  virtual bool next(std::int64_t t_us, CycleInputs& in) = 0;
  // Truth distance travelled so far (0 when unknown).
  virtual double distance_m() const = 0;
};

struct TaskReport {
  std::string name;
  std::uint16_t rate_hz = 0;
  std::uint32_t budget_us = 0;
  sched::TaskStats sim;  // simulated time, deterministic
  HostTaskTime host;     // host wall time, for information
};

struct ModeTransitionRecord {
  double t_s = 0;
  std::string from, to, reason;
};

struct LockstepResult {
  std::uint64_t cycles = 0;
  sched::CycleStats sim_cycles;
  double host_max_cycle_us = 0, host_mean_cycle_us = 0;
  std::uint64_t heap_allocations_in_loop = 0;
  std::vector<TaskReport> tasks;
  app::InputCounters inputs;
  std::uint32_t abins_switch_count = 0;
  double abins_time_in_abins_s = 0;
  bool abins_enabled = false;
  std::string abins_calibration, abins_calibration_check;  // the module calibration's intake: state, check
  std::string roll_method;  // roll_correction.method
  std::uint32_t roll_corrections = 0, roll_rejected = 0;
  std::optional<ChannelErrorSummary> corrected, autonomous, selected;
  double distance_m = 0;
  // Flight modes: every transition, the last mode, the detected launch (= the hand-over).
  std::vector<ModeTransitionRecord> mode_transitions;
  std::string final_flight_mode;
  std::optional<double> launch_t_s;
  // The corrected channel's filter: counters, and its consistency against the truth.
  bool corrected_enabled = false;
  fusion::FusionCounters fusion_counters;
  FusionConsistencySummary fusion_consistency;
  // The autonomous channel's altitude loop.
  bool altitude_aiding_enabled = false;
  nav::AltitudeAidingCounters altitude_aiding;
};

class SimulatedBoard;
class SimulatedGnssReceiver;

// The device path (sensor-source seam (a)): the firmware reads the simulated board's
// register-level chip models through its own drivers.
struct DeviceBoardSetup {
  SimulatedBoard* board = nullptr;
  drivers::reference_board::Config config;
};

// The GNSS byte path: the firmware's receiver driver reads UBX/NMEA from the simulated receiver.
struct GnssReceiverSetup {
  SimulatedGnssReceiver* receiver = nullptr;
  bool use_pps = true;
};

class LockstepRunner {
 public:
  LockstepRunner(const app::FirmwareConfig& fw, TaskCostModel cost, CycleInputProvider& provider, RunLogs& logs,
                 std::optional<DeviceBoardSetup> devices = std::nullopt,
                 std::optional<GnssReceiverSetup> gnss_receiver = std::nullopt);
  // Runs until the provider is exhausted. Throws InputError if the firmware rejects its config.
  LockstepResult run();
  // Called with the simulated time every kProgressCycles cycles (a progress display; it sees
  // nothing of the firmware and changes no output).
  static constexpr std::int64_t kProgressCycles = 500;
  void on_progress(std::function<void(std::int64_t t_us)> f) { progress_ = std::move(f); }

 private:
  app::FirmwareConfig fw_;
  TaskCostModel cost_;
  CycleInputProvider& provider_;
  RunLogs& logs_;
  std::optional<DeviceBoardSetup> devices_;
  std::optional<GnssReceiverSetup> gnss_receiver_;
  std::function<void(std::int64_t)> progress_;
};

NavRow nav_row(const app::ChannelOutput& c, std::int64_t t_us);

}  // namespace hins::sim
