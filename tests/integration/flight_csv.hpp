#pragma once
// The rows of a hins-sim log as text fields, header and '#' comments skipped: the flight tests
// read roll_corrections.csv, whose text columns sit between numbers.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hins::test {

inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  return rows;
}

}  // namespace hins::test
