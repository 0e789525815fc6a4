#pragma once
// scratch_dir: where a test writes its files. ctest runs every test of a binary as a process of
// its own and several at once, so two tests sharing one static run must not share one folder
// (one's remove_all deletes what the other is reading). Each process writes under
// <TempDir>/hins-test-<pid>/, removed when the process exits; HINS_KEEP_TEST_OUTPUT=1 keeps it
// for a look at the logs.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace hins::test {

namespace detail {
struct ScratchRoot {
  std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / ("hins-test-" + std::to_string(::getpid()));
  ScratchRoot() { std::filesystem::create_directories(path); }
  ~ScratchRoot() {
    const char* keep = std::getenv("HINS_KEEP_TEST_OUTPUT");
    if (keep != nullptr && std::string(keep) == "1") return;
    std::error_code ignored;  // a failed clean-up must not fail the test run
    std::filesystem::remove_all(path, ignored);
  }
  ScratchRoot(const ScratchRoot&) = delete;
  ScratchRoot& operator=(const ScratchRoot&) = delete;
};
}  // namespace detail

// The folder (or file) `name` in this process's scratch folder; the folder itself exists.
inline std::filesystem::path scratch_dir(const std::string& name) {
  static const detail::ScratchRoot root;
  return root.path / name;
}

// The folder `name` in this process's scratch folder, emptied and created: for a test that
// writes a run of files and checks what is there.
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  const std::filesystem::path p = scratch_dir(name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace hins::test
