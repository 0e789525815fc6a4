#pragma once
// Is the corrected channel's filter honest about itself? At every fix it used, the normalised
// estimation error squared (NEES: the true error against the filter's own covariance, possible
// only in simulation) of position, velocity and attitude, and the normalised innovation squared
// (NIS: what the filter sees, also on a board). Each is chi-square with 3 degrees of freedom
// when the filter is consistent: mean 3, and inside the two-sided 95 % band [0.216, 9.348] at
// 95 % of epochs. These are the summary.json `fusion` statistics (docs/fusion.md).
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "hins/fusion/corrected_channel.hpp"
#include "hins/sim/nav_error_stats.hpp"

namespace hins::sim {

inline constexpr double kChi2Dof3Lower95 = 0.2158;  // 2.5 % quantile
inline constexpr double kChi2Dof3Upper95 = 9.3484;  // 97.5 % quantile

struct Chi2Stats {
  std::uint64_t epochs = 0, inside_95 = 0;
  double sum = 0;
  void add(double v);
  double mean() const { return epochs ? sum / static_cast<double>(epochs) : 0.0; }
  double fraction_inside_95() const { return epochs ? static_cast<double>(inside_95) / static_cast<double>(epochs) : 0.0; }
};

struct FusionConsistencySummary {
  Chi2Stats nees_pos, nees_vel, nees_att;
  Chi2Stats nis_pos, nis_vel;
  // The covariance stayed symmetric and positive definite at every epoch checked.
  bool covariance_ok = true;
  double min_eigenvalue = 0;  // of the correlation matrix, smallest seen
};

struct NeesEpoch {
  double position = 0, velocity = 0, attitude = 0;
};

class FusionConsistency {
 public:
  // After a cycle whose fixes the filter processed: result of each fix, the channel after the
  // corrections, and the truth at the channel's time of validity.
  void add_nis(const fusion::UpdateResult& r);
  NeesEpoch add_epoch(const fusion::CorrectedChannel& c, const NavRow& truth);
  const FusionConsistencySummary& summary() const { return s_; }

 private:
  FusionConsistencySummary s_;
  bool first_ = true;
};

}  // namespace hins::sim
