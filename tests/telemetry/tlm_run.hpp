#pragma once
// hins-tlm run in the test process: its exit status and what it wrote.
#include <sstream>
#include <string>
#include <vector>

#include "hins/sim/tlm_cli.hpp"

namespace hins::sim::testing {

struct TlmRun {
  int rc = 0;
  std::string out, err;
};

inline TlmRun tlm(const std::vector<std::string>& args, bool refresh = false, const std::string& stdin_text = "") {
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  TlmRun r;
  r.rc = run_tlm(args, in, out, err, refresh);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace hins::sim::testing
