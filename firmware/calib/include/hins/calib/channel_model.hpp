#pragma once
// The measurement model of one calibrated channel (a redundant accelerometer, an axis of the
// IMU's accelerometer or gyro triad), eq. (11) written with the lever-arm matrix L:
//   A = (1 + k)·( e*·(s + L·rho*(T)) + c·ΔT ) + b,
//   e* = tilted_axis(e, dlambda, dmu),  rho*(T) = (rho + δrho)·(1 + α·ΔT),  ΔT = T − T_ref,
// s the vector the axis projects (specific force at O for accelerometers, ω_ib for gyros; L = 0
// for gyros), α the arm's known thermal expansion (aluminium ≈ 23e-6/K: 9 µm/K at 0.4 m).
// Unknowns: δrho (3), dlambda, dmu, bias b, scale factor k, temperature coefficient c.
//
// The output is LINEAR in the regressor z = (s, L(1+αΔT), 1, ΔT) with coefficients φ(x) that
// are nonlinear in the parameters: A = φ(x)·z. Eq. (12) is the first-order expansion of φ about
// the nominal x = 0; keeping φ exact lets the estimator re-linearise about any estimate from
// sums over z alone (channel_estimator.hpp).
#include <cstdint>

#include <Eigen/Core>

#include "hins/calib/axis_tilt.hpp"

namespace hins::calib {

enum Param : int { kDrhoX, kDrhoY, kDrhoZ, kDlambda, kDmu, kBias, kScale, kTempCoeff };
inline constexpr int kParamCount = 8;
using ParamVector = Eigen::Matrix<double, kParamCount, 1>;
using ParamMatrix = Eigen::Matrix<double, kParamCount, kParamCount>;

// "drho_x", "drho_y", "drho_z", "dlambda", "dmu", "bias", "scale", "temp_coeff".
const char* param_name(int p);

// Bit p set: parameter p is estimated; the others stay at zero (their nominal value).
using ParamMask = std::uint8_t;
inline constexpr ParamMask param_bit(int p) { return static_cast<ParamMask>(1u << p); }
inline constexpr ParamMask kPlacementParams = 0x07;
inline constexpr ParamMask kTiltParams = 0x18;
// The seed's six unknowns per accelerometer (scale factor "calibrated elsewhere").
inline constexpr ParamMask kSeedParams = kPlacementParams | kTiltParams | param_bit(kBias);
inline constexpr ParamMask kAllParams = 0xff;

inline constexpr int kRegressorSize = 14;
using Regressor = Eigen::Matrix<double, kRegressorSize, 1>;
using RegressorMatrix = Eigen::Matrix<double, kRegressorSize, kRegressorSize>;
using CoefficientJacobian = Eigen::Matrix<double, kRegressorSize, kParamCount>;

// One sample interval, as interval averages (the channels integrate; eq. (11) is linear in s
// and L, so their averages give the averaged output exactly).
struct ChannelInput {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  double dtemp_k = 0;
};

class ChannelModel {
 public:
  ChannelModel() : ChannelModel(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()) {}
  // e_b unit; expansion_per_k = α.
  ChannelModel(const Eigen::Vector3d& rho_b_m, const Eigen::Vector3d& e_b, double expansion_per_k = 0);

  Regressor regressor(const ChannelInput& in) const;
  Regressor coefficients(const ParamVector& x) const;
  CoefficientJacobian jacobian(const ParamVector& x) const;
  double predict(const ParamVector& x, const ChannelInput& in) const {
    return coefficients(x).dot(regressor(in));
  }

 private:
  Eigen::Vector3d rho_b_m_;
  Eigen::Vector3d e_b_;
  AxisTiltFrame frame_;
  double expansion_per_k_;
};

}  // namespace hins::calib
