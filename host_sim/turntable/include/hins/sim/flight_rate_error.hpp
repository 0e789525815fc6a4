#pragma once
// The ABINS rate error of a simulated flight: the hybrid switch's accelerometer ω_x on the very
// samples `hins-sim run` injects into the firmware on the models path (the same SensorSuite of
// the same seed), against the interval average of the true ω_x, over the cycles the switch flies
// on the accelerometers. Its mean is what the autonomous channel integrates into roll. How the
// module's calibration changes it: docs/calibration.md, "End to end".
#include <cstdint>

#include "hins/abins/hybrid_rate_switch.hpp"
#include "hins/sim/sensor_suite.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::sim {

struct FlightRateError {
  double rms_dps = 0, mean_dps = 0, max_dps = 0;
  double abins_s = 0;  // time on ABINS
};

// Throws std::invalid_argument if abins fails its check.
FlightRateError flight_abins_rate_error(const TrajectorySpec& trajectory, const SensorSuiteConfig& sensors,
                                        std::uint64_t seed, const abins::AbinsConfig& abins);

}  // namespace hins::sim
