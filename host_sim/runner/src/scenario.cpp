#include "hins/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "hins/app/firmware_app.hpp"
#include "hins/sim/calibration_file.hpp"
#include "hins/roll/roll_correction_config.hpp"
#include "hins/sim/config_document.hpp"
#include "hins/sim/data_dir.hpp"
#include "hins/sim/scenario_catalog.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG0 = 9.80665;
constexpr double kMicroG = 1e-6 * kG0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kBig = 1e9;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::filesystem::path scenario_dir() { return data_dir("HINS_SCENARIO_DIR", "scenarios", HINS_SCENARIO_DIR); }

Eigen::Vector3d scaled(const Eigen::Vector3d& v, double unit) { return v / unit; }

TrajectorySpec parse_trajectory(ConfigTable root, const std::filesystem::path& file) {
  TrajectorySpec t;
  ConfigTable st = root.table("start");
  TrajectoryStart& s = t.start;
  s.lat_deg = st.require_number("lat_deg", {-90, 90});
  s.lon_deg = st.require_number("lon_deg", {-180, 180});
  s.h_m = st.require_number("h_m", {-1000, 100000});
  s.roll_deg = st.number("roll_deg", 0, {-180, 180});
  s.pitch_deg = st.number("pitch_deg", 0, {-90, 90});
  s.yaw_deg = st.number("yaw_deg", 0, {-360, 360});
  s.v_ned_mps = st.vec3("v_ned_mps", Eigen::Vector3d::Zero(), {-3000, 3000});
  s.euler_rate_dps = st.vec3("euler_rate_dps", Eigen::Vector3d::Zero(), {-10000, 10000});

  std::vector<ConfigTable> segs = root.tables("segment");
  if (segs.empty()) throw InputError(file.string() + ": no [[segment]]: a scenario needs at least one motion segment");
  double total = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    ConfigTable& g = segs[i];
    MotionSegment m;
    m.name = g.string("name", "segment " + std::to_string(i + 1));
    m.duration_s = g.require_number("duration_s", {0.01, 1e7});
    m.accel_body_mps2 = g.vec3("accel_body_mps2", Eigen::Vector3d::Zero(), {-2000, 2000});
    m.accel_ned_mps2 = g.vec3("accel_ned_mps2", Eigen::Vector3d::Zero(), {-2000, 2000});
    m.euler_accel_dps2 = g.vec3("euler_accel_dps2", Eigen::Vector3d::Zero(), {-1e5, 1e5});
    if (g.has("euler_rate_dps")) m.euler_rate_dps = g.vec3("euler_rate_dps", Eigen::Vector3d::Zero(), {-10000, 10000});
    m.hold_height = g.boolean("hold_height", false);
    total += m.duration_s;
    t.segments.push_back(m);
  }
  t.duration_s = root.table("scenario").number("duration_s", total, {0.01, total});
  return t;
}

void parse_triad(ConfigTable c, TriadErrors& e, double unit, const char* unit_name_bias, const char* range_key,
                 double range_unit) {
  // unit_name_bias is the suffix of the bias keys (dph for gyros, ug for accelerometers).
  const std::string b = unit_name_bias;
  e.bias = c.vec3("bias_" + b, scaled(e.bias, unit), {-kBig, kBig}) * unit;
  e.bias_std = c.vec3("bias_std_" + b, scaled(e.bias_std, unit), {0, kBig}) * unit;
  e.instability_std = c.number("instability_" + b, e.instability_std / unit, {0, kBig}) * unit;
  e.instability_tau_s = c.number("instability_tau_s", e.instability_tau_s, {1e-3, 1e7});
  e.scale_factor = c.vec3("scale_factor_ppm", e.scale_factor * 1e6, {-1e5, 1e5}) * 1e-6;
  const std::vector<double> m0{e.misalignment(0, 1), e.misalignment(0, 2), e.misalignment(1, 0),
                               e.misalignment(1, 2), e.misalignment(2, 0), e.misalignment(2, 1)};
  const std::vector<double> m = c.numbers("misalignment_rad", m0, {-0.1, 0.1}, 6, 6);
  e.misalignment << 0, m[0], m[1], m[2], 0, m[3], m[4], m[5], 0;
  e.range = c.number(range_key, e.range / range_unit, {1e-6, kBig}) * range_unit;
  e.bits = static_cast<int>(c.integer("bits", e.bits, 0, 32));
  e.odr_hz = c.number("odr_hz", e.odr_hz, {1, 100000});
}

SensorSuiteConfig parse_sensors(ConfigTable c, SensorSource& source) {
  SensorSuiteConfig s;
  const std::string src = c.string("source", "models", {"models", "exact", "devices"});
  source = src == "exact" ? SensorSource::exact : src == "devices" ? SensorSource::devices : SensorSource::models;
  s.exact = source == SensorSource::exact;

  ConfigTable g = c.table("gyro");
  parse_triad(g, s.gyro, kDegPerHour, "dph", "range_dps", kDeg);
  s.gyro.noise_density = g.number("noise_dps_rthz", s.gyro.noise_density / kDeg, {0, 100}) * kDeg;

  ConfigTable a = c.table("accel");
  parse_triad(a, s.accel, kMicroG, "ug", "range_g", kG0);
  s.accel.noise_density = a.number("noise_ug_rthz", s.accel.noise_density / kMicroG, {0, 1e6}) * kMicroG;
  s.accel.position_b_m = a.vec3("position_m", s.accel.position_b_m, {-10, 10});

  ConfigTable r = c.table("redundant");
  RedundantBlockConfig& rb = s.redundant;
  rb.nominal = seed_nominal_geometry(r.number("arm_m", 0.4, {0.01, 5}));
  rb.placement_error_rel = r.number("placement_error_pct", rb.placement_error_rel * 100, {0, 10}) / 100;
  rb.placement_error_m = r.number("placement_error_m", rb.placement_error_m, {0, 0.1});
  rb.axis_error_rad = r.number("axis_error_deg", rb.axis_error_rad / kDeg, {0, 10}) * kDeg;
  ChannelErrors& ch = rb.channel;
  ch.bias = r.number("bias_ug", ch.bias / kMicroG, {-kBig, kBig}) * kMicroG;
  ch.bias_std = r.number("bias_std_ug", ch.bias_std / kMicroG, {0, kBig}) * kMicroG;
  ch.instability_std = r.number("instability_ug", ch.instability_std / kMicroG, {0, kBig}) * kMicroG;
  ch.instability_tau_s = r.number("instability_tau_s", ch.instability_tau_s, {1e-3, 1e7});
  ch.scale_factor = r.number("scale_factor_ppm", ch.scale_factor * 1e6, {-1e5, 1e5}) * 1e-6;
  ch.noise_density = r.number("noise_ug_rthz", ch.noise_density / kMicroG, {0, 1e6}) * kMicroG;
  ch.range = r.number("range_g", ch.range / kG0, {0.1, 1000}) * kG0;
  // One full scale per channel a1..a9, 0 = range_g: a smaller-range part fitted in one place.
  const std::vector<double> per_channel = r.numbers("channel_range_g", std::vector<double>(sensing::kRedundantChannels, 0.0),
                                                    {0, 1000}, sensing::kRedundantChannels, sensing::kRedundantChannels);
  for (int i = 0; i < sensing::kRedundantChannels; ++i) rb.range_override_mps2[i] = per_channel[i] * kG0;
  ch.bits = static_cast<int>(r.integer("bits", ch.bits, 0, 32));
  ch.odr_hz = r.number("odr_hz", ch.odr_hz, {1, 100000});

  ConfigTable al = c.table("altimeter");
  AltimeterConfig& alt = s.alt;
  alt.rate_hz = al.number("rate_hz", alt.rate_hz, {0.1, 100});
  alt.noise_std_m = al.number("noise_std_m", alt.noise_std_m, {0, 1000});
  alt.bias_m = al.number("bias_m", alt.bias_m, {-10000, 10000});
  alt.bias_std_m = al.number("bias_std_m", alt.bias_std_m, {0, 10000});
  alt.lag_tau_s = al.number("lag_tau_s", alt.lag_tau_s, {0, 100});

  ConfigTable gn = c.table("gnss");
  GnssModelConfig& gm = s.gnss;
  gm.rate_hz = gn.number("rate_hz", gm.rate_hz, {0.1, 100});
  gm.latency_s = gn.number("latency_s", gm.latency_s, {0, 10});
  gm.lever_arm_b_m = gn.vec3("lever_arm_m", gm.lever_arm_b_m, {-10, 10});
  gm.pos_white_std_ned_m = gn.vec3("pos_white_std_m", gm.pos_white_std_ned_m, {0, 1e4});
  gm.pos_gm_std_ned_m = gn.vec3("pos_correlated_std_m", gm.pos_gm_std_ned_m, {0, 1e4});
  gm.pos_gm_tau_s = gn.number("pos_correlated_tau_s", gm.pos_gm_tau_s, {1e-3, 1e7});
  gm.vel_white_std_ned_mps = gn.vec3("vel_white_std_mps", gm.vel_white_std_ned_mps, {0, 1e3});
  gm.outlier_probability = gn.number("outlier_probability", gm.outlier_probability, {0, 1});
  gm.outlier_size_m = gn.number("outlier_size_m", gm.outlier_size_m, {0, 1e6});
  for (ConfigTable o : gn.tables("outage")) {
    GnssOutage out;
    out.t_begin_s = o.require_number("t_begin_s", {0, 1e7});
    out.t_end_s = o.require_number("t_end_s", {out.t_begin_s, 1e7});
    gm.outages.push_back(out);
  }
  return s;
}

app::FirmwareConfig parse_firmware(ConfigTable f, ConfigTable ab, const TrajectoryStart& start, double arm_m,
                                   AlignmentSurveySettings& survey) {
  app::FirmwareConfig fw;
  abins::AbinsConfig& c = fw.abins;
  c.enabled = ab.boolean("enabled", c.enabled);
  c.switch_dps = ab.number("switch_dps", c.switch_dps, {1, 10000});
  c.hysteresis_dps = ab.number("hysteresis_dps", c.hysteresis_dps, {0, c.switch_dps});
  c.min_dwell_s = ab.number("min_dwell_s", c.min_dwell_s, {0, 100});
  c.gyro_range_dps = ab.number("gyro_range_dps", c.gyro_range_dps, {1, 100000});
  // The firmware knows the block's nominal geometry: the seed layout at the board's arm length.
  c.geometry = abins::seed_geometry(arm_m);
  ConfigTable a = f.table("alignment");
  // The firmware's initial position and heading are configuration (a launcher knows where it
  // stands); by default the scenario's true start, overridable to study their errors; the
  // survey keys make each run's configuration the start plus errors drawn from the seed.
  fw.alignment.duration_s = a.number("duration_s", 10.0, {0.1, 600});
  fw.alignment.lat_rad = a.number("lat_deg", start.lat_deg, {-90, 90}) * kDeg;
  fw.alignment.lon_rad = a.number("lon_deg", start.lon_deg, {-180, 180}) * kDeg;
  fw.alignment.h_m = a.number("h_m", start.h_m, {-1000, 100000});
  fw.alignment.yaw_rad = a.number("yaw_deg", start.yaw_deg, {-360, 360}) * kDeg;
  survey.pos_std_m = a.number("survey_pos_std_m", survey.pos_std_m, {0, 1000});
  survey.yaw_std_deg = a.number("survey_yaw_std_deg", survey.yaw_std_deg, {0, 30});
  return fw;
}

// [fusion]: the corrected channel. The filter's receiver model defaults to the scenario's
// receiver (the firmware is configured with its receiver's specification, not with the truth).
void parse_fusion(ConfigTable f, const GnssModelConfig& rx, app::CorrectedChannelConfig& c) {
  fusion::FusionConfig& k = c.filter;
  c.enabled = f.boolean("enabled", c.enabled);
  k.lever_arm_b_m = f.vec3("lever_arm_m", rx.lever_arm_b_m, {-10, 10});
  k.pos_white_std_ned_m = f.vec3("pos_white_std_m", rx.pos_white_std_ned_m.cwiseMax(0.01), {0.001, 1e4});
  k.pos_correlated_std_ned_m = f.vec3("pos_correlated_std_m", rx.pos_gm_std_ned_m.cwiseMax(0.01), {0.001, 1e4});
  k.pos_correlated_tau_s = f.number("pos_correlated_tau_s", rx.pos_gm_tau_s, {1e-3, 1e7});
  k.vel_std_ned_mps = f.vec3("vel_std_mps", rx.vel_white_std_ned_mps.cwiseMax(0.001), {1e-4, 1e3});
  k.gate_chi2 = f.number("gate_chi2", k.gate_chi2, {1, 1e6});
  k.max_consecutive_rejections = static_cast<int>(f.integer("max_consecutive_rejections", k.max_consecutive_rejections, 0, 1000));
  k.init_pos_std_m = f.number("init_pos_std_m", k.init_pos_std_m, {1e-3, 1e6});
  k.init_vel_std_mps = f.number("init_vel_std_mps", k.init_vel_std_mps, {1e-4, 1e3});
  k.init_yaw_std_rad = f.number("init_yaw_std_deg", k.init_yaw_std_rad / kDeg, {1e-3, 180}) * kDeg;
  k.init_gyro_scale_x_std = f.number("init_gyro_scale_x_ppm", k.init_gyro_scale_x_std * 1e6, {1e-3, 1e5}) * 1e-6;
}

void parse_altitude_aiding(ConfigTable a, nav::AltitudeAidingConfig& c) {
  c.enabled = a.boolean("enabled", c.enabled);
  c.time_constant_s = a.number("time_constant_s", c.time_constant_s, {1, 1000});
  c.max_residual_m = a.number("max_residual_m", c.max_residual_m, {0.1, 1e5});
}

void parse_modes(ConfigTable m, modes::FlightModeConfig& c) {
  c.launch_accel_x_mps2 = m.number("launch_accel_x_mps2", c.launch_accel_x_mps2, {0.1, 10000});
  c.launch_persistence_s = m.number("launch_persistence_s", c.launch_persistence_s, {0, 10});
  c.gnss_lost_after_s = m.number("gnss_lost_after_s", c.gnss_lost_after_s, {0.1, 600});
}

// names: roll::to_string's spellings of the enumerators allowed.
template <class E>
E roll_enum(ConfigTable& c, const char* key, E def, std::initializer_list<std::string_view> names) {
  E out = def;
  if (!roll::from_string(c.string(key, roll::to_string(def), names), out))
    throw std::logic_error(std::string("roll_correction.") + key + ": a name roll::from_string does not know");
  return out;
}

// [roll_correction]: the autonomous channel's roll block (docs/roll-correction.md). Off unless
// configured; angles and rates in degrees here, radians in the firmware.
roll::RollCorrectionConfig parse_roll_correction(ConfigTable c) {
  roll::RollCorrectionConfig r = app::FirmwareConfig::roll_correction_off();
  r.method = roll_enum(c, "method", r.method, {"off", "seed", "refined"});
  r.source = roll_enum(c, "source", r.source, {"redundant_radial", "redundant_opposite", "redundant_pairs", "imu"});
  r.axes = roll_enum(c, "axes", r.axes, {"y", "z", "both"});
  r.min_spin_rate_radps = c.number("min_spin_rate_dps", r.min_spin_rate_radps / kDeg, {1, 1e5}) * kDeg;
  r.max_spin_rate_radps = c.number("max_spin_rate_dps", r.max_spin_rate_radps / kDeg, {1, 1e5}) * kDeg;
  r.min_modulation_mps2 = c.number("min_modulation_mps2", r.min_modulation_mps2, {0, 1000});
  r.hysteresis_mps2 = c.number("hysteresis_mps2", r.hysteresis_mps2, {1e-6, 1000});
  r.max_modulation_change = c.number("max_modulation_change", r.max_modulation_change, {1e-6, 100});
  r.saturation_mps2 = c.number("saturation_mps2", r.saturation_mps2, {1e-3, kInf});
  r.group_delay_s = c.number("group_delay_s", r.group_delay_s, {0, 0.01});
  r.min_expected_lift_mps2 = c.number("min_expected_lift_mps2", r.min_expected_lift_mps2, {0, 1000});
  r.max_lift_mismatch = c.number("max_lift_mismatch", r.max_lift_mismatch, {1e-6, 100});
  r.max_lift_variation = c.number("max_lift_variation", r.max_lift_variation, {1e-6, 100});
  r.model_mean_drift = c.boolean("model_mean_drift", r.model_mean_drift);
  r.max_half_window = static_cast<int>(c.integer("max_half_window", r.max_half_window, roll::kMinHalfWindow,
                                                 roll::kMaxHalfWindow));
  r.max_fit_residual_mps2 = c.number("max_fit_residual_mps2", r.max_fit_residual_mps2, {1e-6, 1000});
  r.max_extremum_offset_rad = c.number("max_extremum_offset_deg", r.max_extremum_offset_rad / kDeg, {1e-3, 180}) * kDeg;
  r.measurement_variance_inflation =
      c.number("measurement_variance_inflation", r.measurement_variance_inflation, {1, 1e6});
  r.min_measurement_std_rad = c.number("min_measurement_std_deg", r.min_measurement_std_rad / kDeg, {1e-9, 10}) * kDeg;
  ConfigTable f = c.table("fuser");
  roll::RollFuserConfig& u = r.fuser;
  u.initial_roll_std_rad = f.number("initial_roll_std_deg", u.initial_roll_std_rad / kDeg, {1e-6, 1000}) * kDeg;
  u.initial_scale_std = f.number("initial_scale_std", u.initial_scale_std, {1e-9, 1});
  u.roll_noise_rad_rtsec = f.number("roll_noise_deg_rtsec", u.roll_noise_rad_rtsec / kDeg, {0, 100}) * kDeg;
  u.scale_noise_per_rtsec = f.number("scale_noise_per_rtsec", u.scale_noise_per_rtsec, {0, 1});
  u.estimate_scale = f.boolean("estimate_scale", u.estimate_scale);
  u.scale_feedback = roll_enum(f, "scale_feedback", u.scale_feedback, {"attitude", "increment"});
  u.innovation_gate_sigma = f.number("innovation_gate_sigma", u.innovation_gate_sigma, {0.1, 1e6});
  u.reacquire_after = static_cast<int>(f.integer("reacquire_after", u.reacquire_after, 1, 1000000));
  return r;
}

TaskCostModel parse_cost_model(ConfigTable c) {
  // Simulated cost of one run of each task (docs/scheduler.md says where the defaults come from).
  TaskCostModel m;
  m.default_us = static_cast<std::uint32_t>(c.integer("default_us", 50, 0, 1000000));
  for (const char* task : app::FirmwareApp::kTaskNames) {
    const std::int64_t def = default_task_cost_us(task);
    m.cost_us[task] = static_cast<std::uint32_t>(c.integer(std::string(task) + "_us", def, 0, 1000000));
  }
  return m;
}

// Model validation throws std::invalid_argument naming the field; say which file it came from.
template <class F>
auto checked(const std::filesystem::path& file, const char* part, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string() + ": " + part + ": " + e.what());
  }
}

}  // namespace

const char* to_string(SensorSource s) {
  switch (s) {
    case SensorSource::exact: return "exact";
    case SensorSource::models: return "models";
    case SensorSource::devices: return "devices";
  }
  return "unknown";
}

std::filesystem::path resolve_scenario(const std::string& name_or_path) {
  const std::filesystem::path p(name_or_path);
  if (std::filesystem::is_regular_file(p)) return p;
  const std::filesystem::path named = scenario_dir() / (name_or_path + ".toml");
  if (p.parent_path().empty() && std::filesystem::is_regular_file(named)) return named;
  std::string known;
  for (const auto& [name, d] : list_scenarios()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("scenario '" + name_or_path + "': no such file, nor a scenario of that name in " +
                   scenario_dir().string() + " (known: " + known + ")");
}

Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& overrides) {
  Scenario s;
  s.file = resolve_scenario(name_or_path);
  ConfigDocument doc = ConfigDocument::load(s.file, overrides);
  ConfigTable root = doc.root();
  ConfigTable sc = root.table("scenario");
  s.name = sc.string("name", s.file.stem().string());
  s.description = sc.string("description", "");
  s.seed = static_cast<std::uint64_t>(sc.integer("seed", 1, 0, INT64_MAX));
  s.trajectory = parse_trajectory(root, s.file);
  s.sensors = parse_sensors(root.table("sensors"), s.sensor_source);
  ConfigTable dev = root.table("sensors").table("devices");
  s.devices.arm_m = s.sensors.redundant.nominal.channels[0].rho_b_m.norm();
  s.devices.adxl357 = dev.string("accel_chip", "ADXL355", {"ADXL355", "ADXL357"}) == "ADXL357";
  s.devices.clock_offset_max = dev.number("clock_offset_max", s.devices.clock_offset_max, {0, 0.05});
  s.devices.clock_drift_max_per_s = dev.number("clock_drift_max_per_s", s.devices.clock_drift_max_per_s, {0, 1e-3});
  s.devices.noise = dev.boolean("noise", s.devices.noise);
  ConfigTable gp = root.table("sensors").table("gnss");
  s.gnss_path.bytes = gp.string("path", "bytes", {"bytes", "decoded"}) == "bytes";
  s.gnss_path.pps = gp.boolean("pps", true);
  s.gnss_path.baud = static_cast<std::uint32_t>(gp.integer("baud", 115200, 9600, 921600));
  s.gnss_path.corrupt_byte_probability = gp.number("corrupt_byte_probability", 0, {0, 0.1});
  // [abins] is the name for the hybrid switch's keys (abins.enabled, abins.switch_dps).
  s.firmware = parse_firmware(root.table("firmware"), root.table("abins"), s.trajectory.start,
                              s.sensors.redundant.nominal.channels[0].rho_b_m.norm(), s.alignment_survey);
  parse_fusion(root.table("fusion"), s.sensors.gnss, s.firmware.corrected);
  parse_altitude_aiding(root.table("altitude_aiding"), s.firmware.altitude_aiding);
  parse_modes(root.table("modes"), s.firmware.modes);
  // [calibration] file: the module's turntable calibration (docs/calibration.md). A malformed,
  // edited, stale or mismatching file is refused here, in one line, before anything flies.
  ConfigTable cal = root.table("calibration");
  const std::string not_before = cal.string("not_before", "");
  if (cal.has("file")) {
    CalibrationExpectations expect;
    expect.nominal_arm_m = s.sensors.redundant.nominal.channels[0].rho_b_m.norm();
    if (!not_before.empty()) expect.not_before = not_before;
    s.firmware.abins.module_calibration = read_calibration_file(cal.string("file", ""), expect).calibration;
    s.firmware.abins.has_module_calibration = true;
  }
  s.firmware.roll = parse_roll_correction(root.table("roll_correction"));
  s.cost_model = parse_cost_model(root.table("sim").table("task_cost"));
  ConfigTable faults = root.table("sim").table("faults");
  s.faults.missed_ticks_at_s = faults.number("missed_ticks_at_s", -1, {-1, 1e7});
  s.faults.missed_ticks = static_cast<std::uint32_t>(faults.integer("missed_ticks", 0, 0, 1000));
  s.faults.dropped_samples_at_s = faults.number("dropped_samples_at_s", -1, {-1, 1e7});
  s.faults.dropped_samples = static_cast<std::uint32_t>(faults.integer("dropped_samples", 0, 0, 100000));
  doc.finish();
  checked(s.file, "trajectory", [&] { validate(s.trajectory); return 0; });
  checked(s.file, "sensors", [&] { validate(s.sensors); return 0; });
  // The roll block's own check first: its field names lack the table's prefix.
  const roll::RollConfigCheck rc = roll::check_config(s.firmware.roll);
  if (!rc.ok) throw InputError(s.file.string() + ": roll_correction." + rc.field + ": must be " + rc.allowed);
  const app::ConfigCheck fw = app::check_config(s.firmware);
  if (!fw.ok) throw InputError(s.file.string() + ": firmware." + fw.field + ": must be " + fw.allowed);
  return s;
}

std::vector<std::pair<std::string, std::string>> list_scenarios() {
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(scenario_dir(), ec)) {
    if (e.path().extension() != ".toml") continue;
    std::string description;
    try {
      ConfigDocument doc = ConfigDocument::load(e.path(), {});
      description = doc.root().table("scenario").string("description", "");
    } catch (const InputError& err) {
      description = std::string("(unreadable: ") + err.what() + ")";
    }
    out.emplace_back(e.path().stem().string(), description);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hins::sim
