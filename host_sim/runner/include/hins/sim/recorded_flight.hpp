#pragma once
// Replay: the inputs of a recorded flight (sensors.csv, and optionally gnss.csv, alt.csv,
// truth.csv) fed to the firmware cycle by cycle, exactly as `run` injected them.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>

#include "hins/sim/csv.hpp"
#include "hins/sim/lockstep_runner.hpp"

namespace hins::sim {

struct RecordingFiles {
  std::filesystem::path sensors;
  std::optional<std::filesystem::path> gnss, alt, truth;
};

class RecordedFlight final : public CycleInputProvider {
 public:
  // Reads and checks every file up front: a malformed file stops before anything is written.
  RecordedFlight(const RecordingFiles& files, std::int64_t cycle_us);
  bool next(std::int64_t t_us, CycleInputs& in) override;
  double distance_m() const override { return distance_m_; }
  bool has_chip_axes() const { return chip_axes_; }

 private:
  struct Timed {
    CsvTable table;
    std::vector<std::int64_t> t_us;  // per row: when it reaches the firmware (sensors: interval end)
    std::size_t next = 0;
  };
  std::int64_t cycle_us_;
  Timed sensors_;
  std::optional<Timed> gnss_, alt_, truth_;
  std::vector<std::int64_t> gnss_valid_us_;
  std::optional<std::size_t> gnss_lat_rad_col_, gnss_lon_rad_col_;  // exact radians, when recorded
  bool chip_axes_ = false;
  std::array<std::size_t, sensing::kChipAxes> b_cols_{};       // b1..b18's columns, when recorded
  std::optional<std::size_t> health_col_, saturated_col_;  // CycleSample's words, when recorded
  std::optional<NavRow> last_truth_;
  double distance_m_ = 0;
};

}  // namespace hins::sim
