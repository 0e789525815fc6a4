#include "hins/sim/summary.hpp"

#include <cstdio>

#include "hins/sim/json_io.hpp"

namespace hins::sim {
namespace {

nlohmann::ordered_json opt(const std::optional<double>& v) { return v ? number_or_null(*v) : nlohmann::ordered_json(); }

nlohmann::ordered_json channel_json(const std::optional<ChannelErrorSummary>& c) {
  const ChannelErrorSummary s = c.value_or(ChannelErrorSummary{});
  nlohmann::ordered_json j;
  j["pos_err_final_m"] = opt(s.pos_err_final_m);
  j["pos_err_final_pct"] = opt(s.pos_err_final_pct);
  j["pos_err_max_m"] = opt(s.pos_err_max_m);
  j["vel_err_final_mps"] = opt(s.vel_err_final_mps);
  j["roll_err_rms_deg"] = opt(s.roll_err_rms_deg);
  j["roll_err_mean_deg"] = opt(s.roll_err_mean_deg);
  j["roll_err_max_deg"] = opt(s.roll_err_max_deg);
  j["pitch_err_rms_deg"] = opt(s.pitch_err_rms_deg);
  j["pitch_err_max_deg"] = opt(s.pitch_err_max_deg);
  j["yaw_err_rms_deg"] = opt(s.yaw_err_rms_deg);
  j["yaw_err_max_deg"] = opt(s.yaw_err_max_deg);
  return j;
}

std::string fmt(const std::optional<double>& v, const char* f) {
  if (!v) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, *v);
  return b;
}

}  // namespace

nlohmann::ordered_json summary_json(const SummaryContext& ctx, const LockstepResult& r) {
  nlohmann::ordered_json j;
  j["scenario"] = ctx.scenario;
  j["command"] = ctx.command;
  j["seed"] = ctx.seed;
  j["sensor_source"] = ctx.sensor_source;
  j["duration_s"] = number_or_null(static_cast<double>(r.cycles) * 0.01);
  j["distance_m"] = r.distance_m > 0 ? number_or_null(r.distance_m) : nlohmann::ordered_json();
  j["channels"]["corrected"] = channel_json(r.corrected);
  j["channels"]["autonomous"] = channel_json(r.autonomous);
  j["channels"]["selected"] = channel_json(r.selected);
  auto& s = j["scheduler"];
  s["cycles"] = r.cycles;
  s["overruns"] = r.sim_cycles.cycle_overruns;
  s["max_cycle_us"] = number_or_null(r.host_max_cycle_us);
  s["mean_cycle_us"] = number_or_null(r.host_mean_cycle_us);
  s["sim_max_cycle_us"] = r.sim_cycles.max_cycle_us;
  s["sim_mean_cycle_us"] =
      number_or_null(r.cycles ? static_cast<double>(r.sim_cycles.total_cycle_us) / static_cast<double>(r.cycles) : 0.0);
  s["missed_ticks"] = r.sim_cycles.missed_ticks;
  std::uint64_t task_overruns = 0;
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const TaskReport& t : r.tasks) {
    task_overruns += t.sim.overruns;
    tasks.push_back({{"name", t.name},
                     {"rate_hz", t.rate_hz},
                     {"budget_us", t.budget_us},
                     {"runs", t.sim.runs},
                     {"overruns", t.sim.overruns},
                     {"sim_last_us", t.sim.last_us},
                     {"sim_max_us", t.sim.max_us},
                     {"sim_mean_us", number_or_null(t.sim.mean_us())},
                     {"host_max_us", number_or_null(t.host.max_us)},
                     {"host_mean_us", number_or_null(t.host.runs ? t.host.total_us / static_cast<double>(t.host.runs) : 0.0)}});
  }
  s["task_overruns"] = task_overruns;
  s["tasks"] = tasks;
  j["heap_allocations_in_loop"] = r.heap_allocations_in_loop;
  j["abins"] = {{"enabled", r.abins_enabled},
                {"switch_count", r.abins_switch_count},
                {"calibration", r.abins_calibration},
                {"calibration_check", r.abins_calibration_check},
                {"time_in_abins_s", number_or_null(r.abins_time_in_abins_s)}};
  nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
  for (const ModeTransitionRecord& m : r.mode_transitions)
    transitions.push_back({{"t_s", number_or_null(m.t_s)}, {"from", m.from}, {"to", m.to}, {"reason", m.reason}});
  j["modes"] = {{"final", r.final_flight_mode},
                {"launch_t_s", opt(r.launch_t_s)},
                {"transitions", transitions}};
  const FusionConsistencySummary& fc = r.fusion_consistency;
  auto chi2 = [](const Chi2Stats& c) {
    return nlohmann::ordered_json{{"epochs", c.epochs},
                                  {"mean", c.epochs ? number_or_null(c.mean()) : nlohmann::ordered_json()},
                                  {"inside_95_fraction", c.epochs ? number_or_null(c.fraction_inside_95()) : nlohmann::ordered_json()}};
  };
  const fusion::FusionCounters& fk = r.fusion_counters;
  j["fusion"] = {{"enabled", r.corrected_enabled},
                 {"position", {{"accepted", fk.position.accepted}, {"rejected", fk.position.rejected}, {"forced", fk.position.forced}}},
                 {"velocity", {{"accepted", fk.velocity.accepted}, {"rejected", fk.velocity.rejected}, {"forced", fk.velocity.forced}}},
                 {"fixes_invalid", fk.fixes_invalid},
                 {"fixes_outside_history", fk.fixes_outside_history},
                 {"nis_position", chi2(fc.nis_pos)},
                 {"nis_velocity", chi2(fc.nis_vel)},
                 {"nees_position", chi2(fc.nees_pos)},
                 {"nees_velocity", chi2(fc.nees_vel)},
                 {"nees_attitude", chi2(fc.nees_att)},
                 {"covariance_spd", fc.covariance_ok},
                 {"min_correlation_eigenvalue", fc.nees_pos.epochs ? number_or_null(fc.min_eigenvalue) : nlohmann::ordered_json()}};
  j["altitude_aiding"] = {{"enabled", r.altitude_aiding_enabled},
                          {"used", r.altitude_aiding.used},
                          {"rejected", r.altitude_aiding.rejected},
                          {"reacquisitions", r.altitude_aiding.reacquisitions}};
  j["roll"] = {{"method", r.roll_method}, {"corrections", r.roll_corrections}, {"rejected", r.roll_rejected}};
  j["inputs"] = {{"samples", r.inputs.samples},
                 {"missing_samples", r.inputs.missing_samples},
                 {"unhealthy_samples", r.inputs.unhealthy_samples},
                 {"gnss_fixes", r.inputs.gnss_fixes},
                 {"alt_samples", r.inputs.alt_samples},
                 {"gnss_fixes_used", r.inputs.gnss_fixes_used},
                 {"gnss_fixes_refused", r.inputs.gnss_fixes_refused}};
  return j;
}

std::string summary_text(const SummaryContext& ctx, const LockstepResult& r) {
  std::string t = ctx.command + " " + ctx.scenario + ": " + std::to_string(r.cycles) + " cycles (" +
                  fmt(static_cast<double>(r.cycles) * 0.01, "%.2f") + " s), distance " +
                  fmt(r.distance_m > 0 ? std::optional<double>(r.distance_m) : std::nullopt, "%.1f") + " m\n";
  const std::pair<const char*, const std::optional<ChannelErrorSummary>*> ch[] = {
      {"corrected", &r.corrected}, {"autonomous", &r.autonomous}, {"selected", &r.selected}};
  for (const auto& [name, c] : ch) {
    if (!*c) {
      t += std::string("  ") + name + ": not computed\n";
      continue;
    }
    const ChannelErrorSummary& s = **c;
    t += std::string("  ") + name + ": position error final " + fmt(s.pos_err_final_m, "%.4g") + " m (" +
         fmt(s.pos_err_final_pct, "%.3g") + " % of distance), roll error rms " + fmt(s.roll_err_rms_deg, "%.3g") +
         " deg, max " + fmt(s.roll_err_max_deg, "%.3g") + " deg\n";
  }
  t += "  modes: " + r.final_flight_mode + " at the end, launch " +
       (r.launch_t_s ? fmt(r.launch_t_s, "%.2f") + " s" : std::string("not detected")) + "; ";
  if (r.corrected_enabled) {
    const FusionConsistencySummary& fc = r.fusion_consistency;
    t += "fusion: " + std::to_string(r.fusion_counters.position.accepted) + " position fixes accepted, " +
         std::to_string(r.fusion_counters.position.rejected) + " rejected; NEES pos/vel/att mean " +
         fmt(fc.nees_pos.mean(), "%.2f") + "/" + fmt(fc.nees_vel.mean(), "%.2f") + "/" + fmt(fc.nees_att.mean(), "%.2f") +
         ", NIS pos/vel " + fmt(fc.nis_pos.mean(), "%.2f") + "/" + fmt(fc.nis_vel.mean(), "%.2f") + "\n";
  } else {
    t += "fusion: off\n";
  }
  t += "  scheduler: " + std::to_string(r.sim_cycles.cycle_overruns) + " cycle overruns, simulated max cycle " +
       std::to_string(r.sim_cycles.max_cycle_us) + " us, host max cycle " + fmt(r.host_max_cycle_us, "%.1f") +
       " us; heap allocations in loop: " + std::to_string(r.heap_allocations_in_loop) + "\n";
  return t;
}

}  // namespace hins::sim
