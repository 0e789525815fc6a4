#pragma once
// The hins-sim subcommands, separate from main() so that tests can drive them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hins/sim/command_line.hpp"  // UsageError, HelpRequested

namespace hins::sim {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  bool plots = true;
  bool force = false;  // --force: replace DIR even if hins-sim did not write it
  bool quiet = false;  // --quiet: no progress line on a terminal
  bool gzip = false;   // --gzip: the big logs as *.csv.gz
};

struct ReplayArgs {
  std::string sensors, config, out;
  std::optional<std::string> gnss, alt, truth;
  std::vector<std::string> sets;
  // The recorded run's seed (run --seed N); the scenario's seed if absent. It draws the same
  // launcher-survey error the run navigated with, so that the replay reproduces the run.
  std::optional<std::uint64_t> seed;
  bool force = false;
  bool quiet = false;
  bool gzip = false;
};

// UsageError for a bad command line, HelpRequested for --help.
RunArgs parse_run_args(const std::vector<std::string>& args);
ReplayArgs parse_replay_args(const std::vector<std::string>& args);
void parse_scenarios_args(const std::vector<std::string>& args);

int command_run(const RunArgs& a);
int command_replay(const ReplayArgs& a);
int command_list_scenarios();

}  // namespace hins::sim
