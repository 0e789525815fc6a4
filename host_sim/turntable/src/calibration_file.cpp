#include "hins/sim/calibration_file.hpp"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hins/sim/config_document.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/number_text.hpp"
#include "hins/sim/output_error.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kChecksumKey = "checksum = ";

bool is_gyro(int c) { return c >= calib::kFirstGyro && c < calib::kFirstImuAccel; }

// Keys of one channel table, in parameter order, with the file's unit factor (file = SI / factor).
struct Key {
  const char* accel;
  const char* gyro;
  double factor;
};
constexpr Key kTilt[2] = {{"dlambda_deg", "dlambda_deg", kDeg}, {"dmu_deg", "dmu_deg", kDeg}};
constexpr Key kBias = {"bias_mps2", "bias_radps", 1.0};
constexpr Key kScale = {"scale_ppm", "scale_ppm", 1e-6};
constexpr Key kTemp = {"temp_coeff_mps2_per_k", "temp_coeff_radps_per_k", 1.0};

std::string vec(const Eigen::Vector3d& v) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    if (i > 0) s += ", ";
    append_number(s, v[i]);
  }
  return s += "]";
}

std::string estimated_names(calib::ParamMask m) {
  std::string s;
  for (int p = 0; p < calib::kParamCount; ++p)
    if (m & calib::param_bit(p)) {
      if (!s.empty()) s += ' ';
      s += calib::param_name(p);
    }
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}

// CRC-32 of every line but the checksum line (line endings included as written).
std::uint32_t text_checksum(const std::string& text) {
  std::uint32_t crc = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    end = end == std::string::npos ? text.size() : end + 1;
    if (text.compare(begin, std::char_traits<char>::length(kChecksumKey), kChecksumKey) != 0)
      crc = calib::crc32(text.data() + begin, end - begin, crc);
    begin = end;
  }
  return crc;
}

std::string triad_comment(const calib::ModuleCalibration& c, int first, const char* name) {
  const TriadForm t = triad_form(c, first);
  const Eigen::Matrix3d& M = t.misalignment;
  std::ostringstream s;
  s << "# " << name << " triad: scale_factor_ppm = " << vec(t.scale_factor * 1e6) << ", misalignment_rad = ["
    << format_number(M(0, 1)) << ", " << format_number(M(0, 2)) << ", " << format_number(M(1, 0)) << ", "
    << format_number(M(1, 2)) << ", " << format_number(M(2, 0)) << ", " << format_number(M(2, 1))
    << "], rotation from the module frame (deg) = " << vec(t.rotation_rad / kDeg) << "\n";
  return s.str();
}

}  // namespace

TriadForm triad_form(const calib::ModuleCalibration& c, int first) {
  TriadForm t;
  Eigen::Matrix3d rows;
  for (int i = 0; i < 3; ++i) {
    const calib::ParamVector& x = c.channels[first + i].value;
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    const Eigen::Vector3d v =
        (1 + x[calib::kScale]) * calib::tilted_axis(e, calib::axis_tilt_frame(e), x[calib::kDlambda], x[calib::kDmu]).e;
    t.scale_factor[i] = v[i] - 1;
    rows.row(i) = v.transpose() / v[i];
  }
  t.misalignment = rows - Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) t.misalignment(i, i) = 0;
  const Eigen::Matrix3d& M = t.misalignment;
  t.rotation_rad = Eigen::Vector3d(0.5 * (M(1, 2) - M(2, 1)), 0.5 * (M(2, 0) - M(0, 2)), 0.5 * (M(0, 1) - M(1, 0)));
  return t;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

void write_calibration_file(const std::filesystem::path& file, const calib::ModuleCalibration& c,
                            const CalibrationFileInfo& info) {
  const std::string head =
      "# hins module calibration (docs/calibration.md): placements in m, tilts in degrees, per-channel\n"
      "# values relative to the nominal geometry at reference_temp_c; sd_* are 1-sigma. Edit nothing:\n"
      "# the checksum covers every other line.\n"
      "[calibration]\n";
  std::ostringstream s;
  s << "format = " << c.format << "\n"
    << "date = " << quoted(info.date) << "\n"
    << "program = " << quoted(info.program) << "\n"
    << "source = " << quoted(info.source) << "\n"
    << "nominal_arm_m = " << format_number(info.nominal_arm_m) << "\n"
    << "reference_temp_c = " << format_number(c.reference_temp_c) << "\n"
    << "expansion_per_k = " << format_number(c.expansion_per_k) << "\n"
    << "has_imu = " << (c.has_imu ? "true" : "false") << "\n";
  const int channels = c.has_imu ? calib::kCalibratedChannels : calib::kRedundant;
  for (int ch = 0; ch < channels; ++ch) {
    const calib::ChannelCalibration& cc = c.channels[ch];
    const bool g = is_gyro(ch);
    if (ch == calib::kFirstGyro) s << "\n" << triad_comment(c, calib::kFirstGyro, "gyro");
    if (ch == calib::kFirstImuAccel) s << "\n" << triad_comment(c, calib::kFirstImuAccel, "accelerometer");
    s << "\n[channel." << calib::channel_name(ch) << "]\n"
      << "estimated = " << quoted(estimated_names(cc.estimated)) << "\n";
    const auto line = [&](const Key& k, int p) {
      const char* key = g ? k.gyro : k.accel;
      s << key << " = " << format_number(cc.value[p] / k.factor) << "\n";
      s << "sd_" << key << " = " << format_number(cc.sd[p] / k.factor) << "\n";
    };
    if (!g) {
      s << "drho_m = " << vec(cc.value.head<3>()) << "\n";
      s << "sd_drho_m = " << vec(cc.sd.head<3>()) << "\n";
    }
    line(kTilt[0], calib::kDlambda);
    line(kTilt[1], calib::kDmu);
    line(kBias, calib::kBias);
    line(kScale, calib::kScale);
    line(kTemp, calib::kTempCoeff);
  }
  const std::string rest = s.str();
  const std::string text = head + kChecksumKey + "\"crc32:" + hex(text_checksum(head + rest)) + "\"\n" + rest;
  std::ofstream out(file, std::ios::binary);
  if (!out) throw OutputError(file.string() + ": cannot open for writing");
  out << text;
  out.close();
  if (!out) throw OutputError(file.string() + ": could not be written completely");
}

CalibrationFile read_calibration_file(const std::filesystem::path& file, const CalibrationExpectations& expect) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the calibration file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  ConfigDocument doc = ConfigDocument::load(file, {});
  ConfigTable root = doc.root();
  ConfigTable top = root.table("calibration");
  CalibrationFile out;
  calib::ModuleCalibration& c = out.calibration;
  const std::string checksum = top.string("checksum", "");
  const std::string expected = "crc32:" + hex(text_checksum(text));
  if (checksum.empty()) throw InputError(file.string() + ": missing key 'calibration.checksum' (not a calibration file?)");
  c.format = static_cast<std::uint32_t>(top.integer("format", 0, 0, 1000));
  if (c.format != calib::kCalibrationFormat)
    throw InputError(file.string() + ": key 'calibration.format' = " + std::to_string(c.format) +
                     ": this build reads format " + std::to_string(calib::kCalibrationFormat));
  if (checksum != expected)
    throw InputError(file.string() + ": key 'calibration.checksum' = \"" + checksum + "\": the content has checksum \"" +
                     expected + "\" (the file was edited or damaged)");
  out.info.date = top.string("date", "");
  out.info.program = top.string("program", "");
  out.info.source = top.string("source", "");
  out.info.nominal_arm_m = top.number("nominal_arm_m", 0.4, {0.01, 5});
  c.reference_temp_c = top.number("reference_temp_c", 25, {-60, 125});
  c.expansion_per_k = top.number("expansion_per_k", 0, {-1e-3, 1e-3});
  c.has_imu = top.boolean("has_imu", false);

  ConfigTable channels = root.table("channel");
  const int count = c.has_imu ? calib::kCalibratedChannels : calib::kRedundant;
  for (int ch = 0; ch < count; ++ch) {
    const std::string name = calib::channel_name(ch);
    if (!channels.has(name))
      throw InputError(file.string() + ": missing table [channel." + name + "]");
    ConfigTable t = channels.table(name);
    calib::ChannelCalibration& cc = c.channels[ch];
    const bool g = is_gyro(ch);
    std::istringstream names(t.string("estimated", ""));
    for (std::string word; names >> word;) {
      int p = 0;
      while (p < calib::kParamCount && word != calib::param_name(p)) ++p;
      if (p == calib::kParamCount)
        throw InputError(file.string() + ": key 'channel." + name + ".estimated': unknown parameter '" + word + "'");
      cc.estimated |= calib::param_bit(p);
    }
    if (!g) {
      cc.value.head<3>() = t.vec3("drho_m", Eigen::Vector3d::Zero(), {-0.05, 0.05});
      cc.sd.head<3>() = t.vec3("sd_drho_m", Eigen::Vector3d::Zero(), {0, 1});
    }
    const auto read = [&](const Key& k, int p, Range value_range) {
      const std::string key = g ? k.gyro : k.accel;
      cc.value[p] = t.number(key, 0, value_range) * k.factor;
      cc.sd[p] = t.number("sd_" + key, 0, {0, 1e9}) * k.factor;
    };
    read(kTilt[0], calib::kDlambda, {-5.7, 5.7});
    read(kTilt[1], calib::kDmu, {-5.7, 5.7});
    read(kBias, calib::kBias, {-100, 100});
    read(kScale, calib::kScale, {-1e5, 1e5});
    read(kTemp, calib::kTempCoeff, {-1, 1});
  }
  doc.finish();

  if (expect.nominal_arm_m && std::fabs(*expect.nominal_arm_m - out.info.nominal_arm_m) > 1e-9)
    throw InputError(file.string() + ": key 'calibration.nominal_arm_m' = " + format_number(out.info.nominal_arm_m) +
                     ": the module's nominal arm is " + format_number(*expect.nominal_arm_m) +
                     " m (a calibration of another module)");
  if (expect.need_imu && !c.has_imu)
    throw InputError(file.string() + ": key 'calibration.has_imu' = false: the IMU channels are needed");
  if (expect.not_before && out.info.date < *expect.not_before)
    throw InputError(file.string() + ": key 'calibration.date' = \"" + out.info.date + "\": older than " +
                     *expect.not_before + " (stale)");
  calib::seal(c);
  if (const calib::CalibrationCheck k = calib::check(c); k != calib::CalibrationCheck::kOk)
    throw InputError(file.string() + ": " + calib::to_string(k));
  return out;
}

}  // namespace hins::sim
