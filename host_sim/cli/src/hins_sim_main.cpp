// hins-sim: host-in-the-loop simulation and replay of the hins firmware. `hins-sim --help` and
// `hins-sim COMMAND --help` say how each is called (the options are declared with CLI11 in
// each command; hins/sim/command_line.hpp).
// Exit status: 0 success (and --help), 2 bad command line or bad input (one line on stderr), 1
// any other failure.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/calibrate_command.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/sim/commands.hpp"
#include "hins/sim/design_command.hpp"
#include "hins/sim/input_error.hpp"

namespace {

constexpr const char* kUsage =
    "usage: hins-sim run SCENARIO --out DIR [--set key=value ...] [--seed N] [--no-plots] [--force]\n"
    "       hins-sim replay --sensors FILE [--gnss FILE] [--alt FILE] --config SCENARIO --out DIR\n"
    "                       [--truth FILE] [--set key=value ...] [--seed N] [--force]\n"
    "       hins-sim design --rho R --accel-error DA [--omega W ...] [--json] [--plots DIR] (docs/abins.md)\n"
    "       hins-sim calibrate ...    (turntable calibration of the accelerometer block, docs/calibration.md)\n"
    "       hins-sim scenarios        (lists the built-in scenarios)\n"
    "       hins-sim COMMAND --help   (each command's options)\n"
    "SCENARIO is a file path or the name of a file in host_sim/scenarios/.\n"
    "--out DIR replaces DIR only if it is empty or an earlier hins-sim output (it holds .hins-output);\n"
    "--force replaces any folder. replay --seed N: the recorded run's --seed, if it had one.\n";

int dispatch(const std::string& cmd, const std::vector<std::string>& args) {
  if (cmd == "run") return hins::sim::command_run(hins::sim::parse_run_args(args));
  if (cmd == "replay") return hins::sim::command_replay(hins::sim::parse_replay_args(args));
  if (cmd == "scenarios") {
    hins::sim::parse_scenarios_args(args);
    return hins::sim::command_list_scenarios();
  }
  if (cmd == "design") return hins::sim::command_design(args);
  return hins::sim::command_calibrate(args);
}

bool is_command(const std::string& cmd) {
  for (const char* c : {"run", "replay", "scenarios", "design", "calibrate"})
    if (cmd == c) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  if (!is_command(cmd)) {
    std::cerr << "hins-sim: unknown command '" << cmd << "' (expected run, replay, design, calibrate or scenarios)\n"
              << kUsage;
    return 2;
  }
  try {
    return dispatch(cmd, args);
  } catch (const hins::sim::HelpRequested& h) {
    std::cout << h.what();
    return 0;
  } catch (const hins::sim::UsageError& e) {
    std::cerr << "hins-sim " << e.what() << " (hins-sim " << cmd << " --help)\n";
    return 2;
  } catch (const hins::sim::InputError& e) {
    std::cerr << "hins-sim: " << e.what() << "\n";
    return 2;
  } catch (const hins::sim::OutputRefused& e) {
    std::cerr << "hins-sim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hins-sim: error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    std::cerr << "hins-sim: error: an unknown exception\n";
    return 1;
  }
}
