#pragma once
// The CSV logs of a run (docs/file-formats.md). `run` records every input the firmware saw
// (sensors, gnss, alt) beside the truth and the nav outputs; `replay` writes the nav outputs
// only. Numbers are written with round-trip precision so that replaying a run's own logs
// reproduces its nav files byte for byte.
#include <filesystem>
#include <fstream>
#include <optional>

#include "hins/app/nav_output.hpp"
#include "hins/fusion/gnss_ins_filter.hpp"
#include "hins/hal/can.hpp"
#include "hins/roll/roll_corrector.hpp"
#include "hins/sim/candump.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/fusion_consistency.hpp"
#include "hins/sim/nav_error_stats.hpp"
#include "hins/sensing/aiding_samples.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::sim {

// Columns of errors_<channel>.csv: t, position error N/E/D (m), velocity error N/E/D (m/s),
// roll/pitch/yaw error (deg), each nav − truth at the same t.
const std::vector<std::string>& error_columns();

// Columns of fusion.csv (docs/file-formats.md).
const std::vector<std::string>& fusion_columns();

// The rows of the input and nav logs as values: RunLogs writes them, and so does the board's
// flight recorder (platform/linux), so a board's recording is what `replay` reads.
inline constexpr std::size_t kSensorsLogMaxValues = 7 + sensing::kRedundantChannels + sensing::kChipAxes + 2;
// sensors.csv's header: columns::sensors(), b1..b18 when chip_axes, then health and saturated.
std::vector<std::string> sensors_log_columns(bool chip_axes);
// gnss.csv's header: columns::gnss() and columns::gnss_optional() (t_rx and the exact radians).
std::vector<std::string> gnss_log_columns();
// Fills v with one sensors.csv row; returns the number of values.
std::size_t sensors_log_row(const sensing::CycleSample& s, bool chip_axes, std::array<double, kSensorsLogMaxValues>& v);
std::array<double, 12> gnss_log_row(const sensing::GnssFix& f);
std::array<double, 3> alt_log_row(const sensing::AltSample& a);
// One nav_<channel>.csv row (values, then the texts mode and flight_mode); false when the channel
// is off (no row).
bool nav_log_row(const app::ChannelOutput& c, std::int64_t t_us, modes::FlightMode flight_mode,
                 std::array<double, 10>& values, std::array<std::string_view, 2>& texts);

class RunLogs {
 public:
  // record_inputs: also write sensors.csv, gnss.csv, alt.csv, truth.csv. gzip: write those and
  // nav_*.csv, fusion.csv as *.csv.gz (errors_*.csv, which the plots read, roll_corrections.csv
  // and telemetry.candump stay plain).
  RunLogs(const std::filesystem::path& dir, bool record_inputs, bool chip_axes, bool gzip = false);
  void sample(const sensing::CycleSample& s);
  void gnss(const sensing::GnssFix& f);
  void alt(const sensing::AltSample& a);
  void truth(const NavRow& row);
  void nav(const app::NavOutput& out);
  // errors_<channel>.csv: nav − truth for the channels that navigate (the plots read these).
  void errors(const app::NavOutput& out, const NavRow& truth);
  // fusion.csv: one row per fix the corrected channel's filter processed; nees: the epoch's
  // NEES against the truth after the update (NaN without truth, or for a fix not used).
  // The filter's standard deviations and receiver-error estimate after the cycle's updates.
  void fusion_fix(const sensing::GnssFix& f, const fusion::UpdateResult& r, const NeesEpoch& nees,
                  const fusion::GnssInsFilter& filter);
  // telemetry.candump: the CAN frames the firmware sent, for can-utils' canplayer and hins-tlm.
  void can_frame(const hal::CanFrame& f) { candump_.write(f); }
  // roll_corrections.csv: one row per extremum the autonomous channel's roll block judged.
  void roll_corrections(const roll::RollCorrectionResult& r);
  void close();

 private:
  std::optional<CsvWriter> sensors_, gnss_, alt_, truth_;
  CsvWriter corrected_, autonomous_, selected_;
  CsvWriter corrected_err_, autonomous_err_;
  CsvWriter fusion_;
  CandumpWriter candump_;
  // Three text columns (channel, kind, reason): more than CsvWriter's one, so written here.
  std::filesystem::path roll_file_;
  std::ofstream roll_;
  std::string roll_line_;
  bool chip_axes_;
};

}  // namespace hins::sim
