// `--out DIR` never costs a user a file hins-sim did not write (issue 23: a folder holding
// thesis.tex was replaced and the file lost), and a failed plot never costs the run its logs.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kMinimal =
    "[scenario]\nname = \"tiny\"\n[start]\nlat_deg = 50.0\nlon_deg = 36.2\nh_m = 1000.0\n"
    "[[segment]]\nduration_s = 1.0\n[sensors]\nsource = \"exact\"\n[firmware.alignment]\nduration_s = 0.5\n";

struct Folder {
  fs::path dir = hins::test::fresh_scratch_dir("hins_output_folder");
  fs::path scenario = dir / "tiny.toml";
  Folder() { write(scenario, kMinimal); }
  hins::sim::RunArgs run_into(const fs::path& out, bool force = false) const {
    hins::sim::RunArgs a;
    a.scenario = scenario.string();
    a.out = out.string();
    a.plots = false;
    a.force = force;
    return a;
  }
};

// Names in dir, sorted.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(OutputFolder, RunRefusesAFolderItDidNotWriteAndKeepsItsFiles) {
  const Folder f;
  fs::create_directory(f.dir / "thesis");
  write(f.dir / "thesis" / "thesis.tex", "\\documentclass{book}\n");
  EXPECT_THROW(hins::sim::command_run(f.run_into(f.dir / "thesis")), hins::sim::OutputRefused);
  EXPECT_EQ(read(f.dir / "thesis" / "thesis.tex"), "\\documentclass{book}\n");
  EXPECT_EQ(entries(f.dir), (std::vector<std::string>{"thesis", "tiny.toml"}));  // no temporary left
}

TEST(OutputFolder, RunReplacesItsOwnEarlierOutput) {
  const Folder f;
  ASSERT_EQ(hins::sim::command_run(f.run_into(f.dir / "out")), 0);
  EXPECT_TRUE(fs::exists(f.dir / "out" / hins::sim::kOutputMarkerName));
  write(f.dir / "out" / "stale.csv", "from the first run\n");
  ASSERT_EQ(hins::sim::command_run(f.run_into(f.dir / "out")), 0);
  EXPECT_FALSE(fs::exists(f.dir / "out" / "stale.csv"));
  EXPECT_TRUE(fs::exists(f.dir / "out" / "summary.json"));
}

TEST(OutputFolder, ForceReplacesAForeignFolder) {
  const Folder f;
  fs::create_directory(f.dir / "mine");
  write(f.dir / "mine" / "notes.txt", "x");
  ASSERT_EQ(hins::sim::command_run(f.run_into(f.dir / "mine", true)), 0);
  EXPECT_FALSE(fs::exists(f.dir / "mine" / "notes.txt"));
  EXPECT_TRUE(fs::exists(f.dir / "mine" / "summary.json"));
}

TEST(OutputFolder, MissingGnuplotKeepsTheLogsAndWarns) {
  const Folder f;
  hins::sim::RunArgs a = f.run_into(f.dir / "out");
  a.scenario = "seed-ideal";  // past the launch (10 s), so that there are errors to plot
  a.sets = {"scenario.duration_s=12"};
  a.plots = true;
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (f.dir / "no-programs-here").c_str(), 1);  // no gnuplot to be found
  testing::internal::CaptureStderr();
  const int rc = hins::sim::command_run(a);
  const std::string err = testing::internal::GetCapturedStderr();
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(rc, 0);
  EXPECT_TRUE(fs::exists(f.dir / "out" / "summary.json"));
  EXPECT_TRUE(fs::exists(f.dir / "out" / "nav_autonomous.csv"));
  EXPECT_NE(err.find("warning: no plots"), std::string::npos) << err;
  EXPECT_NE(err.find("gnuplot"), std::string::npos) << err;
}

// The executable's side: one line, exit status 2, as for any other usage problem.
TEST(OutputFolder, HinsSimExitsTwoWithOneLineOnRefusal) {
  const Folder f;
  fs::create_directory(f.dir / "thesis");
  write(f.dir / "thesis" / "thesis.tex", "x");
  const std::string cmd = std::string(HINS_SIM_EXE) + " run " + f.scenario.string() + " --no-plots --out " +
                          (f.dir / "thesis").string() + " 2>" + (f.dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = read(f.dir / "err.txt");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("not written by hins-sim"), std::string::npos) << err;
  EXPECT_NE(err.find("--force"), std::string::npos) << err;
  EXPECT_EQ(read(f.dir / "thesis" / "thesis.tex"), "x");
}

}  // namespace
