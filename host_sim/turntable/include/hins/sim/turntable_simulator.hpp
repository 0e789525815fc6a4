#pragma once
// The three-axis turntable with the module (and the IMU) on its inner axis. The table runs the
// program exactly; the module's origin O sits at the believed offset plus offset_error from the
// axes' meeting point. Each channel outputs eq. (1) at its TRUE geometry, averaged over the
// sample interval (Gauss-Legendre nodes), with local gravity and the Earth rate in the
// kinematics, through its error chain:
//   a_i = chain_i( (1 + k_i)·(⟨eq. (1) at rho_i*(T), e_i*⟩ + c_i·ΔT) ),
// rho_i*(T) = rho_i*·(1 + α·ΔT), ΔT = T − T_ref at the interval's middle, the chain adding the
// drawn turn-on bias and white noise (host_sim/sensors). The IMU triads sense the averaged rate
// and the specific force at their true position through TriadErrorModel with drawn scale
// factors and misalignments. Encoders read angle and rate at the sample instant with their
// errors. The truth is reported in the estimator's parameters (channel_model.hpp).
#include <cstdint>
#include <vector>

#include "hins/calib/module_calibration.hpp"
#include "hins/sim/redundant_block.hpp"
#include "hins/sim/sensor_rng.hpp"
#include "hins/sim/triad_errors.hpp"
#include "hins/sim/turntable_record.hpp"
#include "hins/sim/turntable_setup.hpp"

namespace hins::sim {

class TurntableSimulator {
 public:
  // Draws every true error from sub-streams of setup.seed.
  explicit TurntableSimulator(const TurntableSetup& setup);

  // Rows k = 0 .. round(duration·rate), t = k/rate, in order.
  std::vector<TurntableRecord> record();
  // Row k; call with k increasing (the noise streams advance).
  TurntableRecord sample(std::int64_t k);

  // True parameters of every channel at T_ref (sd = 0, estimated = all), sealed.
  const calib::ModuleCalibration& truth() const { return truth_; }
  const RedundantGeometry& true_geometry() const { return block_.true_geometry(); }
  const TriadErrors& true_gyro_errors() const { return gyro_errors_; }
  const TriadErrors& true_accel_errors() const { return accel_errors_; }

 private:
  TurntableSetup setup_;
  calib::TableSite site_;
  Eigen::Vector3d true_offset_b_m_;
  Rng geometry_rng_, channel_rng_, gyro_rng_, accel_rng_, draw_rng_, encoder_rng_, temperature_rng_;
  RedundantBlockModel block_;
  std::array<double, sensing::kRedundantChannels> scale_{}, temp_coeff_{};
  GyroErrors gyro_errors_;  // with the drawn scale factors and misalignments
  AccelErrors accel_errors_;
  TriadErrorModel gyro_, accel_;
  calib::ModuleCalibration truth_;
};

}  // namespace hins::sim
