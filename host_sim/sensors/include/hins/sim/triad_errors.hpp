#pragma once
// Error model of a three-axis sensor (the IMU's gyro triad and accelerometer triad): a
// small-angle misalignment, then per axis the ChannelErrorModel chain (scale factor, bias,
// instability, noise, range, quantisation):
//   out_i = chain_i( ((I + misalignment)·in)_i )   ⇒   out = diag(1 + sf)(I + M)·in + b + n.
#include <array>
#include <cstdint>
#include <limits>
#include <string_view>

#include <Eigen/Core>

#include "hins/sim/channel_errors.hpp"
#include "hins/sim/sensor_rng.hpp"

namespace hins::sim {

// In the triad's unit U (rad/s or m/s²); every axis shares the scalar terms.
struct TriadErrors {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // U, constant
  Eigen::Vector3d bias_std = Eigen::Vector3d::Zero();      // U, turn-on bias std per axis
  double instability_std = 0;                              // U, Gauss-Markov stationary std
  double instability_tau_s = 100;                          // s
  Eigen::Vector3d scale_factor = Eigen::Vector3d::Zero();  // relative, per axis
  // rad; M(i, j), i != j: sensitivity of axis i to input along j (axis tilt and cross-axis
  // coupling in one). Diagonal must be zero: scale lives in scale_factor.
  Eigen::Matrix3d misalignment = Eigen::Matrix3d::Zero();
  double noise_density = 0;  // U/√Hz, see ChannelErrors::noise_density
  double range = std::numeric_limits<double>::infinity();  // U, full scale ±range
  int bits = 0;                                            // 0: no quantisation
  double odr_hz = 1000;

  ChannelErrors axis(int i) const;
};

// ICM-42688-P-class gyro of the reference board, rad/s (docs/sensor-errors.md).
struct GyroErrors : TriadErrors {
  GyroErrors();
};

// ICM-42688-P-class accelerometer of the reference board, m/s². The triad sits at the body
// origin O by definition (O is the IMU origin, geometry.json); position_b_m moves it off O.
struct AccelErrors : TriadErrors {
  AccelErrors();
  Eigen::Vector3d position_b_m = Eigen::Vector3d::Zero();
};

void validate(const TriadErrors& errors, std::string_view name);

struct TriadSample {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  std::uint8_t saturated_axes = 0;  // bit k: a chip sample of axis k clipped
};

class TriadErrorModel {
 public:
  // Validates; draws the axes' initial states from init in axis order x, y, z.
  TriadErrorModel(const TriadErrors& errors, Rng& init, std::string_view name = "triad");
  // One sample of length dt_s of the true vector (interval mean or chip sample); draws
  // 3·(1 + n) normals, whatever the settings.
  TriadSample apply(const Eigen::Vector3d& true_value, double dt_s, Rng& rng);
  Eigen::Vector3d bias() const;  // current total bias per axis

 private:
  Eigen::Matrix3d alignment_;  // I + misalignment
  std::array<ChannelErrorModel, 3> axes_;
};

using GyroErrorModel = TriadErrorModel;
using AccelErrorModel = TriadErrorModel;

}  // namespace hins::sim
