#include "hins/sim/turntable_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

#include "hins/nav/earth_model.hpp"
#include "hins/sim/config_document.hpp"
#include "hins/sim/data_dir.hpp"
#include "hins/sim/input_error.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kBig = 1e9;

std::filesystem::path program_dir() { return data_dir("HINS_PROGRAM_DIR", "turntable-programs", HINS_PROGRAM_DIR); }

AxisProgram parse_axis(ConfigTable t) {
  AxisProgram a;
  a.angle0_rad = t.number("angle_deg", 0, {-360, 360}) * kDeg;
  a.rate_radps = t.number("rate_dps", 0, {-3600, 3600}) * kDeg;
  const std::vector<double> amp = t.numbers("amplitude_deg", {}, {-3600, 3600}, 0, 16);
  const std::vector<double> freq = t.numbers("frequency_hz", std::vector<double>(amp.size(), 0), {0, 50}, amp.size(), amp.size());
  const std::vector<double> phase = t.numbers("phase_deg", std::vector<double>(amp.size(), 0), {-360, 360}, amp.size(), amp.size());
  for (std::size_t k = 0; k < amp.size(); ++k) a.sinusoids.push_back({amp[k] * kDeg, freq[k], phase[k] * kDeg});
  return a;
}

calib::ParamMask with(calib::ParamMask m, calib::ParamMask bits, bool on) {
  return on ? static_cast<calib::ParamMask>(m | bits) : static_cast<calib::ParamMask>(m & ~bits);
}

}  // namespace

double TemperatureProfile::at(double t_s) const {
  const double warm = warmup_c == 0 ? 0.0 : warmup_c * (1.0 - std::exp(-t_s / warmup_tau_s));
  return start_c + warm + ramp_c_per_s * t_s;
}

double noise_class_sd_mps2(const std::string& noise_class) {
  if (noise_class == "low") return 0.03;
  if (noise_class == "medium") return 0.003;
  if (noise_class == "high") return 0.0003;
  throw std::invalid_argument("unknown noise class '" + noise_class + "' (expected low, medium or high)");
}

std::filesystem::path resolve_program(const std::string& name_or_path) {
  const std::filesystem::path p(name_or_path);
  if (std::filesystem::is_regular_file(p)) return p;
  const std::filesystem::path named = program_dir() / (name_or_path + ".toml");
  if (p.parent_path().empty() && std::filesystem::is_regular_file(named)) return named;
  std::string known;
  for (const auto& [name, d] : list_programs()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("program '" + name_or_path + "': no such file, nor a program of that name in " +
                   program_dir().string() + " (known: " + known + ")");
}

std::vector<std::pair<std::string, std::string>> list_programs() {
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(program_dir(), ec)) {
    if (entry.path().extension() != ".toml") continue;
    std::string description;
    try {
      ConfigDocument doc = ConfigDocument::load(entry.path(), {});
      description = doc.root().table("program").string("description", "");
    } catch (const InputError& e) {
      description = std::string("(unreadable: ") + e.what() + ")";
    }
    out.emplace_back(entry.path().stem().string(), description);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TurntableSetup load_turntable_setup(const std::string& name_or_path, const std::vector<std::string>& overrides) {
  TurntableSetup s;
  s.file = resolve_program(name_or_path);
  ConfigDocument doc = ConfigDocument::load(s.file, overrides);
  ConfigTable root = doc.root();

  ConfigTable pr = root.table("program");
  s.program.name = pr.string("name", s.file.stem().string());
  s.program.description = pr.string("description", "");
  s.program.duration_s = pr.number("duration_s", 200, {1, 1e6});
  s.seed = static_cast<std::uint64_t>(pr.integer("seed", 1, 0, INT64_MAX));
  for (int a = 0; a < 3; ++a) s.program.axes[a] = parse_axis(root.table(kTableAxisNames[a]));

  ConfigTable tb = root.table("table");
  TableConfig& t = s.table;
  t.lat_rad = tb.number("lat_deg", t.lat_rad / kDeg, {-90, 90}) * kDeg;
  t.h_m = tb.number("h_m", t.h_m, {-1000, 10000});
  t.gravity_mps2 = tb.number("gravity_mps2", nav::normal_gravity_mps2(t.lat_rad, t.h_m), {9.7, 9.9});
  t.offset_b_m = tb.vec3("offset_m", t.offset_b_m, {-1, 1});
  t.offset_error_b_m = tb.vec3("offset_error_m", t.offset_error_b_m, {-0.1, 0.1});
  t.max_rate_radps = tb.number("max_rate_dps", t.max_rate_radps / kDeg, {1, 3600}) * kDeg;
  t.max_accel_radps2 = tb.number("max_accel_dps2", t.max_accel_radps2 / kDeg, {1, 1e5}) * kDeg;
  t.sample_rate_hz = tb.number("sample_rate_hz", t.sample_rate_hz, {10, 10000});
  ConfigTable en = tb.table("encoder");
  EncoderErrors& e = t.encoder;
  e.angle_zero_rad = en.vec3("angle_zero_deg", Eigen::Vector3d::Zero(), {-10, 10}) * kDeg;
  e.angle_scale = en.vec3("angle_scale_ppm", Eigen::Vector3d::Zero(), {-1e4, 1e4}) * 1e-6;
  e.angle_noise_rad = en.number("angle_noise_deg", 0, {0, 1}) * kDeg;
  e.angle_resolution_rad = en.number("angle_resolution_deg", 0, {0, 1}) * kDeg;
  e.rate_scale = en.vec3("rate_scale_ppm", Eigen::Vector3d::Zero(), {-1e4, 1e4}) * 1e-6;
  e.rate_noise_radps = en.number("rate_noise_dps", 0, {0, 100}) * kDeg;

  ConfigTable te = root.table("temperature");
  TemperatureProfile& tp = s.temperature;
  tp.start_c = te.number("start_c", tp.start_c, {-60, 125});
  tp.warmup_c = te.number("warmup_c", tp.warmup_c, {-50, 50});
  tp.warmup_tau_s = te.number("warmup_tau_s", tp.warmup_tau_s, {1, 1e5});
  tp.ramp_c_per_s = te.number("ramp_c_per_min", tp.ramp_c_per_s * 60, {-10, 10}) / 60;
  tp.sensor_noise_c = te.number("sensor_noise_c", tp.sensor_noise_c, {0, 5});

  ConfigTable mo = root.table("module");
  ModuleErrorsConfig& m = s.module;
  m.block.nominal = seed_nominal_geometry(mo.number("arm_m", 0.4, {0.01, 5}));
  m.noise_class = mo.string("noise_class", m.noise_class, {"low", "medium", "high", "board", "custom"});
  const double custom_noise = mo.number("noise_mps2", 0.003, {0, 10});
  // Table 1's classes: white noise per sample, nothing else in the chain but the bias.
  if (m.noise_class == "board") {
    m.block.channel = reference_redundant_channel_errors();
  } else {
    const double sd = m.noise_class == "custom" ? custom_noise : noise_class_sd_mps2(m.noise_class);
    m.block.channel = ChannelErrors{.noise_density = sd / std::sqrt(t.sample_rate_hz), .odr_hz = t.sample_rate_hz};
  }
  m.block.placement_error_rel = 0;
  m.block.placement_error_m = mo.number("placement_error_mm", 1.0, {0, 50}) * 1e-3;
  m.block.axis_error_rad = mo.number("axis_error_deg", 0.03, {0, 5}) * kDeg;
  m.block.channel.bias_std = mo.number("bias_std_mps2", 0.01, {0, 10});
  m.scale_std = mo.number("scale_std_ppm", 0, {0, 1e5}) * 1e-6;
  m.temp_coeff_std_mps2_per_k = mo.number("temp_coeff_std_mps2_per_k", 0, {0, 1});
  m.expansion_per_k = mo.number("expansion_per_k", m.expansion_per_k, {-1e-3, 1e-3});

  ConfigTable im = root.table("imu");
  ImuErrorsConfig& i = s.imu;
  i.enabled = im.boolean("enabled", true);
  i.accel.position_b_m = im.vec3("position_m", i.accel.position_b_m, {-1, 1});
  i.gyro.scale_factor.setZero();  // drawn instead
  i.gyro.bias_std = Eigen::Vector3d::Constant(im.number("gyro_bias_std_dps", 0.5, {0, 100}) * kDeg);
  i.gyro_scale_std = im.number("gyro_scale_std_ppm", i.gyro_scale_std * 1e6, {0, 1e5}) * 1e-6;
  i.gyro_misalignment_std_rad = im.number("gyro_misalignment_std_mrad", i.gyro_misalignment_std_rad * 1e3, {0, 100}) * 1e-3;
  i.accel.bias_std = Eigen::Vector3d::Constant(im.number("accel_bias_std_mps2", 0.05, {0, 10}));
  i.accel_scale_std = im.number("accel_scale_std_ppm", i.accel_scale_std * 1e6, {0, 1e5}) * 1e-6;
  i.accel_misalignment_std_rad = im.number("accel_misalignment_std_mrad", i.accel_misalignment_std_rad * 1e3, {0, 100}) * 1e-3;

  ConfigTable es = root.table("estimator");
  EstimatorSettings& x = s.estimator;
  x.redundant_params = with(x.redundant_params, calib::param_bit(calib::kScale), es.boolean("scale", false));
  const bool temp = es.boolean("temp_coeff", false);
  x.redundant_params = with(x.redundant_params, calib::param_bit(calib::kTempCoeff), temp);
  x.imu = es.boolean("imu", i.enabled);
  if (x.imu && !i.enabled) throw InputError(s.file.string() + ": estimator.imu = true needs imu.enabled = true");
  x.expansion_per_k = es.number("expansion_per_k", x.expansion_per_k, {-1e-3, 1e-3});
  x.reference_temp_c = es.number("reference_temp_c", x.reference_temp_c, {-60, 125});
  x.report_period_s = es.number("report_period_s", x.report_period_s, {0.01, 1e5});
  x.seen_fraction = es.number("seen_fraction", x.seen_fraction, {1e-6, 1});
  doc.finish();

  try {
    validate(m.block, "module");
    validate(i.gyro, "imu.gyro");
    validate(i.accel, "imu.accel");
  } catch (const std::invalid_argument& err) {
    throw InputError(s.file.string() + ": " + err.what());
  }
  check_program_limits(s);
  return s;
}

double channel_noise_sd(const TurntableSetup& s, int c) {
  const double density = c < calib::kFirstGyro ? s.module.block.channel.noise_density
                         : c < calib::kFirstImuAccel ? s.imu.gyro.noise_density
                                                     : s.imu.accel.noise_density;
  return density * std::sqrt(s.table.sample_rate_hz);
}

void check_program_limits(const TurntableSetup& s) {
  const std::array<AxisPeaks, 3> peaks = s.program.peaks();
  for (int a = 0; a < 3; ++a) {
    const auto fail = [&](const char* what, double value, const char* key, double limit) {
      throw InputError(s.file.string() + ": program '" + s.program.name + "': the " + kTableAxisNames[a] +
                       " axis reaches " + what + " " + std::to_string(value) + ", beyond table." + key + " = " +
                       std::to_string(limit));
    };
    if (peaks[a].rate_radps > s.table.max_rate_radps)
      fail("a rate of (deg/s)", peaks[a].rate_radps / kDeg, "max_rate_dps", s.table.max_rate_radps / kDeg);
    if (peaks[a].accel_radps2 > s.table.max_accel_radps2)
      fail("an angular acceleration of (deg/s²)", peaks[a].accel_radps2 / kDeg, "max_accel_dps2",
           s.table.max_accel_radps2 / kDeg);
  }
}

}  // namespace hins::sim
