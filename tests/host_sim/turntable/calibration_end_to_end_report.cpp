// The ABINS rate error of a flight on its nominal geometry and with a calibration file
// (docs/calibration.md, "End to end"): the hybrid switch's accelerometer ω_x on the samples
// `hins-sim run` gives the firmware, against the true ω_x, while on ABINS.
//   usage: calibration_end_to_end_report CALIBRATION.toml [SCENARIO, default seed-uncalibrated] [key=value ...]
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "hins/sim/flight_rate_error.hpp"
#include "hins/sim/scenario.hpp"

using namespace hins;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CALIBRATION.toml [SCENARIO] [key=value ...]\n", argv[0]);
    return 2;
  }
  const std::string scenario = argc > 2 ? argv[2] : "seed-uncalibrated";
  std::vector<std::string> sets(argv + (argc > 2 ? 3 : 2), argv + argc);
  try {
    const sim::Scenario nominal = sim::load_scenario(scenario, sets);
    sets.push_back(std::string("calibration.file=") + argv[1]);
    const sim::Scenario calibrated = sim::load_scenario(scenario, sets);
    std::printf("ABINS rate error (hybrid accelerometer w_x - true w_x) of %s, deg/s\n", scenario.c_str());
    std::printf("%-12s %10s %12s %12s %12s\n", "geometry", "on ABINS s", "rms", "mean", "max");
    for (const sim::Scenario* s : {&nominal, &calibrated}) {
      const sim::FlightRateError e = sim::flight_abins_rate_error(s->trajectory, s->sensors, s->seed, s->firmware.abins);
      std::printf("%-12s %10.1f %12.3e %12.3e %12.3e\n", s == &nominal ? "nominal" : "calibrated", e.abins_s,
                  e.rms_dps, e.mean_dps, e.max_dps);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
