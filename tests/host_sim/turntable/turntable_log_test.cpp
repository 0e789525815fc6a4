#include "hins/sim/turntable_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "hins/sim/calibration_session.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/turntable_simulator.hpp"
#include "turntable_test_setup.hpp"
#include "hins/test/scratch_dir.hpp"
#include "hins/test/input_error_message.hpp"

namespace hins::sim {
namespace {

TEST(TurntableLog, RecordedLogCalibratesToTheBitAsTheSimulation) {
  const TurntableSetup s = test::program_setup("seed-simple", {"program.duration_s=10"});
  TurntableSimulator sim(s);
  const std::vector<TurntableRecord> rec = sim.record();
  const std::filesystem::path file = hins::test::fresh_scratch_dir("log") / "turntable.csv";
  write_turntable_log(file, rec, {"a comment"});
  const std::vector<TurntableRecord> back = read_turntable_log(file);
  ASSERT_EQ(back.size(), rec.size());
  const CalibrationOutcome a = calibrate_records(s, rec, false), b = calibrate_records(s, back, false);
  ASSERT_EQ(a.failed_channel, -1);
  EXPECT_EQ(a.result.crc, b.result.crc);
  EXPECT_TRUE(back.front().has_imu);
}

TEST(TurntableLog, UnwrapsWrappedEncoderAngles) {
  const TurntableSetup s = test::program_setup("tumble", {"program.duration_s=10", "imu.enabled=false"});
  TurntableSimulator sim(s);
  std::vector<TurntableRecord> rec = sim.record();
  const std::filesystem::path file = hins::test::fresh_scratch_dir("wrap") / "turntable.csv";
  std::vector<TurntableRecord> wrapped = rec;
  for (TurntableRecord& r : wrapped)
    for (double& a : r.angle_deg) a = std::remainder(a, 360.0);
  write_turntable_log(file, wrapped);
  const std::vector<TurntableRecord> back = read_turntable_log(file);
  EXPECT_FALSE(back.front().has_imu);
  for (std::size_t k = 0; k < rec.size(); k += 97)
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[k].angle_deg[a], rec[k].angle_deg[a] - (rec[0].angle_deg[a] - back[0].angle_deg[a]), 1e-9);
}

std::string error_of(const std::string& text) {
  const std::filesystem::path file = hins::test::fresh_scratch_dir("badlog") / "turntable.csv";
  std::ofstream(file) << text;
  return hins::test::input_error([&] { read_turntable_log(file); });
}

const std::string kHeader = "t,outer_deg,middle_deg,inner_deg,outer_dps,middle_dps,inner_dps,temp_c,a1,a2,a3,a4,a5,a6,a7,a8,a9";
const std::string kRow = ",0,0,0,0,0,0,25,1,2,3,4,5,6,7,8,9\n";

TEST(TurntableLog, BadLogsAreOneInputErrorLine) {
  const struct {
    std::string text, expected;
  } cases[] = {
      {"t,outer_deg\n0,1\n", "missing column 'middle_deg'"},
      {kHeader + ",gyro_x\n0" + kRow.substr(0, kRow.size() - 1) + ",1\n0.01" + kRow.substr(0, kRow.size() - 1) + ",1\n",
       "come all together or not at all"},
      {kHeader + "\n0" + kRow + "0.01" + kRow + "0.03" + kRow, "turntable.csv:4: column 't': sample interval 0.0199"},
      {kHeader + "\n0" + kRow, "needs at least two rows"},
      {kHeader + "\n0" + kRow + "0.01,x" + kRow.substr(2), "column 'outer_deg': 'x' is not a number"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "got: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace hins::sim
