#pragma once
// The board's flight recorder: every cycle's sensor sample, the GNSS fixes and altimeter
// samples that reached the firmware, and the three nav outputs, in exactly the files and
// formats `hins-sim replay` reads and `hins-sim run` writes (docs/file-formats.md; the rows come
// from host_sim's RunLogs functions, the one definition of each format).
//
// Layout: DIR/run-NNNNNN/ per start of hins-fw, in it segments seg-NNNN/ of segment_s each,
// each a complete set of CSV files with headers (sensors.csv, gnss.csv, alt.csv,
// nav_corrected.csv, nav_autonomous.csv, nav_selected.csv). The segment being written is
// seg-NNNN.open/. join_run() concatenates a run's segments into one replayable set.
//
// Real-time side: push() copies the cycle into a lock-free SPSC ring (no lock, no allocation,
// no system call); a full ring drops the cycle and counts it. A writer thread at normal
// priority formats and appends, and once per second of flight (100 cycles) writes, fdatasyncs
// every file and then a commit record (two alternating CRC-checked slots in seg-NNNN.open/commit)
// holding each file's length. A power cut loses at most the second since the last commit:
// at the next start recover() truncates every file of an open segment to its committed length
// (what lies beyond may be torn or garbage on any filesystem) and renames it sealed.
//
// Bounded disk: segments close at segment_s or at a quarter of max_total_bytes, whichever is
// first; after each, the oldest sealed segments (oldest runs first) are deleted until the
// recordings fit in max_total_bytes.
#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "hins/app/nav_output.hpp"
#include "hins/platform/spsc_ring.hpp"
#include "hins/sensing/aiding_samples.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::platform {

struct RecorderConfig {
  std::filesystem::path dir;
  std::uint32_t cycles_per_commit = 100;   // 1 s at 100 Hz
  std::uint32_t segment_cycles = 60000;    // 600 s
  std::uint64_t max_total_bytes = 2048ull << 20;
  bool chip_axes = true;                   // b1..b18 in sensors.csv
};

struct RecordEntry {
  bool has_sample = false;
  sensing::CycleSample sample;
  std::uint8_t fix_count = 0;
  std::array<sensing::GnssFix, 4> fixes{};
  std::uint8_t alt_count = 0;
  std::array<sensing::AltSample, 4> alts{};
  app::NavOutput nav;
};

struct RecorderStats {
  std::uint64_t pushed = 0;
  std::uint64_t dropped = 0;        // the ring was full
  std::uint64_t written = 0;        // cycles the writer took
  std::uint64_t commits = 0;
  std::uint64_t segments = 0;
  std::uint64_t deleted_segments = 0;
  std::uint64_t write_errors = 0;
};

// The files of a segment, in commit order.
inline constexpr std::array<const char*, 6> kRecordedFiles = {
    "sensors.csv", "gnss.csv", "alt.csv", "nav_corrected.csv", "nav_autonomous.csv", "nav_selected.csv"};

struct RecoveryReport {
  int segments = 0;               // open segments found and sealed
  std::uint64_t bytes_cut = 0;    // bytes beyond the commits, dropped
  std::vector<std::string> notes;
};

class FlightRecorder {
 public:
  static constexpr std::size_t kRingSlots = 256;  // 2.56 s of cycles

  explicit FlightRecorder(const RecorderConfig& cfg);
  ~FlightRecorder();
  FlightRecorder(const FlightRecorder&) = delete;
  FlightRecorder& operator=(const FlightRecorder&) = delete;

  // Seals what a previous run left open (recover()), creates the run folder, starts the
  // writer thread. false with error() set when the folder cannot be made.
  bool start();
  // Real-time thread: the slot to fill for this cycle (nullptr: ring full, counted), then commit().
  RecordEntry* claim();
  void commit();
  // Stops the writer after everything pushed is written, committed and the segment sealed.
  void stop();
  // For tests: the writer thread ends without its final commit and seal, as at a power cut.
  void abandon();

  const std::filesystem::path& run_dir() const { return run_dir_; }
  RecorderStats stats() const;
  const std::string& error() const { return error_; }

  static RecoveryReport recover(const std::filesystem::path& dir);
  // Concatenates run_dir's sealed segments into out_dir (each file's header once). Throws
  // std::runtime_error naming what is wrong.
  static void join_run(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir);
  // Bytes of every sealed segment under dir.
  static std::uint64_t recorded_bytes(const std::filesystem::path& dir);

 private:
  void writer_loop();
  void take(const RecordEntry& e);
  bool open_segment();
  void commit_segment();
  void seal_segment();
  void enforce_budget();

  RecorderConfig cfg_;
  std::filesystem::path run_dir_;
  SpscRing<RecordEntry, kRingSlots> ring_;
  std::thread writer_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> abandon_{false};
  std::atomic<std::uint64_t> pushed_{0}, dropped_{0}, written_{0}, commits_{0}, segments_{0}, deleted_{0}, errors_{0};
  std::string error_;

  // Writer-thread state.
  std::array<int, kRecordedFiles.size()> fds_{};
  std::array<std::string, kRecordedFiles.size()> buf_{};
  std::array<std::uint64_t, kRecordedFiles.size()> len_{};
  int commit_fd_ = -1;
  std::uint64_t commit_seq_ = 0;
  std::uint32_t segment_index_ = 0;
  std::uint64_t segment_cycles_ = 0;
  std::uint64_t segment_bytes_ = 0;
  std::uint32_t since_commit_ = 0;
  std::filesystem::path segment_dir_;
  std::string line_;
};

}  // namespace hins::platform
