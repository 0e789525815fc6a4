#pragma once
// What a bad command line and --help throw (hins/sim/command_line.hpp reads command lines).
#include <stdexcept>

namespace hins::sim {

// One line naming the command and the problem; the executable adds a pointer to --help and
// exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// what() is the help text of the command that was asked for it; printed on stdout, exit 0.
class HelpRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hins::sim
