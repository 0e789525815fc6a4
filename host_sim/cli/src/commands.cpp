#include "hins/sim/commands.hpp"

#include <charconv>
#include <iostream>

#include "hins/sim/alignment_survey.hpp"
#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/json_io.hpp"
#include "hins/sim/plots.hpp"
#include "hins/sim/recorded_flight.hpp"
#include "hins/sim/scenario.hpp"
#include "hins/sim/scenario_catalog.hpp"
#include "hins/sim/simulated_flight.hpp"
#include "hins/sim/summary.hpp"

namespace hins::sim {
namespace {

// Takes the value of an option that needs one ("--out DIR").
const std::string& value_of(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) throw UsageError("option " + args[i] + " needs a value");
  return args[++i];
}

std::uint64_t parse_seed(const std::string& s) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw UsageError("--seed " + s + ": expected a non-negative integer");
  return v;
}

void check_set(const std::string& kv) {
  if (kv.find('=') == std::string::npos || kv.front() == '=')
    throw UsageError("--set " + kv + ": expected key.path=value");
}

ReplacePolicy replace_policy(bool force) { return force ? ReplacePolicy::force : ReplacePolicy::own_output_only; }

// The plots are a convenience: a missing or failing gnuplot must not cost the run its logs.
void write_plots_or_warn(const std::filesystem::path& dir) {
  try {
    write_error_plots(dir);
  } catch (const std::exception& e) {
    std::cerr << "hins-sim: warning: no plots: " << e.what() << "; the logs are kept\n";
  }
}

nlohmann::ordered_json alignment_survey_json(const AlignmentSurveyError& survey) {
  return {{"pos_error_ned_m", {survey.pos_ned_m.x(), survey.pos_ned_m.y(), survey.pos_ned_m.z()}},
          {"yaw_error_deg", survey.yaw_deg}};
}

}  // namespace

RunArgs parse_run_args(const std::vector<std::string>& args) {
  RunArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    if (o == "--out") a.out = value_of(args, i);
    else if (o == "--set") { a.sets.push_back(value_of(args, i)); check_set(a.sets.back()); }
    else if (o == "--seed") a.seed = parse_seed(value_of(args, i));
    else if (o == "--no-plots") a.plots = false;
    else if (o == "--force") a.force = true;
    else if (o.rfind("--", 0) == 0) throw UsageError("run: unknown option " + o);
    else if (a.scenario.empty()) a.scenario = o;
    else throw UsageError("run: unexpected argument '" + o + "' (one SCENARIO only)");
  }
  if (a.scenario.empty()) throw UsageError("run: SCENARIO is missing");
  if (a.out.empty()) throw UsageError("run: --out DIR is missing");
  return a;
}

ReplayArgs parse_replay_args(const std::vector<std::string>& args) {
  ReplayArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    if (o == "--sensors") a.sensors = value_of(args, i);
    else if (o == "--gnss") a.gnss = value_of(args, i);
    else if (o == "--alt") a.alt = value_of(args, i);
    else if (o == "--truth") a.truth = value_of(args, i);
    else if (o == "--config") a.config = value_of(args, i);
    else if (o == "--out") a.out = value_of(args, i);
    else if (o == "--set") { a.sets.push_back(value_of(args, i)); check_set(a.sets.back()); }
    else if (o == "--seed") a.seed = parse_seed(value_of(args, i));
    else if (o == "--force") a.force = true;
    else throw UsageError("replay: unknown argument " + o);
  }
  if (a.sensors.empty()) throw UsageError("replay: --sensors FILE is missing");
  if (a.config.empty()) throw UsageError("replay: --config SCENARIO is missing");
  if (a.out.empty()) throw UsageError("replay: --out DIR is missing");
  return a;
}

int command_run(const RunArgs& a) {
  Scenario s = load_scenario(a.scenario, a.sets);
  if (a.seed) s.seed = *a.seed;
  AtomicOutputDir out(a.out, replace_policy(a.force));
  SimulatedFlight flight(s);
  RunLogs logs(out.path(), true, false);
  const AlignmentSurveyError survey = draw_alignment_survey_error(s.alignment_survey, s.seed);
  LockstepRunner runner(surveyed_firmware_config(s.firmware, survey), s.cost_model, flight, logs, flight.device_setup(),
                        flight.gnss_receiver_setup());
  const LockstepResult r = runner.run();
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
  RunLogs logs(out.path(), false, flight.has_chip_axes());
  // The run navigated with the launcher survey its scenario and seed draw; so does its replay.
  const AlignmentSurveyError survey = draw_alignment_survey_error(s.alignment_survey, s.seed);
  LockstepRunner runner(surveyed_firmware_config(s.firmware, survey), s.cost_model, flight, logs);
  const LockstepResult r = runner.run();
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
