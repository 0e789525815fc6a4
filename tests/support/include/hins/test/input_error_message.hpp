#pragma once
// input_error: what a bad-input test compares — the one-line message of the InputError that f
// throws (docs/file-formats.md, "Error messages"), or "(no error)" when f accepts its input.
#include <string>

#include "hins/sim/input_error.hpp"

namespace hins::test {

template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const hins::sim::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace hins::test
