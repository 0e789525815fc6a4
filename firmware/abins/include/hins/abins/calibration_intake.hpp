#pragma once
// The turntable calibration (calib::ModuleCalibration, docs/calibration.md) taken into ABINS.
// Eqs. (3)-(4) use, of each channel, its arm (ch1-6: the distance along the axis; ch7-9: the
// coordinate on the arm's body axis) and its bias and scale factor. The intake gives them the
// calibrated values at T_ref: the coordinate of the calibrated position ρ* on the arm's body axis
// (calib::calibrated_geometry), the layout's axes unchanged. In the pairs' centripetal terms,
// which carry ω_x², the tilts and the placement across the arm are second order; what they pick
// up of f and dω/dt is left (docs/calibration.md, "End to end").
#include <cstdint>

#include "hins/abins/abins_calibration.hpp"
#include "hins/abins/abins_geometry.hpp"
#include "hins/calib/module_calibration.hpp"

namespace hins::abins {

enum class CalibrationState : std::uint8_t {
  nominal,     // none given: the configured geometry and calibration fly
  calibrated,  // the module calibration replaced them
  rejected,    // one was given but failed its check: the nominal values fly (a health flag)
};
constexpr const char* to_string(CalibrationState s) {
  return s == CalibrationState::calibrated ? "calibrated" : s == CalibrationState::rejected ? "rejected" : "nominal";
}

struct CalibrationIntake {
  CalibrationState state = CalibrationState::nominal;
  calib::CalibrationCheck check = calib::CalibrationCheck::kOk;  // why, when rejected
};

// geometry: the nominal layout (it must pass check_geometry). On a c that passes calib::check,
// geometry's arms and calibration become the calibrated ones; otherwise both are left as they
// were and the intake is rejected with the reason.
CalibrationIntake take_calibration(const calib::ModuleCalibration& c, AbinsGeometry& geometry,
                                   AbinsCalibration& calibration);

}  // namespace hins::abins
