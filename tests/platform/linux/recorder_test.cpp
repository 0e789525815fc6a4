// The flight recorder: files in replay's formats, rotation, the disk budget, and what a power
// cut leaves (at most the second since the last commit lost, no corrupt file).
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "hins/platform/flight_recorder.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/run_logs.hpp"
#include "hins/test/scratch_dir.hpp"

namespace {

using namespace hins;
using namespace hins::platform;
namespace fs = std::filesystem;

// Cycle k: a sample at k·10 ms with recognisable values, a fix every 100 cycles, nav outputs.
void fill(RecordEntry& e, int k) {
  e = RecordEntry{};
  e.has_sample = true;
  e.sample.t_us = static_cast<std::int64_t>(k) * 10000;
  e.sample.dt_us = 10000;
  e.sample.gyro_radps = {0.001 * k, -0.5, 1.0 / 3.0};
  e.sample.acc_mps2 = {0, 0, -9.81};
  e.sample.has_chip_axes = true;
  for (int i = 0; i < 18; ++i) e.sample.b_mps2[static_cast<std::size_t>(i)] = i * 0.1;
  e.sample.health = k % 7 == 0 ? 2u : 0u;
  if (k % 100 == 0) {
    e.fix_count = 1;
    e.fixes[0].t_us = e.sample.t_us - 50000;
    e.fixes[0].t_rx_us = e.sample.t_us;
    e.fixes[0].lat_rad = 0.87;
    e.fixes[0].lon_rad = 0.63;
    e.fixes[0].pos_std_m = 2.5;
  }
  e.nav.t_us = e.sample.t_us;
  e.nav.sample_ok = true;
  e.nav.corrected.mode = app::ChannelMode::gyro;
  e.nav.autonomous.mode = app::ChannelMode::abins;
  e.nav.selected.mode = app::ChannelMode::abins;
  e.nav.autonomous.state.h_m = 1000 + k;
}

void push(FlightRecorder& r, int from, int to) {
  for (int k = from; k < to;) {
    RecordEntry* e = r.claim();
    if (e == nullptr) {  // the test outruns the writer: a board would drop; here we wait
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    fill(*e, k++);
    r.commit();
  }
}

void wait_written(const FlightRecorder& r, std::uint64_t n) {
  for (int i = 0; i < 5000 && r.stats().written < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

sim::CsvTable sensors(const fs::path& dir) {
  return sim::read_csv(dir / "sensors.csv", sim::columns::sensors(), sim::columns::sensors_optional());
}

// Every recorded file reads back as replay reads it.
void expect_readable(const fs::path& dir) {
  EXPECT_NO_THROW(sensors(dir)) << dir;
  EXPECT_NO_THROW(sim::read_csv(dir / "gnss.csv", sim::columns::gnss(), sim::columns::gnss_optional())) << dir;
  EXPECT_NO_THROW(sim::read_csv(dir / "alt.csv", sim::columns::alt())) << dir;
  for (const char* nav : {"nav_corrected.csv", "nav_autonomous.csv", "nav_selected.csv"})
    EXPECT_NO_THROW(sim::read_csv(dir / nav, sim::columns::nav(), {}, 2)) << dir / nav;
}

// A recorder on a fresh folder, started.
RecorderConfig config(const std::string& name, std::uint32_t segment_cycles,
                      std::uint64_t max_total_bytes = RecorderConfig{}.max_total_bytes) {
  RecorderConfig cfg;
  cfg.dir = hins::test::fresh_scratch_dir(name);
  cfg.segment_cycles = segment_cycles;
  cfg.max_total_bytes = max_total_bytes;
  return cfg;
}

std::unique_ptr<FlightRecorder> started(const RecorderConfig& cfg) {
  auto r = std::make_unique<FlightRecorder>(cfg);
  EXPECT_TRUE(r->start()) << r->error();
  return r;
}

TEST(FlightRecorder, RotatesIntoSealedSegmentsThatJoinIntoOneReplayableSet) {
  const RecorderConfig cfg = config("rec_rotate", 100);
  const fs::path dir = cfg.dir;
  auto rp = started(cfg);
  FlightRecorder& r = *rp;
  EXPECT_EQ(r.run_dir().filename(), "run-000001");
  push(r, 1, 451);
  r.stop();
  const RecorderStats s = r.stats();
  EXPECT_EQ(s.written, 450u);  // (dropped counts the test's retries when it outran the writer)
  EXPECT_EQ(s.write_errors, 0u);
  for (int seg = 1; seg <= 5; ++seg) {
    const fs::path d = r.run_dir() / ("seg-000" + std::to_string(seg));
    ASSERT_TRUE(fs::is_directory(d)) << d;
    expect_readable(d);
    EXPECT_EQ(sensors(d).rows.size(), seg < 5 ? 100u : 50u) << d;
    EXPECT_FALSE(fs::exists(d / "commit"));
  }
  EXPECT_FALSE(fs::exists(r.run_dir() / "seg-0005.open"));

  const fs::path joined = dir / "joined";
  FlightRecorder::join_run(r.run_dir(), joined);
  expect_readable(joined);
  const sim::CsvTable t = sensors(joined);
  ASSERT_EQ(t.rows.size(), 450u);
  EXPECT_EQ(t.columns, sim::sensors_log_columns(true));  // with b1..b18, health, saturated
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_DOUBLE_EQ(t.rows[i][0], static_cast<double>(i + 1) * 0.01);
    EXPECT_EQ(t.rows[i][1], 0.001 * static_cast<double>(i + 1));  // round-trip text: exact
  }
  EXPECT_EQ(sim::read_csv(joined / "gnss.csv", sim::columns::gnss(), sim::columns::gnss_optional()).rows.size(), 4u);
  EXPECT_EQ(sim::read_csv(joined / "nav_autonomous.csv", sim::columns::nav(), {}, 2).rows.size(), 450u);

  // The next start is a new run.
  FlightRecorder again(cfg);
  ASSERT_TRUE(again.start());
  EXPECT_EQ(again.run_dir().filename(), "run-000002");
  again.stop();
}

TEST(FlightRecorder, KeepsWithinItsDiskBudgetDeletingTheOldestSegments) {
  const RecorderConfig cfg = config("rec_budget", 100, 400 * 1024);  // a segment of 100 cycles is ≈ 120 kB
  const fs::path dir = cfg.dir;
  auto rp = started(cfg);
  FlightRecorder& r = *rp;
  push(r, 1, 2001);
  r.stop();
  EXPECT_GT(r.stats().deleted_segments, 0u);
  EXPECT_LE(FlightRecorder::recorded_bytes(dir), cfg.max_total_bytes);
  EXPECT_FALSE(fs::exists(r.run_dir() / "seg-0001"));  // the oldest went first
  char newest[16];
  std::snprintf(newest, sizeof newest, "seg-%04u", static_cast<unsigned>(r.stats().segments));
  EXPECT_TRUE(fs::exists(r.run_dir() / newest)) << newest;  // the newest stays
  // A run whose start was deleted cannot replay from power-up: join says so.
  try {
    FlightRecorder::join_run(r.run_dir(), dir / "joined");
    FAIL() << "join of a run without its first segment";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("seg-0001"), std::string::npos) << e.what();
  }
}

// Appends what a power cut may leave beyond the last fdatasync: a torn row and garbage blocks.
void tear(const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::app);
  out << "12.34,0.5,-0.2";
  out.write("\0\0\0\0\0\0\0\0", 8);
  out << "\n1,2\n";
}

TEST(FlightRecorder, APowerCutLosesAtMostTheLastSecondAndLeavesNoCorruptFile) {
  const RecorderConfig cfg = config("rec_cut", 1000);
  const fs::path dir = cfg.dir;
  auto rp = started(cfg);
  FlightRecorder& r = *rp;
  push(r, 1, 351);
  wait_written(r, 350);
  const fs::path open = r.run_dir() / "seg-0001.open";
  r.abandon();  // the process dies: no final commit, no seal
  ASSERT_TRUE(fs::is_directory(open));
  for (const char* f : kRecordedFiles) tear(open / f);

  const RecoveryReport rep = FlightRecorder::recover(dir);
  EXPECT_EQ(rep.segments, 1);
  EXPECT_GT(rep.bytes_cut, 0u);
  const fs::path sealed = r.run_dir() / "seg-0001";
  ASSERT_TRUE(fs::is_directory(sealed));
  EXPECT_FALSE(fs::exists(open));
  expect_readable(sealed);
  const std::size_t kept = sensors(sealed).rows.size();
  EXPECT_EQ(kept, 300u) << "commits every 100 cycles: the 50 cycles after the last one are lost";
  EXPECT_GE(kept + cfg.cycles_per_commit, 350u) << "more than one second lost";
  EXPECT_EQ(sim::read_csv(sealed / "nav_selected.csv", sim::columns::nav(), {}, 2).rows.size(), kept);
}

TEST(FlightRecorder, ATornCommitRecordFallsBackToTheOlderSlot) {
  const RecorderConfig cfg = config("rec_torn_commit", RecorderConfig{}.segment_cycles);
  const fs::path dir = cfg.dir;
  auto rp = started(cfg);
  FlightRecorder& r = *rp;
  push(r, 1, 251);
  wait_written(r, 250);
  const fs::path open = r.run_dir() / "seg-0001.open";
  r.abandon();
  // Commits so far: headers (seq 1), 100 cycles (seq 2), 200 cycles (seq 3, slot 1). Tear slot 1.
  {
    const int fd = ::open((open / "commit").c_str(), O_WRONLY);
    ASSERT_GE(fd, 0);
    const char junk[4] = {1, 2, 3, 4};
    ASSERT_EQ(pwrite(fd, junk, sizeof junk, 128 + 20), 4);
    ::close(fd);
  }
  FlightRecorder::recover(dir);
  const fs::path sealed = r.run_dir() / "seg-0001";
  expect_readable(sealed);
  EXPECT_EQ(sensors(sealed).rows.size(), 100u);
}

}  // namespace
