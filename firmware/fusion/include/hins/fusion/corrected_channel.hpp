#pragma once
// The corrected channel of SEED-METHOD.md chapter 4: its own strapdown on the compensated IMU
// increments, and the GNSS/INS filter closing the loop on it at every fix (docs/fusion.md).
// This is the one place the wiring of gnss_ins_filter.hpp lives; the app owns one.
#include <cstdint>

#include "hins/fusion/gnss_ins_filter.hpp"
#include "hins/fusion/imu_compensation.hpp"
#include "hins/nav/strapdown.hpp"

namespace hins::fusion {

class CorrectedChannel {
 public:
  // Starts from the levelled state s at t_us (end of its latest interval), with no IMU
  // compensation yet. Refuses (stays stopped) when the configuration is invalid.
  [[nodiscard]] FusionConfigCheck start(const nav::NavState& s, std::int64_t t_us, const FusionConfig& cfg);
  void stop() { running_ = false; }
  bool running() const { return running_; }

  // One cycle on the raw increment over (t - dt, t]: compensation, strapdown, covariance.
  void step(const nav::ImuIncrement& raw, std::int64_t t_us);

  // One fix: the filter's update, then the closed-loop correction of the state and the
  // compensation (so the next step integrates with the updated estimates).
  UpdateResult fuse(const sensing::GnssFix& fix);

  const nav::NavState& state() const { return ins_.state(); }
  const GnssInsFilter& filter() const { return filter_; }
  const ImuCompensation& compensation() const { return comp_; }

 private:
  bool running_ = false;
  nav::Strapdown ins_;
  ImuCompensation comp_;
  GnssInsFilter filter_;
};

}  // namespace hins::fusion
