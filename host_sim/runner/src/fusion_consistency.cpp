#include "hins/sim/fusion_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "hins/fusion/ned_offset.hpp"
#include "hins/nav/attitude.hpp"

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
  // "estimate minus truth" in the filter's conventions (error_state.hpp).
  const Eigen::Vector3d dr = fusion::ned_offset_m(s.lat_rad, s.lon_rad, s.h_m, truth.lat_deg * kDeg,
                                                  truth.lon_deg * kDeg, truth.h_m);
  const Eigen::Vector3d dv = s.v_ned_mps - truth.v_ned_mps;
  const Eigen::Quaterniond q_true(nav::dcm_from_euler(truth.roll_deg * kDeg, truth.pitch_deg * kDeg, truth.yaw_deg * kDeg));
  const Eigen::Vector3d phi = -nav::rotation_vector_from_quat(s.q_nb * q_true.conjugate());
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
