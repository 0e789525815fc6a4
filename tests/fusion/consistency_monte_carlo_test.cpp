// Consistency over seeds (~1 min of CPU; in the CI suite since issue 23, no longer label long) on simulated seed flights with the
// reference board's errors. Each run holds few independent samples of a receiver error
// correlated over 300 s, hence the wide acceptance bands.
#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Cholesky>

#include "fusion_flight.hpp"

namespace hins::fusion::test {
namespace {

// The squared error of each navigation state, normalised by the filter's own variance, averages
// near 1 over 16 runs of 600 s.
TEST(FusionConsistencyLong, NormalisedErrorsMatchTheCovarianceOverSeeds) {
  Eigen::Matrix<double, 9, 1> sum = Eigen::Matrix<double, 9, 1>::Zero();
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    FlightSetup setup;
    setup.trajectory = seed_trajectory(570.0);
    setup.seed = seed;
    FusionFlight f(setup);
    for (double t = 40; f.run_until(t); t += 5.0) {
      Eigen::Matrix<double, 9, 1> e;
      e << f.position_error_ned_m(), f.velocity_error_mps(), f.attitude_error_rad();
      sum += e.cwiseProduct(e).cwiseQuotient(f.filter().covariance().diagonal().head<9>());
      ++n;
    }
  }
  const Eigen::Matrix<double, 9, 1> mean = sum / n;
  std::printf("mean e^2/P over %d epochs of 16 runs (1 expected): position %.2f %.2f %.2f, velocity %.2f %.2f %.2f, "
              "attitude %.2f %.2f %.2f\n",
              n, mean(0), mean(1), mean(2), mean(3), mean(4), mean(5), mean(6), mean(7), mean(8));
  for (int i = 0; i < 9; ++i) {
    EXPECT_GT(mean(i), 0.5) << i;
    EXPECT_LT(mean(i), 1.5) << i;
  }
}

// Position NEES (3 dof) over 8 runs of 300 s: with the receiver's correlated error as states,
// and with the receiver treated as white noise of the same total std (what the states avoid).
TEST(FusionConsistencyLong, WhiteReceiverModelIsOverconfident) {
  double nees[2] = {0, 0};
  for (int white = 0; white < 2; ++white) {
    int n = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      FlightSetup setup;
      setup.trajectory = seed_trajectory(270.0);
      setup.seed = seed;
      if (white == 1) {
        const FusionConfig d;
        setup.filter.pos_white_std_ned_m =
            (d.pos_white_std_ned_m.array().square() + d.pos_correlated_std_ned_m.array().square()).sqrt().matrix();
        setup.filter.pos_correlated_std_ned_m.setConstant(1e-3);
      }
      FusionFlight f(setup);
      for (double t = 40; f.run_until(t); t += 1.0) {
        const Eigen::Vector3d e = f.position_error_ned_m();
        nees[white] += e.dot(f.filter().covariance().block<3, 3>(kPos, kPos).ldlt().solve(e));
        ++n;
      }
    }
    nees[white] /= n;
  }
  std::printf("position NEES mean over 8 x 300 s (3 expected): %.2f with the receiver error states, %.1f with a white "
              "receiver model\n",
              nees[0], nees[1]);
  EXPECT_GT(nees[0], 1.0);
  EXPECT_LT(nees[0], 5.0);
  EXPECT_GT(nees[1], 10.0);
}

}  // namespace
}  // namespace hins::fusion::test
