#pragma once
// The lab run of docs/calibration.md "End to end", through the command itself:
//   hins-sim calibrate --program tumble --noise-class board --set imu.enabled=false --out DIR
// (the module of seed-uncalibrated), into a fresh temporary DIR; returns DIR/calibration.toml.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hins/sim/calibrate_command.hpp"
#include "hins/test/scratch_dir.hpp"

namespace hins::sim::test {

inline std::filesystem::path lab_calibration(const std::string& name, std::vector<std::string> extra = {}) {
  const std::filesystem::path dir = hins::test::scratch_dir("hins_calib_e2e_" + name);
  std::filesystem::remove_all(dir);
  std::vector<std::string> args{"--program", "tumble", "--noise-class", "board", "--set", "imu.enabled=false",
                                "--out", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  EXPECT_EQ(command_calibrate(args), 0);
  return dir / "calibration.toml";
}

}  // namespace hins::sim::test
