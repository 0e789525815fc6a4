// The output folder appears complete or not at all, and an old one survives a failed run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <stdexcept>

#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/output_error.hpp"
#include "io_test_files.hpp"

namespace hins::sim {
namespace {

namespace fs = std::filesystem;

// Names in `dir` other than the ones given: leftovers of temporary folders.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicOutputDir, WritesIntoATemporarySiblingUntilCommit) {
  const auto base = test::fresh_dir();
  AtomicOutputDir out(base / "run");
  const std::string tmp_name = out.path().filename().string();
  EXPECT_EQ(out.path().parent_path(), base);
  EXPECT_EQ(tmp_name.rfind("run.tmp-" + std::to_string(::getpid()) + "-", 0), 0u) << tmp_name;
  EXPECT_TRUE(fs::is_directory(out.path()));
  EXPECT_FALSE(fs::exists(base / "run"));
  test::write_text(out.path() / "nav.csv", "t\n");
  out.commit();
  EXPECT_EQ(out.path(), base / "run");
  EXPECT_EQ(test::read_text(base / "run" / "nav.csv"), "t\n");
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
}

// A folder as an earlier run left it: the marker and a log.
void make_previous_output(const fs::path& dir, const std::string& nav) {
  fs::create_directories(dir);
  test::write_text(dir / kOutputMarkerName, "earlier run\n");
  test::write_text(dir / "nav.csv", nav);
}

TEST(AtomicOutputDir, FailedRunLeavesNoTemporaryFolderAndKeepsTheOldOne) {
  const auto base = test::fresh_dir();
  make_previous_output(base / "run", "old\n");
  try {
    AtomicOutputDir out(base / "run");
    test::write_text(out.path() / "nav.csv", "half");
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
  EXPECT_EQ(test::read_text(base / "run" / "nav.csv"), "old\n");
}

TEST(AtomicOutputDir, CommitReplacesTheOldFolderWhole) {
  const auto base = test::fresh_dir();
  make_previous_output(base / "run", "old\n");
  fs::create_directories(base / "run" / "plots");
  test::write_text(base / "run" / "stale.csv", "old\n");
  {
    AtomicOutputDir out(base / "run");
    test::write_text(out.path() / "nav.csv", "new\n");
    out.commit();
  }
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
  EXPECT_EQ(entries(base / "run"), (std::vector<std::string>{kOutputMarkerName, "nav.csv"}));
  EXPECT_EQ(test::read_text(base / "run" / "nav.csv"), "new\n");
}

TEST(AtomicOutputDir, CreatesParentsAndAcceptsATrailingSlash) {
  const auto base = test::fresh_dir();
  AtomicOutputDir out(base / "a" / "b" / "run" / "");
  EXPECT_EQ(out.final_path(), base / "a" / "b" / "run");
  out.commit();
  EXPECT_TRUE(fs::is_directory(base / "a" / "b" / "run"));
}

TEST(AtomicOutputDir, TwoRunsOnTheSameFolderUseDistinctTemporaries) {
  const auto base = test::fresh_dir();
  AtomicOutputDir a(base / "run");
  AtomicOutputDir b(base / "run");
  EXPECT_NE(a.path(), b.path());
  test::write_text(a.path() / "x", "a");
  test::write_text(b.path() / "x", "b");
  a.commit();
  b.commit();  // the later commit wins, whole
  EXPECT_EQ(test::read_text(base / "run" / "x"), "b");
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
}

TEST(AtomicOutputDir, CommittingTwiceIsAProgrammingError) {
  AtomicOutputDir out(test::fresh_dir() / "run");
  out.commit();
  EXPECT_THROW(out.commit(), std::logic_error);
  EXPECT_TRUE(fs::is_directory(out.path()));
}

// The message of the OutputError that constructing an AtomicOutputDir on dir throws.
std::string refusal(const fs::path& dir, ReplacePolicy policy = ReplacePolicy::own_output_only) {
  try {
    AtomicOutputDir out(dir, policy);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AtomicOutputDir, RefusesToReplaceAFileBeforeWritingAnything) {
  const auto base = test::fresh_dir();
  test::write_text(base / "run", "not a folder");
  EXPECT_EQ(refusal(base / "run"), (base / "run").string() + ": exists and is not a folder; not replacing it");
  EXPECT_EQ(refusal(base / "run", ReplacePolicy::force),
            (base / "run").string() + ": exists and is not a folder; not replacing it");
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
  EXPECT_EQ(test::read_text(base / "run"), "not a folder");
}

// The bug of issue 23: a folder holding a user's own file was replaced and the file lost.
TEST(AtomicOutputDir, RefusesToReplaceAFolderItDidNotWrite) {
  const auto base = test::fresh_dir();
  fs::create_directory(base / "thesis");
  test::write_text(base / "thesis" / "thesis.tex", "\\documentclass{book}\n");
  EXPECT_EQ(refusal(base / "thesis"), (base / "thesis").string() + ": exists and was not written by hins-sim (no " +
                                          kOutputMarkerName +
                                          " in it); not replacing it: choose another folder, or add --force to "
                                          "replace it whole");
  EXPECT_EQ(entries(base), (std::vector<std::string>{"thesis"}));
  EXPECT_EQ(entries(base / "thesis"), (std::vector<std::string>{"thesis.tex"}));
}

TEST(AtomicOutputDir, RefusesAtCommitAFolderThatAppearedDuringTheRun) {
  const auto base = test::fresh_dir();
  AtomicOutputDir out(base / "run");
  fs::create_directory(base / "run");
  test::write_text(base / "run" / "notes.txt", "mine\n");
  EXPECT_THROW(out.commit(), OutputError);
  EXPECT_EQ(test::read_text(base / "run" / "notes.txt"), "mine\n");
}

TEST(AtomicOutputDir, ReplacesAnEmptyFolder) {
  const auto base = test::fresh_dir();
  fs::create_directory(base / "run");
  AtomicOutputDir out(base / "run");
  test::write_text(out.path() / "nav.csv", "new\n");
  out.commit();
  EXPECT_EQ(test::read_text(base / "run" / "nav.csv"), "new\n");
}

TEST(AtomicOutputDir, ForceReplacesAForeignFolderWhole) {
  const auto base = test::fresh_dir();
  fs::create_directory(base / "run");
  test::write_text(base / "run" / "notes.txt", "mine\n");
  AtomicOutputDir out(base / "run", ReplacePolicy::force);
  out.commit();
  EXPECT_EQ(entries(base / "run"), (std::vector<std::string>{kOutputMarkerName}));
  EXPECT_EQ(entries(base), (std::vector<std::string>{"run"}));
}

}  // namespace
}  // namespace hins::sim
