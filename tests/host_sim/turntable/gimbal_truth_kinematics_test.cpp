// The simulator's truth kinematics (quaternion product rule) and the calibrator's model
// (calib::module_kinematics, gimbal axes summed in body axes) are two derivations of one motion:
// on arbitrary angles, rates and accelerations they must agree to rounding. A mistake in either
// shows here instead of cancelling in the calibration (issue 23: the simulated table used the
// calibrator's own function).
#include <gtest/gtest.h>

#include <random>

#include "hins/calib/turntable_kinematics.hpp"
#include "hins/sim/gimbal_truth_kinematics.hpp"

namespace hins::sim {
namespace {

TEST(GimbalTruthKinematics, AgreesWithTheCalibratorsModelOnArbitraryMotion) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), rate(-6.0, 6.0), accel(-40.0, 40.0), off(-0.2, 0.2);
  const calib::TableSite site{0.87, 9.81};
  double worst_rate = 0, worst_accel = 0, worst_force = 0, worst_dcm = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    calib::TableMotion m;
    for (int a = 0; a < 3; ++a) {
      m.angle_rad[a] = angle(rng);
      m.rate_radps[a] = rate(rng);
      m.accel_radps2[a] = accel(rng);
    }
    const Eigen::Vector3d offset(off(rng), off(rng), off(rng));
    const calib::ModuleKinematics t = gimbal_truth_kinematics(m, site, offset);
    const calib::ModuleKinematics c = calib::module_kinematics(m, site, offset);
    worst_dcm = std::max(worst_dcm, (t.C_nb - c.C_nb).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, (t.omega_ib_b_radps - c.omega_ib_b_radps).norm());
    worst_accel = std::max(worst_accel, (t.domega_ib_b_radps2 - c.domega_ib_b_radps2).norm());
    worst_force = std::max(worst_force, (t.f_O_b_mps2 - c.f_O_b_mps2).norm());
  }
  // Rounding of values up to ~10 rad/s, ~100 rad/s^2, ~30 m/s^2: a wrong sign or a missing
  // term would differ by the size of that term (>= 1e-5 even for the Earth-rate cross terms).
  EXPECT_LT(worst_dcm, 1e-14);
  EXPECT_LT(worst_rate, 1e-13);
  EXPECT_LT(worst_accel, 1e-12);
  EXPECT_LT(worst_force, 1e-12);
}

TEST(GimbalTruthKinematics, InnerAxisSpinAloneIsARollRate) {
  calib::TableMotion m;
  m.rate_radps[calib::kInner] = 2.0;
  m.accel_radps2[calib::kInner] = 0.5;
  const calib::ModuleKinematics k = gimbal_truth_kinematics(m, calib::TableSite{0.0, 9.8}, Eigen::Vector3d::Zero());
  // At the equator with all angles zero, body = NED: the Earth rate is along x (north) only.
  EXPECT_NEAR(k.omega_ib_b_radps.x(), 2.0 + 7.292115e-5, 1e-15);
  EXPECT_NEAR(k.omega_ib_b_radps.y(), 0.0, 1e-15);
  EXPECT_NEAR(k.domega_ib_b_radps2.x(), 0.5, 1e-15);
  EXPECT_NEAR(k.f_O_b_mps2.z(), -9.8, 1e-15);
}

}  // namespace
}  // namespace hins::sim
