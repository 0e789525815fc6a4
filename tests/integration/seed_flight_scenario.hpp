#pragma once
// The flight tests' scenarios: host_sim/scenarios/seed.toml (its sensors, errors and firmware
// settings) with its motion replaced by other [[segment]] tables, written to a test folder.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include "hins/test/scratch_dir.hpp"

namespace hins::test {

inline std::filesystem::path seed_with_segments(const std::string& name, const std::string& segments) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(HINS_SOURCE_DIR) / "host_sim/scenarios/seed.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto begin = s.find("[[segment]]"), end = s.find("[sensors]");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  s.replace(begin, end - begin, segments);
  const fs::path dir = hins::test::fresh_scratch_dir("hins_roll_flight_" + name);
  std::ofstream(dir / "scenario.toml") << s;
  return dir / "scenario.toml";
}

}  // namespace hins::test
