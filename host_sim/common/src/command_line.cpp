#include "hins/sim/command_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace hins::sim {

void parse_command_line(CLI::App& app, const std::string& who, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    throw HelpRequested(app.help());
  } catch (const CLI::ParseError& e) {
    throw UsageError(who + ": " + e.what());
  }
}

CLI::Validator key_value_validator() {
  return CLI::Validator(
      [](const std::string& kv) {
        if (kv.find('=') == std::string::npos || kv.front() == '=') return kv + ": expected key.path=value";
        return std::string();
      },
      "KEY.PATH=VALUE");
}

CLI::Validator whole_number_validator() {
  return CLI::Validator(
      [](const std::string& v) {
        const bool digits = !v.empty() && std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; });
        return digits ? std::string() : v + ": expected a non-negative integer";
      },
      "N");
}

CLI::Validator positive_number_validator() {
  return CLI::Validator(
      [](const std::string& v) {
        char* end = nullptr;
        const double d = std::strtod(v.c_str(), &end);
        const bool ok = !v.empty() && end == v.c_str() + v.size() && std::isfinite(d) && d > 0;
        return ok ? std::string() : v + ": expected a number > 0";
      },
      "X>0");
}

}  // namespace hins::sim
