#pragma once
// Test helper: writes a TOML text to a file of its own per test, so tests can run in parallel.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim::test {

inline std::filesystem::path write_config(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = hins::test::scratch_dir("hins-config-test");
  std::filesystem::create_directories(dir);
  const auto file = dir / (std::string(info->test_suite_name()) + "." + info->name() + ".toml");
  std::ofstream(file) << text;
  return file;
}

using hins::test::input_error;

}  // namespace hins::sim::test
