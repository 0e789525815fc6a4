#pragma once
// Test helpers: a fresh folder per test (tests run in parallel), and whole-file text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim::test {

inline std::filesystem::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return hins::test::fresh_scratch_dir(std::string(info->test_suite_name()) + "." + info->name());
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

using hins::test::input_error;

}  // namespace hins::sim::test
