#include "hins/sim/recorded_flight.hpp"

#include <cmath>
#include <string>

#include "hins/sim/input_error.hpp"

namespace hins::sim {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::int64_t to_us(double t_s) { return std::llround(t_s * 1e6); }

std::string where(const std::filesystem::path& file, const CsvTable& t, std::size_t row) {
  return file.string() + ":" + std::to_string(t.line_numbers.at(row));
}

// The sensors rows must sit on the cycle grid: each is the average over (t − cycle, t].
std::int64_t on_grid(const std::filesystem::path& file, const CsvTable& t, std::size_t row, std::int64_t cycle_us) {
  const double t_s = t.rows[row][0];
  const std::int64_t us = to_us(t_s);
  const std::int64_t k = (us + cycle_us / 2) / cycle_us;
  if (std::llabs(us - k * cycle_us) > 1 || k < 1)
    throw InputError(where(file, t, row) + ": column 't': " + std::to_string(t_s) +
                     " is not on the firmware's cycle grid (a positive multiple of " +
                     std::to_string(cycle_us / 1000) + " ms)");
  return k * cycle_us;
}

// First cycle end at or after t_us: when a measurement stamped t_us can have reached the firmware.
std::int64_t cycle_at_or_after(std::int64_t t_us, std::int64_t cycle_us) {
  const std::int64_t k = (t_us + cycle_us - 1) / cycle_us;
  return std::max<std::int64_t>(k, 1) * cycle_us;
}

}  // namespace

RecordedFlight::RecordedFlight(const RecordingFiles& f, std::int64_t cycle_us) : cycle_us_(cycle_us) {
  sensors_.table = read_csv(f.sensors, columns::sensors(), columns::sensors_optional());
  std::size_t chip_cols = 0;
  for (const std::string& b : columns::sensors_chip_axes()) {
    const std::optional<std::size_t> col = sensors_.table.find(b);
    if (col) b_cols_[chip_cols++] = *col;
  }
  if (chip_cols != 0 && chip_cols != columns::sensors_chip_axes().size())
    throw InputError(f.sensors.string() + ": columns b1..b18 must be given all or not at all");
  chip_axes_ = chip_cols != 0;
  health_col_ = sensors_.table.find("health");
  saturated_col_ = sensors_.table.find("saturated");
  for (std::size_t i = 0; i < sensors_.table.rows.size(); ++i) {
    sensors_.t_us.push_back(on_grid(f.sensors, sensors_.table, i, cycle_us));
    for (const auto& col : {health_col_, saturated_col_}) {
      const double w = col ? sensors_.table.rows[i][*col] : 0.0;
      if (!(w >= 0 && w <= 4294967295.0 && w == std::floor(w)))
        throw sensors_.table.error(i, sensors_.table.columns[*col], "must be an integer 0..4294967295 (a bit word)");
    }
  }

  if (f.gnss) {
    Timed g;
    g.table = read_csv(*f.gnss, columns::gnss(), columns::gnss_optional());
    const std::optional<std::size_t> rx_col = g.table.find("t_rx");
    gnss_lat_rad_col_ = g.table.find("lat_rad");
    gnss_lon_rad_col_ = g.table.find("lon_rad");
    if (gnss_lat_rad_col_.has_value() != gnss_lon_rad_col_.has_value())
      throw InputError(f.gnss->string() + ": columns lat_rad and lon_rad must be given both or neither");
    for (std::size_t i = 0; i < g.table.rows.size(); ++i) {
      const auto& row = g.table.rows[i];
      const std::int64_t valid = to_us(row[0]);
      const std::int64_t rx = rx_col ? to_us(row[*rx_col]) : valid;
      if (rx < valid)
        throw InputError(where(*f.gnss, g.table, i) + ": column 't_rx': " + std::to_string(row[*rx_col]) +
                         " is before the fix's time of validity t = " + std::to_string(row[0]));
      gnss_valid_us_.push_back(valid);
      g.t_us.push_back(cycle_at_or_after(rx, cycle_us));
      if (i > 0 && g.t_us[i] < g.t_us[i - 1])
        throw InputError(where(*f.gnss, g.table, i) + ": column 't_rx': fixes must reach the firmware in order");
    }
    gnss_ = std::move(g);
  }
  if (f.alt) {
    Timed a;
    a.table = read_csv(*f.alt, columns::alt());
    for (std::size_t i = 0; i < a.table.rows.size(); ++i) a.t_us.push_back(cycle_at_or_after(to_us(a.table.rows[i][0]), cycle_us));
    alt_ = std::move(a);
  }
  if (f.truth) {
    Timed t;
    t.table = read_csv(*f.truth, columns::truth());
    for (std::size_t i = 0; i < t.table.rows.size(); ++i) t.t_us.push_back(to_us(t.table.rows[i][0]));
    truth_ = std::move(t);
  }
}

bool RecordedFlight::next(std::int64_t t_us, CycleInputs& in) {
  if (sensors_.next >= sensors_.table.rows.size()) return false;
  in.t_us = t_us;
  if (sensors_.t_us[sensors_.next] == t_us) {
    const auto& r = sensors_.table.rows[sensors_.next++];
    sensing::CycleSample& s = in.sample;
    s = sensing::CycleSample{};
    s.t_us = t_us;
    s.dt_us = cycle_us_;
    s.gyro_radps = {r[1], r[2], r[3]};
    s.acc_mps2 = {r[4], r[5], r[6]};
    for (int i = 0; i < sensing::kRedundantChannels; ++i) s.a_mps2[static_cast<std::size_t>(i)] = r[7 + static_cast<std::size_t>(i)];
    s.has_chip_axes = chip_axes_;
    if (chip_axes_)
      for (std::size_t i = 0; i < b_cols_.size(); ++i) s.b_mps2[i] = r[b_cols_[i]];
    // Files without the words (older recordings) replay as healthy, unsaturated samples.
    if (health_col_) s.health = static_cast<std::uint32_t>(r[*health_col_]);
    if (saturated_col_) s.saturated = static_cast<std::uint32_t>(r[*saturated_col_]);
    in.has_sample = true;
  }
  if (gnss_) {
    while (gnss_->next < gnss_->t_us.size() && gnss_->t_us[gnss_->next] <= t_us) {
      const std::size_t i = gnss_->next++;
      const auto& r = gnss_->table.rows[i];
      sensing::GnssFix fx;
      fx.t_us = gnss_valid_us_[i];
      fx.t_rx_us = gnss_->t_us[i];
      fx.lat_rad = gnss_lat_rad_col_ ? r[*gnss_lat_rad_col_] : r[1] * kDegToRad;
      fx.lon_rad = gnss_lon_rad_col_ ? r[*gnss_lon_rad_col_] : r[2] * kDegToRad;
      fx.h_m = r[3];
      fx.v_ned_mps = {r[4], r[5], r[6]};
      fx.pos_std_m = r[7];
      fx.vel_std_mps = r[8];
      in.fixes.push_back(fx);
    }
  }
  if (alt_) {
    while (alt_->next < alt_->t_us.size() && alt_->t_us[alt_->next] <= t_us) {
      const auto& r = alt_->table.rows[alt_->next++];
      in.alts.push_back({to_us(r[0]), r[1], r[2]});
    }
  }
  if (truth_) {
    while (truth_->next < truth_->t_us.size() && truth_->t_us[truth_->next] <= t_us) {
      const std::size_t i = truth_->next++;
      const auto& r = truth_->table.rows[i];
      NavRow row{r[0], r[1], r[2], r[3], {r[4], r[5], r[6]}, r[7], r[8], r[9]};
      if (last_truth_)
        distance_m_ += geodetic_distance_m(last_truth_->lat_deg, last_truth_->lon_deg, last_truth_->h_m, row.lat_deg,
                                           row.lon_deg, row.h_m);
      last_truth_ = row;
      if (truth_->t_us[i] == t_us) in.truth = row;
    }
  }
  return true;
}

}  // namespace hins::sim
