#include "hins/sim/run_logs.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

#include "hins/sim/lockstep_runner.hpp"
#include "hins/sim/number_text.hpp"
#include "hins/sim/output_error.hpp"

namespace hins::sim {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double seconds(std::int64_t t_us) { return static_cast<double>(t_us) * 1e-6; }

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void write_nav(CsvWriter& w, const app::ChannelOutput& c, std::int64_t t_us, modes::FlightMode flight_mode) {
  std::array<double, 10> v{};
  std::array<std::string_view, 2> texts{};
  if (nav_log_row(c, t_us, flight_mode, v, texts)) w.row_with_texts(v, texts);
}

void write_error(CsvWriter& w, const app::ChannelOutput& c, std::int64_t t_us, const NavRow& truth) {
  if (!app::is_navigating(c.mode)) return;  // errors only while the channel navigates
  const NavRow r = nav_row(c, t_us);
  const Eigen::Vector3d dp = ned_position_error_m(r, truth);
  const Eigen::Vector3d dv = r.v_ned_mps - truth.v_ned_mps;
  const std::array<double, 10> v{r.t_s, dp.x(), dp.y(), dp.z(), dv.x(), dv.y(), dv.z(),
                                 wrap_deg(r.roll_deg - truth.roll_deg), wrap_deg(r.pitch_deg - truth.pitch_deg),
                                 wrap_deg(r.yaw_deg - truth.yaw_deg)};
  w.row(v);
}

}  // namespace

const std::vector<std::string>& error_columns() {
  static const std::vector<std::string> c{"t", "dn_m", "de_m", "dd_m", "dvn_mps", "dve_mps", "dvd_mps",
                                          "droll_deg", "dpitch_deg", "dyaw_deg"};
  return c;
}

const std::vector<std::string>& fusion_columns() {
  static const std::vector<std::string> c{"t", "t_rx", "nis_pos", "nis_vel", "innov_n_m", "innov_e_m", "innov_d_m",
                                          "innov_vn_mps", "innov_ve_mps", "innov_vd_mps", "nees_pos", "nees_vel",
                                          "nees_att", "pos_std_n_m", "pos_std_e_m", "pos_std_d_m", "vel_std_n_mps",
                                          "vel_std_e_mps", "vel_std_d_mps", "att_std_n_deg", "att_std_e_deg",
                                          "att_std_d_deg", "rx_err_n_m", "rx_err_e_m", "rx_err_d_m", "rx_err_std_n_m",
                                          "rx_err_std_e_m", "rx_err_std_d_m", "pos_status", "vel_status"};
  return c;
}

std::vector<std::string> sensors_log_columns(bool chip_axes) {
  return with(chip_axes ? with(columns::sensors(), columns::sensors_chip_axes()) : columns::sensors(),
              columns::sensors_health());
}

std::vector<std::string> gnss_log_columns() { return with(columns::gnss(), columns::gnss_optional()); }

std::size_t sensors_log_row(const sensing::CycleSample& s, bool chip_axes, std::array<double, kSensorsLogMaxValues>& v) {
  std::size_t n = 0;
  v[n++] = seconds(s.t_us);
  for (int i = 0; i < 3; ++i) v[n++] = s.gyro_radps[i];
  for (int i = 0; i < 3; ++i) v[n++] = s.acc_mps2[i];
  for (double a : s.a_mps2) v[n++] = a;
  if (chip_axes)
    for (double b : s.b_mps2) v[n++] = b;
  v[n++] = s.health;  // a uint32 is exact in a double, and so is its text
  v[n++] = s.saturated;
  return n;
}

std::array<double, 12> gnss_log_row(const sensing::GnssFix& f) {
  return {seconds(f.t_us), f.lat_rad * kRadToDeg, f.lon_rad * kRadToDeg, f.h_m, f.v_ned_mps.x(), f.v_ned_mps.y(),
          f.v_ned_mps.z(), f.pos_std_m, f.vel_std_mps, seconds(f.t_rx_us), f.lat_rad, f.lon_rad};
}

std::array<double, 3> alt_log_row(const sensing::AltSample& a) { return {seconds(a.t_us), a.h_m, a.std_m}; }

bool nav_log_row(const app::ChannelOutput& c, std::int64_t t_us, modes::FlightMode flight_mode,
                 std::array<double, 10>& values, std::array<std::string_view, 2>& texts) {
  if (c.mode == app::ChannelMode::off) return false;
  const NavRow r = nav_row(c, t_us);
  values = {r.t_s, r.lat_deg, r.lon_deg, r.h_m, r.v_ned_mps.x(), r.v_ned_mps.y(),
            r.v_ned_mps.z(), r.roll_deg, r.pitch_deg, r.yaw_deg};
  texts = {app::to_string(c.mode), modes::to_string(flight_mode)};
  return true;
}

NavRow nav_row(const app::ChannelOutput& c, std::int64_t t_us) {
  NavRow r;
  r.t_s = seconds(t_us);
  r.lat_deg = c.state.lat_rad * kRadToDeg;
  r.lon_deg = c.state.lon_rad * kRadToDeg;
  r.h_m = c.state.h_m;
  r.v_ned_mps = c.state.v_ned_mps;
  r.roll_deg = c.euler_rad.x() * kRadToDeg;
  r.pitch_deg = c.euler_rad.y() * kRadToDeg;
  r.yaw_deg = c.euler_rad.z() * kRadToDeg;
  return r;
}

namespace {
// name.csv, or name.csv.gz with --gzip.
std::filesystem::path log_file(const std::filesystem::path& dir, const char* name, bool gzip) {
  return dir / (std::string(name) + (gzip ? ".csv.gz" : ".csv"));
}
}  // namespace

RunLogs::RunLogs(const std::filesystem::path& dir, bool record_inputs, bool chip_axes, bool gzip)
    : corrected_(log_file(dir, "nav_corrected", gzip), columns::nav()),
      autonomous_(log_file(dir, "nav_autonomous", gzip), columns::nav()),
      selected_(log_file(dir, "nav_selected", gzip), columns::nav()),
      corrected_err_(dir / "errors_corrected.csv", error_columns()),
      autonomous_err_(dir / "errors_autonomous.csv", error_columns()),
      fusion_(log_file(dir, "fusion", gzip), fusion_columns()),
      candump_(dir / "telemetry.candump"),
      roll_file_(dir / "roll_corrections.csv"),
      roll_(roll_file_, std::ios::binary | std::ios::trunc),
      chip_axes_(chip_axes) {
  if (!roll_) throw OutputError(roll_file_.string() + ": cannot open for writing");
  roll_ << "t_extremum,t_applied,channel,kind,roll_before_deg,roll_after_deg,innovation_deg,accepted,reason,std_deg,"
           "amplitude_mps2\n";
  if (!record_inputs) return;
  sensors_.emplace(log_file(dir, "sensors", gzip), sensors_log_columns(chip_axes));
  gnss_.emplace(log_file(dir, "gnss", gzip), gnss_log_columns());
  alt_.emplace(log_file(dir, "alt", gzip), columns::alt());
  truth_.emplace(log_file(dir, "truth", gzip), columns::truth());
}

void RunLogs::sample(const sensing::CycleSample& s) {
  if (!sensors_) return;
  std::array<double, kSensorsLogMaxValues> v{};
  const std::size_t n = sensors_log_row(s, chip_axes_, v);
  sensors_->row(std::span<const double>(v.data(), n));
}

void RunLogs::gnss(const sensing::GnssFix& f) {
  if (!gnss_) return;
  gnss_->row(gnss_log_row(f));
}

void RunLogs::alt(const sensing::AltSample& a) {
  if (!alt_) return;
  alt_->row(alt_log_row(a));
}

void RunLogs::truth(const NavRow& r) {
  if (!truth_) return;
  const std::array<double, 10> v{r.t_s, r.lat_deg, r.lon_deg, r.h_m, r.v_ned_mps.x(), r.v_ned_mps.y(),
                                 r.v_ned_mps.z(), r.roll_deg, r.pitch_deg, r.yaw_deg};
  truth_->row(v);
}

void RunLogs::nav(const app::NavOutput& out) {
  write_nav(corrected_, out.corrected, out.t_us, out.flight_mode);
  write_nav(autonomous_, out.autonomous, out.t_us, out.flight_mode);
  write_nav(selected_, out.selected, out.t_us, out.flight_mode);
}

void RunLogs::errors(const app::NavOutput& out, const NavRow& truth) {
  write_error(corrected_err_, out.corrected, out.t_us, truth);
  write_error(autonomous_err_, out.autonomous, out.t_us, truth);
}

void RunLogs::fusion_fix(const sensing::GnssFix& f, const fusion::UpdateResult& r, const NeesEpoch& nees,
                         const fusion::GnssInsFilter& filter) {
  const Eigen::Vector3d& p = r.position.innovation;
  const Eigen::Vector3d& v = r.velocity.innovation;
  const fusion::StateVector sd = filter.covariance().diagonal().cwiseSqrt();
  const Eigen::Vector3d eps = filter.error_state().segment<3>(fusion::kGnssPosError);
  const std::array<double, 28> values{seconds(f.t_us), seconds(f.t_rx_us), r.position.nis, r.velocity.nis, p.x(), p.y(),
                                      p.z(), v.x(), v.y(), v.z(), nees.position, nees.velocity, nees.attitude,
                                      sd(fusion::kPos), sd(fusion::kPos + 1), sd(fusion::kPos + 2), sd(fusion::kVel),
                                      sd(fusion::kVel + 1), sd(fusion::kVel + 2), sd(fusion::kAtt) * kRadToDeg,
                                      sd(fusion::kAtt + 1) * kRadToDeg, sd(fusion::kAtt + 2) * kRadToDeg, eps.x(), eps.y(),
                                      eps.z(), sd(fusion::kGnssPosError), sd(fusion::kGnssPosError + 1),
                                      sd(fusion::kGnssPosError + 2)};
  const std::array<std::string_view, 2> texts{fusion::to_string(r.position.status), fusion::to_string(r.velocity.status)};
  fusion_.row_with_texts(values, texts);
}

void RunLogs::roll_corrections(const roll::RollCorrectionResult& r) {
  for (int i = 0; i < r.record_count; ++i) {
    const roll::RollCorrectionRecord& c = r.records[static_cast<std::size_t>(i)];
    std::string& l = roll_line_;
    l.clear();
    append_number(l, seconds(c.t_extremum_us));
    l += ',';
    append_number(l, seconds(c.t_applied_us));
    l += std::string(",") + roll::to_string(c.channel) + "," + roll::to_string(c.kind) + ",";
    append_number(l, c.roll_before_rad * kRadToDeg);
    l += ',';
    append_number(l, c.roll_after_rad * kRadToDeg);
    l += ',';
    append_number(l, c.innovation_rad * kRadToDeg);
    l += c.accepted ? ",1," : ",0,";
    l += roll::to_string(c.reason);
    l += ',';
    append_number(l, c.std_rad * kRadToDeg);
    l += ',';
    append_number(l, c.amplitude_mps2);
    l += '\n';
    roll_ << l;
  }
}

void RunLogs::close() {
  for (auto* w : {&sensors_, &gnss_, &alt_, &truth_})
    if (*w) (*w)->close();
  corrected_.close();
  autonomous_.close();
  selected_.close();
  corrected_err_.close();
  autonomous_err_.close();
  fusion_.close();
  candump_.close();
  if (roll_.is_open()) {
    roll_.close();
    if (roll_.fail()) throw OutputError(roll_file_.string() + ": could not be written completely");
  }
}

}  // namespace hins::sim
