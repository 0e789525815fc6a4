#pragma once
// A scenario file (TOML, host_sim/scenarios/*.toml): the motion, the sensors and their errors,
// the firmware configuration and the simulation settings. Every key is documented in
// docs/scenarios.md; unknown keys, wrong types and out-of-range values are errors.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hins/app/firmware_config.hpp"
#include "hins/sim/sensor_suite.hpp"
#include "hins/sim/task_cost_model.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::sim {

// Which side of the sensor-source seam the samples come from: exact interval averages of the
// truth, the sensor error models (both injected after the drivers), or the register-level chip
// models read by the firmware's own drivers.
enum class SensorSource { exact, models, devices };

// The device path's board: chip clocks off by up to ±clock_offset_max and drifting.
struct DeviceModelSettings {
  double arm_m = 0.4;
  bool adxl357 = false;
  double clock_offset_max = 0.01;
  double clock_drift_max_per_s = 5e-5;
  bool noise = true;
};

// How GNSS fixes reach the firmware: as UBX/NMEA bytes from a simulated receiver through the
// firmware's receiver driver (the default), or as decoded values (the error model directly).
struct GnssPathSettings {
  bool bytes = true;
  bool pps = true;
  std::uint32_t baud = 115200;
  double corrupt_byte_probability = 0;
};

// How well the launcher's position and heading, the firmware's configured initial state, are
// known (firmware.alignment.survey_*): each run draws their errors from its seed
// (alignment_survey.hpp). 0 = the configuration is the true start.
struct AlignmentSurveySettings {
  double pos_std_m = 0;     // per NED axis
  double yaw_std_deg = 0;
};

// Timing faults injected by the runner ([sim.faults], docs/scenarios.md): `missed_ticks` ticks
// in a row from missed_ticks_at_s go unserved (the device models and the truth advance, the
// firmware's cycle does not run until the next tick, which reports them), and on the SI seam
// `dropped_samples` cycles in a row from dropped_samples_at_s have no sample. At < 0: none.
struct TimingFaultSettings {
  double missed_ticks_at_s = -1;
  std::uint32_t missed_ticks = 0;
  double dropped_samples_at_s = -1;
  std::uint32_t dropped_samples = 0;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  std::uint64_t seed = 1;
  TrajectorySpec trajectory;
  SensorSource sensor_source = SensorSource::models;
  SensorSuiteConfig sensors;
  DeviceModelSettings devices;
  GnssPathSettings gnss_path;
  app::FirmwareConfig firmware;
  AlignmentSurveySettings alignment_survey;
  TaskCostModel cost_model;
  TimingFaultSettings faults;
};

// SCENARIO is a path to a file, or the name of a file in the scenario folder (NAME.toml).
std::filesystem::path resolve_scenario(const std::string& name_or_path);

// Loads and checks a scenario; overrides are `--set key.path=value` strings.
Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides);

const char* to_string(SensorSource s);

}  // namespace hins::sim
