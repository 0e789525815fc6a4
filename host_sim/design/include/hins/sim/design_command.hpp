#pragma once
// hins-sim design --rho R --accel-error DA [--omega W ...] [--eta ETA] [--epsilon EPS] [--wO WO]
//                 [--domega DW] [--json] [--plots DIR] [--monte-carlo N [--seed S]]
// Units at this edge: R, ETA in m; DA, WO in m/s²; W in deg/s (repeat it, or a comma list);
// DW in deg/s²; EPS in rad (the seed's unit for eq. 10 and geometry.json's axis angles).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hins/sim/abins_error_bounds.hpp"
#include "hins/sim/abins_monte_carlo.hpp"

namespace hins::sim {

struct DesignArgs {
  double arm_m = 0;
  double accel_error_mps2 = 0;
  std::vector<double> omegas_dps;  // default {100, 360, 720, 1080, 1800}
  std::optional<double> eta_m, epsilon_rad;  // either one asks for eq. (10); the other is then 0
  double f_O_mps2 = 9.80665;
  double domega_dps2 = 0;
  bool json = false;
  std::optional<std::string> plots_dir;
  std::optional<int> monte_carlo_trials;
  std::uint64_t seed = 1;
};

// Throws UsageError with one line naming the option, the value and what is allowed;
// HelpRequested for --help.
DesignArgs parse_design_args(const std::vector<std::string>& args);

struct DesignRateRow {
  double omega_radps = 0;
  bool in_region = false;  // ω ≥ Ω_minmin
  double seed_bound_radps = 0, pair_bound_radps = 0, nine_worst_radps = 0;  // eqs. (9), (8) 2R, exact
  double hybrid_bound_radps = 0, hybrid_worst_radps = 0;
  std::vector<double> requirement_mps2;  // Fig. 5: Δ_A for each of requirement_errors_radps()
  std::optional<AxisPlacementBound> eq10;
  double load_mps2 = 0;               // R·ω²
  std::vector<double> chip_use;       // load / full scale, per accelerometer_chips()
};

struct DesignReport {
  DesignArgs args;
  double optimal_error_radps = 0;  // Δω**
  double lowest_rate_radps = 0;    // Ω_minmin
  std::vector<DesignRateRow> rows;
  std::vector<double> chip_max_spin_radps;  // at 80 % of each chip's range
  std::vector<MonteCarloRow> monte_carlo;  // empty unless asked
};

// Fig. 5's Δω values: 0.01, 0.1 and 1 deg/s (the table adds ω/2, the region's edge).
const std::vector<double>& requirement_errors_radps();

DesignReport design_report(const DesignArgs& args);  // runs the Monte-Carlo when asked
nlohmann::ordered_json design_json(const DesignReport& r);
std::string design_text(const DesignReport& r);

// Parses, computes, prints text (or JSON with --json) to stdout, writes plots; returns 0, or
// 1 when a Monte-Carlo row inside the region exceeds eq. (9).
int command_design(const std::vector<std::string>& args);

}  // namespace hins::sim
