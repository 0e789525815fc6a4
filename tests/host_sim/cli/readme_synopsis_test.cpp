// The README's synopsis is what the executables accept: every command it lists answers --help
// with exit status 0, and every option the synopsis names for it is in that help (issue 23:
// `run --help` and `design --help` exited 2, and the synopsis had lost `calibrate`).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Ran {
  int status = -1;
  std::string out;
};

Ran run(const std::string& cmd) {
  Ran r;
  FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) r.out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// Command word -> the options the README's synopsis lines name for it ("    hins-sim run ...").
std::map<std::string, std::set<std::string>> synopsis(const std::string& tool) {
  std::ifstream in(fs::path(HINS_SOURCE_DIR) / "README.md");
  std::map<std::string, std::set<std::string>> out;
  const std::regex line("^    " + tool + " ([a-z]+)(.*)$"), option("--[a-z0-9-]+");
  std::string text, last;
  while (std::getline(in, text)) {
    std::smatch m;
    std::string rest;
    if (std::regex_match(text, m, line)) {
      last = m[1];
      rest = m[2];
    } else if (!last.empty() && text.rfind("                ", 0) == 0) {
      rest = text;  // a continuation line of the previous command
    } else {
      last.clear();
      continue;
    }
    auto& opts = out[last];
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), option); it != std::sregex_iterator(); ++it)
      opts.insert(it->str());
  }
  return out;
}

TEST(ReadmeSynopsis, EveryHinsSimCommandAnswersHelpWithItsOptions) {
  const auto commands = synopsis("hins-sim");
  for (const char* c : {"run", "replay", "design", "calibrate", "scenarios"})
    EXPECT_TRUE(commands.count(c)) << "README's synopsis does not list hins-sim " << c;
  for (const auto& [cmd, options] : commands) {
    const Ran r = run(std::string(HINS_SIM_EXE) + " " + cmd + " --help");
    EXPECT_EQ(r.status, 0) << "hins-sim " << cmd << " --help";
    for (const std::string& o : options)
      EXPECT_NE(r.out.find(o), std::string::npos) << "hins-sim " << cmd << " --help does not know " << o;
  }
}

TEST(ReadmeSynopsis, TopLevelHelpAndHinsTlmHelpExitZero) {
  EXPECT_EQ(run(std::string(HINS_SIM_EXE) + " --help").status, 0);
  const Ran tlm = run(std::string(HINS_TLM_EXE) + " --help");
  EXPECT_EQ(tlm.status, 0);
  for (const char* o : {"--csv", "--once", "--duration", "--iface", "--print-dbc", "--command"})
    EXPECT_NE(tlm.out.find(o), std::string::npos) << o;
  EXPECT_EQ(run(std::string(HINS_SIM_EXE)).status, 2);  // no command: usage, exit 2
  EXPECT_EQ(run(std::string(HINS_SIM_EXE) + " frobnicate").status, 2);
}

TEST(ReadmeSynopsis, TheScenariosTheReadmeNamesAreTheShippedOnes) {
  const Ran r = run(std::string(HINS_SIM_EXE) + " scenarios");
  ASSERT_EQ(r.status, 0);
  std::ifstream in(fs::path(HINS_SOURCE_DIR) / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& e : fs::directory_iterator(fs::path(HINS_SOURCE_DIR) / "host_sim" / "scenarios")) {
    const std::string name = e.path().stem().string();
    EXPECT_NE(r.out.find(name + "\t"), std::string::npos) << name << " missing from hins-sim scenarios";
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " missing from the README";
  }
}

}  // namespace
