#pragma once
// The calibration file (calibration.toml, docs/calibration.md): human-readable TOML, per channel
// the estimated parameters (placement, tilts, bias, scale factor, temperature coefficient) and
// their 1-σ, plus date, program, the nominal geometry it belongs to and a checksum (CRC-32 of
// every byte but the checksum line). The reader is strict (hins_sim_config) and parses into the
// firmware's fixed ModuleCalibration, sealed with its struct CRC. A malformed, edited, stale or
// mismatching file is one InputError line.
#include <filesystem>
#include <optional>
#include <string>

#include "hins/calib/module_calibration.hpp"

namespace hins::sim {

struct CalibrationFileInfo {
  std::string date;     // ISO 8601 UTC, e.g. 2025-03-01T12:00:00Z
  std::string program;  // motion program name
  std::string source;   // e.g. "simulation, seed 7" or "log turntable.csv"
  double nominal_arm_m = 0.4;
};

// The date now, ISO 8601 UTC.
std::string utc_now_iso8601();

void write_calibration_file(const std::filesystem::path& file, const calib::ModuleCalibration& c,
                            const CalibrationFileInfo& info);

// What the reader insists on beyond a well-formed file.
struct CalibrationExpectations {
  std::optional<double> nominal_arm_m;  // must match the module's nominal geometry
  bool need_imu = false;                // the file must hold the IMU channels
  std::optional<std::string> not_before;  // ISO date: older files are stale
};

struct CalibrationFile {
  calib::ModuleCalibration calibration;  // sealed
  CalibrationFileInfo info;
};

CalibrationFile read_calibration_file(const std::filesystem::path& file, const CalibrationExpectations& expect = {});

// An IMU triad's channels (first = calib::kFirstGyro or calib::kFirstImuAccel) in the form of
// TriadErrors, out = diag(1 + sf)·(I + M)·in + b: what the scenario files' sensors.gyro /
// sensors.accel take. rotation_rad: the triad's small rotation from the module frame, the
// antisymmetric part of M (M ≈ −[rotation]× for a rigidly turned triad).
struct TriadForm {
  Eigen::Vector3d scale_factor;
  Eigen::Matrix3d misalignment;  // zero diagonal
  Eigen::Vector3d rotation_rad;
};
TriadForm triad_form(const calib::ModuleCalibration& c, int first_channel);

}  // namespace hins::sim
