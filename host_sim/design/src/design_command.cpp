#include "hins/sim/design_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "hins/sim/accelerometer_chips.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/sim/design_plots.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/number_text.hpp"

namespace hins::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double number(const std::string& option, const std::string& text, bool zero_allowed) {
  const std::optional<double> v = parse_number(text);
  if (!v || !std::isfinite(*v) || *v < 0 || (*v == 0 && !zero_allowed))
    throw UsageError("design: " + option + " " + text + ": must be a finite number " + (zero_allowed ? ">= 0" : "> 0"));
  return *v;
}

std::uint64_t whole(const std::string& option, const std::string& text, std::uint64_t min) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || v < min)
    throw UsageError("design: " + option + " " + text + ": must be an integer >= " + std::to_string(min));
  return v;
}

void append_rates(const std::string& text, std::vector<double>& out) {
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    out.push_back(number("--omega", text.substr(begin, end - begin), false));
    begin = end + 1;
  }
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string sci(double v) { return fmt("%.3e", v); }

// The Monte-Carlo rates: the asked ones plus the region's lower edge and a few multiples of it,
// so the claim is checked where it is tightest.
std::vector<double> monte_carlo_rates(const DesignReport& r) {
  std::vector<double> w;
  for (const DesignRateRow& row : r.rows) w.push_back(row.omega_radps);
  for (const double k : {1.0, 1.5, 3.0, 10.0}) w.push_back(k * r.lowest_rate_radps);
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace

const std::vector<double>& requirement_errors_radps() {
  static const std::vector<double> kErrors = {0.01 * kRadPerDeg, 0.1 * kRadPerDeg, 1.0 * kRadPerDeg};
  return kErrors;
}

DesignArgs parse_design_args(const std::vector<std::string>& args) {
  DesignArgs a;
  CLI::App app("ABINS design: the error bounds of eqs. (8)-(10) for an arm length and an accelerometer error "
               "(docs/abins.md).",
               "hins-sim design");
  // Values are read as text and checked below, so that each message names the option, the
  // value and what is allowed in the project's words.
  std::string rho, da, eta, epsilon, wO, domega, plots_dir, trials, seed;
  std::vector<std::string> omegas;
  app.add_option("--rho", rho, "arm length R, m")->required();
  app.add_option("--accel-error", da, "accelerometer maximal error, m/s^2")->required();
  app.add_option("--omega", omegas, "spin rates, deg/s (repeat it, or a comma list; default 100,360,720,1080,1800)")
      ->allow_extra_args(false);
  CLI::Option* eta_opt = app.add_option("--eta", eta, "accelerometer placement error, m (eq. 10)");
  CLI::Option* eps_opt = app.add_option("--epsilon", epsilon, "axis angle error, rad (eq. 10)");
  CLI::Option* wO_opt = app.add_option("--wO", wO, "specific force at O, m/s^2 (default 9.80665)");
  CLI::Option* domega_opt = app.add_option("--domega", domega, "angular acceleration, deg/s^2 (default 0)");
  app.add_flag("--json", a.json, "print JSON instead of text");
  CLI::Option* plots = app.add_option("--plots", plots_dir, "write PNG figures into DIR");
  CLI::Option* mc = app.add_option("--monte-carlo", trials, "check the bounds by N random trials (<= 100000)");
  CLI::Option* seed_opt = app.add_option("--seed", seed, "seed of the Monte-Carlo (default 1)");
  parse_command_line(app, "design", args);
  a.arm_m = number("--rho", rho, false);
  a.accel_error_mps2 = number("--accel-error", da, false);
  for (const std::string& w : omegas) append_rates(w, a.omegas_dps);
  if (eta_opt->count()) a.eta_m = number("--eta", eta, true);
  if (eps_opt->count()) a.epsilon_rad = number("--epsilon", epsilon, true);
  if (wO_opt->count()) a.f_O_mps2 = number("--wO", wO, true);
  if (domega_opt->count()) a.domega_dps2 = number("--domega", domega, true);
  if (plots->count()) a.plots_dir = plots_dir;
  if (mc->count()) {
    const std::uint64_t n = whole("--monte-carlo", trials, 1);
    if (n > 100000) throw UsageError("design: --monte-carlo " + trials + ": must be <= 100000");
    a.monte_carlo_trials = static_cast<int>(n);
  }
  if (seed_opt->count()) a.seed = whole("--seed", seed, 0);
  if (a.omegas_dps.empty()) a.omegas_dps = {100, 360, 720, 1080, 1800};
  return a;
}

DesignReport design_report(const DesignArgs& a) {
  DesignReport r;
  r.args = a;
  const double R = a.arm_m, da = a.accel_error_mps2, domega = a.domega_dps2 * kRadPerDeg;
  r.optimal_error_radps = optimal_allowed_error(da, R);
  r.lowest_rate_radps = lowest_effective_rate(da, R);
  for (const AccelerometerChip& c : accelerometer_chips()) r.chip_max_spin_radps.push_back(max_spin_radps(c, R));
  for (const double dps : a.omegas_dps) {
    DesignRateRow row;
    const double w = dps * kRadPerDeg;
    row.omega_radps = w;
    row.in_region = w >= r.lowest_rate_radps;
    row.seed_bound_radps = seed_rate_error_bound(w, da, R);
    row.pair_bound_radps = pair_rate_error_bound(w, da, R);
    row.nine_worst_radps = nine_channel_worst_rate_error(w, da, R);
    row.hybrid_bound_radps = hybrid_rate_error_bound(w, da, R);
    row.hybrid_worst_radps = hybrid_worst_rate_error(w, da, R);
    for (const double dw : requirement_errors_radps()) row.requirement_mps2.push_back(accel_requirement(w, dw, R));
    row.requirement_mps2.push_back(accel_requirement(w, 0.5 * w, R));
    if (a.eta_m || a.epsilon_rad) row.eq10 = axis_placement_bound(a.f_O_mps2, w, domega, R);
    row.load_mps2 = centripetal_load_mps2(w, R);
    for (const AccelerometerChip& c : accelerometer_chips())
      row.chip_use.push_back(row.load_mps2 / (c.range_g * kStandardGravity));
    r.rows.push_back(row);
  }
  if (a.monte_carlo_trials) {
    MonteCarloSpec spec;
    spec.arm_m = R;
    spec.accel_error_mps2 = da;
    spec.eta_m = a.eta_m.value_or(0);
    spec.epsilon_rad = a.epsilon_rad.value_or(0);
    spec.f_O_mps2 = a.f_O_mps2;
    spec.domega_radps2 = domega;
    spec.omegas_radps = monte_carlo_rates(r);
    spec.trials = *a.monte_carlo_trials;
    spec.seed = a.seed;
    r.monte_carlo = run_monte_carlo(spec);
  }
  return r;
}

nlohmann::ordered_json design_json(const DesignReport& r) {
  using J = nlohmann::ordered_json;
  J j;
  j["rho_m"] = r.args.arm_m;
  j["accel_error_mps2"] = r.args.accel_error_mps2;
  j["eq9"] = "domega_max = 3*DA/(2*|omega|*rho), rho = R";
  j["eq8_pair_baseline"] = "domega_max = 3*DA/(4*|omega|*R) (first order, baseline 2R)";
  j["optimal_error_radps"] = r.optimal_error_radps;
  j["lowest_effective_rate_radps"] = r.lowest_rate_radps;
  j["lowest_effective_rate_dps"] = r.lowest_rate_radps * kDegPerRad;
  J chips = J::array();
  for (std::size_t c = 0; c < accelerometer_chips().size(); ++c)
    chips.push_back({{"chip", std::string(accelerometer_chips()[c].name)},
                     {"range_g", accelerometer_chips()[c].range_g},
                     {"max_spin_dps_at_80pct", r.chip_max_spin_radps[c] * kDegPerRad}});
  j["chips"] = chips;
  J rows = J::array();
  for (const DesignRateRow& row : r.rows) {
    J o;
    o["omega_dps"] = row.omega_radps * kDegPerRad;
    o["omega_radps"] = row.omega_radps;
    o["in_region"] = row.in_region;
    o["eq9_radps"] = row.seed_bound_radps;
    o["eq8_pair_radps"] = row.pair_bound_radps;
    o["nine_channel_worst_radps"] = row.nine_worst_radps;
    o["hybrid_bound_radps"] = row.hybrid_bound_radps;
    o["hybrid_worst_radps"] = row.hybrid_worst_radps;
    J req = J::array();
    for (std::size_t k = 0; k < requirement_errors_radps().size(); ++k)
      req.push_back({{"domega_dps", requirement_errors_radps()[k] * kDegPerRad}, {"accel_mps2", row.requirement_mps2[k]}});
    req.push_back({{"domega_dps", 0.5 * row.omega_radps * kDegPerRad}, {"accel_mps2", row.requirement_mps2.back()}});
    o["fig5_requirement"] = req;
    if (row.eq10)
      o["eq10"] = {{"c_epsilon", row.eq10->c_epsilon}, {"c_eta", row.eq10->c_eta},
                   {"bound_mps2", row.eq10->value(r.args.epsilon_rad.value_or(0), r.args.eta_m.value_or(0))}};
    o["centripetal_load_mps2"] = row.load_mps2;
    J use = J::object();
    for (std::size_t c = 0; c < row.chip_use.size(); ++c)
      use[std::string(accelerometer_chips()[c].name)] = row.chip_use[c];
    o["range_use"] = use;
    rows.push_back(o);
  }
  j["rates"] = rows;
  if (!r.monte_carlo.empty()) {
    J mc = J::array();
    for (const MonteCarloRow& m : r.monte_carlo)
      mc.push_back({{"omega_dps", m.omega_radps * kDegPerRad},
                    {"claimed", m.claimed()},
                    {"cycles_in_region", m.cycles_in_region},
                    {"geometry_error_mps2", m.geometry_error_mps2},
                    {"nine_max_error_radps", m.nine_max_error_radps},
                    {"nine_max_ratio_eq9", m.nine_max_ratio_seed},
                    {"nine_max_ratio_exact_worst", m.nine_max_ratio_worst},
                    {"hybrid_max_error_radps", m.hybrid_max_error_radps},
                    {"hybrid_max_ratio_exact_worst", m.hybrid_max_ratio_worst}});
    j["monte_carlo"] = {{"trials", *r.args.monte_carlo_trials}, {"seed", r.args.seed}, {"rows", mc}};
  }
  return j;
}

std::string design_text(const DesignReport& r) {
  const double R = r.args.arm_m, da = r.args.accel_error_mps2;
  std::string t;
  t += "ABINS design: arm R = " + fmt("%g", R) + " m, accelerometer maximal error DA = " + sci(da) + " m/s^2 (" +
       fmt("%.3g", da / kStandardGravity * 1e6) + " ug)\n";
  t += "eq. (9), the seed, rho = R:  domega_max = 3*DA/(2*|omega|*rho) = " + sci(3 * da / (2 * R)) + " / |omega| rad/s\n";
  t += "  region (domega <= omega/2): Omega_min(dw*) = max(3*DA/(2*rho*dw*), 2*dw*), lowest at dw** = sqrt(3*DA/(4*rho)) = " +
       sci(r.optimal_error_radps) + " rad/s,\n  Omega_minmin = sqrt(3*DA/rho) = " + sci(r.lowest_rate_radps) + " rad/s (" +
       fmt("%.4g", r.lowest_rate_radps * kDegPerRad) + " deg/s)\n";
  t += "eq. (8), pair baseline 2R:   domega_max = 3*DA/(4*|omega|*R) = " + sci(3 * da / (4 * R)) +
       " / |omega| rad/s (first order; the exact worst case of eq. (3) is omega - sqrt(omega^2 - 3*DA/(2R)))\n";
  t += "hybrid omega_x (y+z pairs):  domega_max = DA/(2*|omega|*R) = " + sci(da / (2 * R)) + " / |omega| rad/s\n\n";
  t += "  omega deg/s   eq.(9) deg/s  eq.(8)2R deg/s  exact(3) deg/s  hybrid deg/s  exact-hyb deg/s  region\n";
  for (const DesignRateRow& row : r.rows)
    t += fmt("%13.1f", row.omega_radps * kDegPerRad) + fmt("%14.3e", row.seed_bound_radps * kDegPerRad) +
         fmt("%16.3e", row.pair_bound_radps * kDegPerRad) + fmt("%16.3e", row.nine_worst_radps * kDegPerRad) +
         fmt("%14.3e", row.hybrid_bound_radps * kDegPerRad) + fmt("%17.3e", row.hybrid_worst_radps * kDegPerRad) +
         (row.in_region ? "  in\n" : "  outside\n");
  t += "\nFig. 5: accelerometer requirement DA = (2*omega*rho/3)*domega, m/s^2\n";
  t += "  omega deg/s   dw=0.01 deg/s  dw=0.1 deg/s   dw=1 deg/s     dw=omega/2\n";
  for (const DesignRateRow& row : r.rows) {
    t += fmt("%13.1f", row.omega_radps * kDegPerRad);
    for (const double v : row.requirement_mps2) t += fmt("%15.3e", v);
    t += "\n";
  }
  if (!r.rows.empty() && r.rows.front().eq10) {
    const double eps = r.args.epsilon_rad.value_or(0), eta = r.args.eta_m.value_or(0);
    t += "\neq. (10): |dA| <= c_eps*eps + c_eta*eta with eps = " + sci(eps) + " rad, eta = " + sci(eta) +
         " m, |w_O| = " + fmt("%g", r.args.f_O_mps2) + " m/s^2, |domega/dt| = " + fmt("%g", r.args.domega_dps2) + " deg/s^2\n";
    t += "  omega deg/s   c_eps m/s^2/rad  c_eta 1/s^2    bound m/s^2   share of DA\n";
    for (const DesignRateRow& row : r.rows) {
      const double b = row.eq10->value(eps, eta);
      t += fmt("%13.1f", row.omega_radps * kDegPerRad) + fmt("%17.4g", row.eq10->c_epsilon) +
           fmt("%13.4g", row.eq10->c_eta) + fmt("%15.3e", b) + fmt("%13.3g", b / da) + "\n";
    }
  }
  t += "\naccelerometer range for the centripetal load R*omega^2 (usable: <= 80 % of full scale)\n  omega deg/s   load g ";
  for (const AccelerometerChip& c : accelerometer_chips()) t += "  " + std::string(c.name) + fmt(" +-%g g", c.range_g);
  t += "\n";
  for (const DesignRateRow& row : r.rows) {
    t += fmt("%13.1f", row.omega_radps * kDegPerRad) + fmt("%9.2f", row.load_mps2 / kStandardGravity);
    for (const double u : row.chip_use) t += fmt("%11.0f %% ", 100 * u) + (u <= kUsableRangeFraction ? "ok " : "NO ");
    t += "\n";
  }
  for (std::size_t c = 0; c < accelerometer_chips().size(); ++c)
    t += "  " + std::string(accelerometer_chips()[c].name) + " at R = " + fmt("%g", R) + " m: up to " +
         fmt("%.0f", r.chip_max_spin_radps[c] * kDegPerRad) + " deg/s\n";
  if (!r.monte_carlo.empty()) {
    t += "\nMonte-Carlo: " + std::to_string(*r.args.monte_carlo_trials) + " trials per rate (seed " +
         std::to_string(r.args.seed) +
         "; trial 0 the worst corner), firmware AbinsEstimator and HybridRateSwitch, omega_x error\n";
    t += "  (ratios over the cycles inside the region; 'not claimed': outside it, or eq. (10) alone exceeds DA)\n";
    t += "  omega deg/s   claim    max err deg/s  /eq.(9)  /exact   hybrid deg/s  /exact\n";
    for (const MonteCarloRow& m : r.monte_carlo)
      t += fmt("%13.4g", m.omega_radps * kDegPerRad) + (m.claimed() ? "   yes    " : "   not    ") +
           fmt("%14.3e", m.nine_max_error_radps * kDegPerRad) + fmt("%9.3f", m.nine_max_ratio_seed) +
           fmt("%8.3f", m.nine_max_ratio_worst) + fmt("%15.3e", m.hybrid_max_error_radps * kDegPerRad) +
           fmt("%8.3f", m.hybrid_max_ratio_worst) + (m.claimed() && m.nine_max_ratio_seed > 1 ? "  EXCEEDS eq. (9)\n" : "\n");
  }
  return t;
}

int command_design(const std::vector<std::string>& args) {
  const DesignReport r = design_report(parse_design_args(args));
  if (r.args.json) std::cout << design_json(r).dump(2) << "\n";
  else std::cout << design_text(r);
  if (r.args.plots_dir) write_design_plots(r, *r.args.plots_dir);
  for (const MonteCarloRow& m : r.monte_carlo)
    if (m.claimed() && m.nine_max_ratio_seed > 1) return 1;
  return 0;
}

}  // namespace hins::sim
