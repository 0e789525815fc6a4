#include "hins/abins/calibration_intake.hpp"

namespace hins::abins {

CalibrationIntake take_calibration(const calib::ModuleCalibration& c, AbinsGeometry& geometry,
                                   AbinsCalibration& calibration) {
  const calib::CalibrationCheck check = calib::check(c);
  if (check != calib::CalibrationCheck::kOk) return {CalibrationState::rejected, check};
  AbinsGeometry g = geometry;
  AbinsCalibration k;
  for (int i = 0; i < kChannels; ++i) {
    AbinsChannel& ch = g.ch[i];
    const calib::ChannelCalibration& cc = c.channels[i];
    // Every nominal arm lies on a body axis (along e for ch1-6, across it for ch7-9): the
    // calibrated position's coordinate on that axis is the arm eqs. (3)-(4) divide by.
    const Eigen::Vector3d arm = ch.rho_b_m.normalized();
    ch.rho_b_m = arm.dot(calib::calibrated_geometry(ch.rho_b_m, ch.e_b, cc, c.expansion_per_k, 0.0).rho_b_m) * arm;
    k.bias_mps2[i] = cc.value[calib::kBias];
    k.scale_factor[i] = cc.value[calib::kScale];
  }
  // A calibration that passes its own check leaves a layout that passes; re-checked because the
  // firmware never flies on a geometry it has not checked.
  if (!check_geometry(g).ok() || !check_calibration(k).ok())
    return {CalibrationState::rejected, calib::CalibrationCheck::kOutOfRange};
  geometry = g;
  calibration = k;
  return {CalibrationState::calibrated, check};
}

}  // namespace hins::abins
