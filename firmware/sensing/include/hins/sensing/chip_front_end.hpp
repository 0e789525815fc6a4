#pragma once
// One chip's timing front end: FIFO samples in (oldest first, counted from the last FIFO
// restart), watermark edges in, interval averages out. Every chip on the board goes through the
// same chain, so every channel of a CycleSample is an average over the same (t − dt, t]:
//   edge times ──► WatermarkEdgeIndex ──► SampleTimeline (period, phase)
//   sample k: data-ready time t(k) from the timeline; centre c(k) = t(k) − D·T, D = the chip's
//   digital-filter group delay in samples (it scales with the chip's own clock, so it is
//   applied in measured periods T, not nominal µs); sample k stands for its own interval
//   (c − T/2, c + T/2]; intervals split at the window boundaries are integrated exactly with
//   the sample's local slope (from its neighbours), whole ones contribute value × T.
#include <array>
#include <cstdint>

#include "hins/sensing/sample_timeline.hpp"
#include "hins/sensing/watermark_edge_index.hpp"

namespace hins::sensing {

struct ChipTiming {
  double nominal_period_us = 1000.0;  // from the configured output data rate
  double group_delay_samples = 0.0;   // digital filter, per ODR setting, from the datasheet
  int watermark = 5;                  // FIFO samples that raise the watermark edge
};

struct WindowQuality {
  double extrapolated_us = 0;  // part of the window no delivered sample covers
  std::uint8_t saturated_axes = 0;  // bit k: a sample contributing to the window had axis k at full scale
};

class ChipFrontEnd {
 public:
  static constexpr int kMaxAxes = 6;    // the IMU: gyro x,y,z then accel x,y,z
  static constexpr int kCapacity = 64;  // ≥ two cycles of 1 kHz samples plus filter delay
  // Identical samples in a row (all axes, bit for bit) this long mean the output is stuck: a
  // live 20-bit or 16-bit channel always moves by its noise within a few samples.
  static constexpr int kStuckRun = 50;

  ChipFrontEnd(int axes, const ChipTiming& timing);

  // The FIFO was emptied at t_us (start, overflow recovery, chip re-initialised).
  void restart(std::int64_t t_us);
  // One FIFO drain: begin_read at the time the FIFO level was read, then the samples oldest
  // first, then end_read.
  void begin_read(std::int64_t t_us);
  void push(const double* values, std::uint8_t saturated_axes);  // bit k: axis k at full scale
  void end_read();
  // A rising watermark edge. Call after the cycle's drain; then finish_cycle.
  void edge(std::int64_t t_us);
  // Accounts the cycle: an edge the drains prove must have come but did not is a missing edge.
  void finish_cycle();

  // Average of every axis over (from_us, to_us]. False when the sample clock is not locked or
  // no sample was ever delivered.
  bool average(std::int64_t from_us, std::int64_t to_us, double* out, WindowQuality& q) const;

  const SampleTimeline& timeline() const { return timeline_; }
  bool stuck() const { return stuck_run_ >= kStuckRun; }
  std::uint32_t missing_edges() const { return missing_edges_; }
  std::uint32_t timeline_restarts() const { return timeline_restarts_; }

 private:
  struct Sample {
    std::int64_t index;
    std::array<double, kMaxAxes> value;
    std::uint8_t saturated_axes;
  };
  const Sample& at(int i) const { return ring_[(first_ + i) % kCapacity]; }
  double slope(int i, int axis, double period_us) const;

  int axes_;
  ChipTiming timing_;
  SampleTimeline timeline_;
  WatermarkEdgeIndex edges_;
  std::array<Sample, kCapacity> ring_{};
  int first_ = 0;
  int size_ = 0;
  std::int64_t total_read_ = 0;
  std::int64_t read_started_us_ = 0;
  static constexpr int kRecentMarks = 4;
  std::array<std::int64_t, kRecentMarks> recent_marks_{-1, -1, -1, -1};  // newest first
  std::int64_t last_settled_checked_ = -1;
  int stuck_run_ = 0;
  std::uint32_t missing_edges_ = 0;
  std::uint32_t timeline_restarts_ = 0;
};

}  // namespace hins::sensing
