#pragma once
// One way to read a command line in every hins executable (hins-sim and its subcommands,
// hins-tlm): CLI11 (Debian's libcli11-dev) declares the options, and this wrapper gives them one
// exit-status policy. A usage problem is a UsageError (the executable prints one line, a pointer
// to --help, and exits 2); --help is a HelpRequested carrying the text (printed on stdout, exit
// 0). Bad input found later (files, values) stays an InputError (exit 2), any other failure
// exit 1.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "hins/sim/usage_error.hpp"

namespace hins::sim {

// Parses args (command-line order, without the program and subcommand names) into app's
// options. `who` names the command in messages ("run", "hins-tlm").
void parse_command_line(CLI::App& app, const std::string& who, const std::vector<std::string>& args);

// The --set KEY.PATH=VALUE check shared by the commands that override scenario keys.
CLI::Validator key_value_validator();
// A whole number >= 0 written in decimal digits only (CLI11 2.1 would wrap "-3" into an
// unsigned option); for seeds and counts.
CLI::Validator whole_number_validator();
// A finite number > 0.
CLI::Validator positive_number_validator();

}  // namespace hins::sim
