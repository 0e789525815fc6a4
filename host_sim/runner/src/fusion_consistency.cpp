#include "hins/sim/fusion_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "hins/sim/nav_error_stats.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double nees(const Eigen::Vector3d& e, const Eigen::Matrix3d& P) { return e.dot(P.ldlt().solve(e)); }

}  // namespace

void Chi2Stats::add(double v) {
  ++epochs;
  sum += v;
  if (v >= kChi2Dof3Lower95 && v <= kChi2Dof3Upper95) ++inside_95;
}

void FusionConsistency::add_nis(const fusion::UpdateResult& r) {
  using fusion::MeasurementStatus;
  if (r.position.status == MeasurementStatus::accepted || r.position.status == MeasurementStatus::rejected)
    s_.nis_pos.add(r.position.nis);
  if (r.velocity.status == MeasurementStatus::accepted || r.velocity.status == MeasurementStatus::rejected)
    s_.nis_vel.add(r.velocity.nis);
}

NeesEpoch FusionConsistency::add_epoch(const fusion::CorrectedChannel& c, const NavRow& truth) {
  const nav::NavState& s = c.state();
  const fusion::StateMatrix& P = c.filter().covariance();
  // "Estimate minus truth" in the filter's conventions (error_state.hpp), computed by the judge's
  // own math, not the firmware's: the position difference through ECEF in the truth's NED frame
  // (ned_position_error_m, nav_error_stats.cpp), the attitude error from Eigen's angle-axis of
  // C_est·C_trueᵀ with C_true = Rz(yaw)·Ry(pitch)·Rx(roll). The filter's phi is defined by
  // C_est = (I − [phi]×)·C_true, so phi = −angle·axis of C_est·C_trueᵀ.
  NavRow est;
  est.lat_deg = s.lat_rad / kDeg;
  est.lon_deg = s.lon_rad / kDeg;
  est.h_m = s.h_m;
  const Eigen::Vector3d dr = ned_position_error_m(est, truth);
  const Eigen::Vector3d dv = s.v_ned_mps - truth.v_ned_mps;
  const Eigen::Matrix3d C_true = (Eigen::AngleAxisd(truth.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(truth.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(truth.roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  const Eigen::AngleAxisd err(s.q_nb.toRotationMatrix() * C_true.transpose());
  const Eigen::Vector3d phi = -err.angle() * err.axis();
  const NeesEpoch e{nees(dr, P.block<3, 3>(fusion::kPos, fusion::kPos)), nees(dv, P.block<3, 3>(fusion::kVel, fusion::kVel)),
                    nees(phi, P.block<3, 3>(fusion::kAtt, fusion::kAtt))};
  s_.nees_pos.add(e.position);
  s_.nees_vel.add(e.velocity);
  s_.nees_att.add(e.attitude);

  const bool symmetric = (P - P.transpose()).cwiseAbs().maxCoeff() == 0.0;
  const Eigen::VectorXd d = P.diagonal().cwiseSqrt().cwiseInverse();
  const fusion::StateMatrix corr = d.asDiagonal() * P * d.asDiagonal();
  const double min_eig = Eigen::SelfAdjointEigenSolver<fusion::StateMatrix>(corr, Eigen::EigenvaluesOnly).eigenvalues()(0);
  s_.covariance_ok = s_.covariance_ok && symmetric && min_eig > 0 && P.diagonal().minCoeff() > 0;
  s_.min_eigenvalue = first_ ? min_eig : std::min(s_.min_eigenvalue, min_eig);
  first_ = false;
  return e;
}

}  // namespace hins::sim
