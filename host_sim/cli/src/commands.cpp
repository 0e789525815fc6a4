#include "hins/sim/commands.hpp"

#include <unistd.h>

#include <iostream>

#include "hins/sim/alignment_survey.hpp"
#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/json_io.hpp"
#include "hins/sim/plots.hpp"
#include "hins/sim/progress_line.hpp"
#include "hins/sim/recorded_flight.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/sim/scenario_catalog.hpp"
#include "hins/sim/simulated_flight.hpp"
#include "hins/sim/summary.hpp"

namespace hins::sim {
namespace {

ReplacePolicy replace_policy(bool force) { return force ? ReplacePolicy::force : ReplacePolicy::own_output_only; }

// The plots are a convenience: a missing or failing gnuplot must not cost the run its logs.
void write_plots_or_warn(const std::filesystem::path& dir) {
  try {
    write_error_plots(dir);
  } catch (const std::exception& e) {
    std::cerr << "hins-sim: warning: no plots: " << e.what() << "; the logs are kept\n";
  }
}

// Flies the runner with a progress line on stderr when it is a terminal (and not --quiet).
LockstepResult run_with_progress(LockstepRunner& runner, bool quiet, const std::string& label,
                                 std::optional<double> total_s) {
  ProgressLine progress(std::cerr, !quiet && ::isatty(STDERR_FILENO) == 1, label, total_s);
  runner.on_progress([&progress](std::int64_t t_us) { progress.update(t_us, progress.elapsed_s()); });
  LockstepResult r = runner.run();
  progress.finish();
  return r;
}

nlohmann::ordered_json alignment_survey_json(const AlignmentSurveyError& survey) {
  return {{"pos_error_ned_m", {survey.pos_ned_m.x(), survey.pos_ned_m.y(), survey.pos_ned_m.z()}},
          {"yaw_error_deg", survey.yaw_deg}};
}

}  // namespace

// The options run and replay share: scenario overrides, the seed, the output folder policy.
struct CommonOptions {
  CLI::Option* seed = nullptr;
  std::uint64_t seed_value = 0;
};

void add_common_options(CLI::App& app, std::vector<std::string>& sets, bool& force, bool& quiet, bool& gzip,
                        CommonOptions& c, const char* seed_help) {
  app.add_flag("--quiet", quiet, "no progress line on the terminal");
  app.add_flag("--gzip", gzip, "write the inputs, nav_*.csv and fusion.csv as .csv.gz (replay reads them)");
  app.add_option("--set", sets, "override a scenario key, e.g. scenario.duration_s=60 (repeatable)")
      ->check(key_value_validator())
      ->allow_extra_args(false);
  c.seed = app.add_option("--seed", c.seed_value, seed_help)->check(whole_number_validator());
  app.add_flag("--force", force, "replace DIR even if it is a folder hins-sim did not write");
}

RunArgs parse_run_args(const std::vector<std::string>& args) {
  RunArgs a;
  CLI::App app("Flies SCENARIO in host simulation: logs, plots and summary.json into DIR (docs/file-formats.md).",
               "hins-sim run");
  app.add_option("SCENARIO", a.scenario, "a TOML file, or the name of one in host_sim/scenarios (hins-sim scenarios)")
      ->required();
  app.add_option("--out", a.out, "output folder: replaced only if empty or an earlier hins-sim output")->required();
  CommonOptions c;
  add_common_options(app, a.sets, a.force, a.quiet, a.gzip, c, "the run's seed instead of the scenario's scenario.seed");
  bool no_plots = false;
  app.add_flag("--no-plots", no_plots, "write no PNG plots (no gnuplot needed)");
  parse_command_line(app, "run", args);
  if (c.seed->count()) a.seed = c.seed_value;
  a.plots = !no_plots;
  return a;
}

ReplayArgs parse_replay_args(const std::vector<std::string>& args) {
  ReplayArgs a;
  CLI::App app("Flies the firmware on recorded logs (a run's own reproduce it byte for byte).", "hins-sim replay");
  app.add_option("--sensors", a.sensors, "sensors.csv[.gz]: one sample per cycle")->required();
  std::string gnss, alt, truth;
  CLI::Option* gnss_opt = app.add_option("--gnss", gnss, "gnss.csv[.gz]: the decoded fixes");
  CLI::Option* alt_opt = app.add_option("--alt", alt, "alt.csv[.gz]: the altimeter samples");
  CLI::Option* truth_opt = app.add_option("--truth", truth, "truth.csv[.gz]: judge the replay (errors_<channel>.csv)");
  app.add_option("--config", a.config, "the SCENARIO the recording was flown with (its firmware configuration)")
      ->required();
  app.add_option("--out", a.out, "output folder: replaced only if empty or an earlier hins-sim output")->required();
  CommonOptions c;
  add_common_options(app, a.sets, a.force, a.quiet, a.gzip, c,
                     "the recorded run's --seed, if it had one: it draws the same launcher-survey error");
  parse_command_line(app, "replay", args);
  if (gnss_opt->count()) a.gnss = gnss;
  if (alt_opt->count()) a.alt = alt;
  if (truth_opt->count()) a.truth = truth;
  if (c.seed->count()) a.seed = c.seed_value;
  return a;
}

void parse_scenarios_args(const std::vector<std::string>& args) {
  CLI::App app("Lists the built-in scenarios (host_sim/scenarios), a name and a description each.", "hins-sim scenarios");
  parse_command_line(app, "scenarios", args);
}

int command_run(const RunArgs& a) {
  Scenario s = load_scenario(a.scenario, a.sets);
  if (a.seed) s.seed = *a.seed;
  AtomicOutputDir out(a.out, replace_policy(a.force));
  SimulatedFlight flight(s);
  RunLogs logs(out.path(), true, false, a.gzip);
  const AlignmentSurveyError survey = draw_alignment_survey_error(s.alignment_survey, s.seed);
  LockstepRunner runner(surveyed_firmware_config(s.firmware, survey), s.cost_model, flight, logs, flight.device_setup(),
                        flight.gnss_receiver_setup());
  const LockstepResult r = run_with_progress(runner, a.quiet, "hins-sim run " + s.name, s.trajectory.duration_s);
  const SummaryContext ctx{s.name, "run", s.seed, to_string(s.sensor_source)};
  nlohmann::ordered_json j = summary_json(ctx, r);
  j["overrides"] = a.sets;
  j["alignment_survey"] = alignment_survey_json(survey);
  write_json_file(out.path() / "summary.json", j);
  if (a.plots) write_plots_or_warn(out.path());
  out.commit();
  std::cout << summary_text(ctx, r) << "  logs: " << a.out << "\n";
  return 0;
}

int command_replay(const ReplayArgs& a) {
  Scenario s = load_scenario(a.config, a.sets);
  if (a.seed) s.seed = *a.seed;
  RecordingFiles files{a.sensors, std::nullopt, std::nullopt, std::nullopt};
  if (a.gnss) files.gnss = *a.gnss;
  if (a.alt) files.alt = *a.alt;
  if (a.truth) files.truth = *a.truth;
  RecordedFlight flight(files, s.firmware.cycle_us);  // reads and checks everything before any output
  AtomicOutputDir out(a.out, replace_policy(a.force));
  RunLogs logs(out.path(), false, flight.has_chip_axes(), a.gzip);
  // The run navigated with the launcher survey its scenario and seed draw; so does its replay.
  const AlignmentSurveyError survey = draw_alignment_survey_error(s.alignment_survey, s.seed);
  LockstepRunner runner(surveyed_firmware_config(s.firmware, survey), s.cost_model, flight, logs);
  const LockstepResult r = run_with_progress(runner, a.quiet, "hins-sim replay " + a.sensors, std::nullopt);
  const SummaryContext ctx{s.name, "replay", s.seed, "replay"};
  nlohmann::ordered_json j = summary_json(ctx, r);
  j["overrides"] = a.sets;
  j["alignment_survey"] = alignment_survey_json(survey);
  write_json_file(out.path() / "summary.json", j);
  out.commit();
  std::cout << summary_text(ctx, r) << "  logs: " << a.out << "\n";
  return 0;
}

int command_list_scenarios() {
  for (const auto& [name, description] : list_scenarios()) std::cout << name << "\t" << description << "\n";
  return 0;
}

}  // namespace hins::sim
