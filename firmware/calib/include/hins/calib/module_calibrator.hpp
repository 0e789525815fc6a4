#pragma once
// The whole module on the turntable: a ChannelEstimator per redundant channel a1..a9 and,
// optionally, per axis of the IMU's gyro and accelerometer triads, fed from one kinematic
// sample per 10 ms interval (interval averages of the table's motion at O), with the
// observability check of a motion program and the result as the firmware's ModuleCalibration.
// Fixed size, no allocation: it can run on the board during a lab calibration.
#include <array>

#include <Eigen/Core>

#include "hins/calib/channel_estimator.hpp"
#include "hins/calib/module_calibration.hpp"
#include "hins/calib/observability.hpp"

namespace hins::calib {

struct ChannelNominal {
  Eigen::Vector3d rho_b_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_b = Eigen::Vector3d::UnitX();
};

struct ModuleCalibratorConfig {
  std::array<ChannelNominal, kRedundant> redundant{};
  bool imu = true;
  Eigen::Vector3d imu_accel_position_b_m = Eigen::Vector3d::Zero();  // nominal, from O
  ParamMask redundant_params = kSeedParams;
  ParamMask gyro_params = kTiltParams | param_bit(kBias) | param_bit(kScale);
  ParamMask accel_params = kPlacementParams | kTiltParams | param_bit(kBias) | param_bit(kScale);
  double expansion_per_k = 23e-6;  // aluminium arms
  double reference_temp_c = 25;
};

// Interval averages over one sample interval (t − dt, t].
struct ModuleSample {
  Eigen::Vector3d f_O_b_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_ib_b_radps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d L_b = Eigen::Matrix3d::Zero();  // lever_arm_matrix, averaged
  double temp_c = 25;
  std::array<double, kRedundant> a_mps2{};
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();
};

// A-priori 1-σ of the parameters, per kind of channel (the observability check's prior).
struct PriorSpread {
  ParamVector accelerometer;
  ParamVector gyro;
  PriorSpread();
};

class ModuleCalibrator {
 public:
  explicit ModuleCalibrator(const ModuleCalibratorConfig& config);

  void add(const ModuleSample& sample);
  // Solves every channel; returns the first channel that failed (status set), or −1.
  int solve(SolveStatus& status);

  int channel_count() const { return config_.imu ? kCalibratedChannels : kRedundant; }
  const ChannelEstimator& channel(int c) const { return channels_[c]; }
  bool is_gyro(int c) const { return c >= kFirstGyro && c < kFirstImuAccel; }

  // Channel c's report at the nominal values for its noise per sample noise_sd and the prior
  // of its kind. Fed with a program's noise-free samples, it is the program's report.
  ObservabilityReport observability(int c, double noise_sd, const PriorSpread& prior,
                                    double seen_fraction = 0.1) const;

  // The estimates of every channel (estimated = 0 for channels that were not calibrated), sealed.
  ModuleCalibration result() const;

 private:
  ModuleCalibratorConfig config_;
  std::array<ChannelEstimator, kCalibratedChannels> channels_{};
};

}  // namespace hins::calib
