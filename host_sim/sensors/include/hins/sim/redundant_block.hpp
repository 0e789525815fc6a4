#pragma once
// The nine-accelerometer block: true geometry = nominal + placement and axis errors (drawn per
// channel, plus explicit ones), outputs = eq. (1) at the TRUE geometry, averaged over the
// interval, through each channel's ChannelErrorModel.
#include <array>
#include <numbers>
#include <string_view>

#include "hins/sim/channel_errors.hpp"
#include "hins/sim/redundant_geometry.hpp"
#include "hins/sim/sensor_rng.hpp"

namespace hins::sim {

// ADXL355-class channel of the reference board, m/s² (docs/sensor-errors.md).
ChannelErrors reference_redundant_channel_errors();

struct RedundantBlockConfig {
  RedundantGeometry nominal = seed_nominal_geometry(0.4);
  // Placement error: each component of δrho_i drawn N(0, s/√3) so that the RMS of |δrho_i| is
  // s = sqrt((placement_error_rel·|rho_i|)² + placement_error_m²). The seed's "0.0003 %" at
  // 0.4 m is 1.2 µm, the accuracy its calibration reaches (Table 1: 1.1 µm).
  double placement_error_rel = 3e-6;
  double placement_error_m = 0;
  // Axis error: dlambda, dmu each drawn N(0, axis_error_rad/√2), so that the RMS of
  // sqrt(dλ² + dμ²) is axis_error_rad (Table 1's Δα after calibration: 1.2e-4 deg).
  double axis_error_rad = 1.2e-4 * std::numbers::pi / 180;
  // Added to the drawn errors: known geometry for calibration and error-propagation tests.
  std::array<ChannelGeometryError, sensing::kRedundantChannels> fixed_errors{};
  ChannelErrors channel = reference_redundant_channel_errors();  // each channel, own turn-on bias
  // Full scale of one channel instead of channel.range (a smaller-range part fitted in one
  // place: robustness tests); 0: channel.range. Its LSB scales with it, as the part's would.
  std::array<double, sensing::kRedundantChannels> range_override_mps2{};
};

void validate(const RedundantBlockConfig& config, std::string_view name);

class RedundantBlockModel {
 public:
  // Validates; draws the geometry errors from geometry_rng (5 normals per channel, in channel
  // order) and the channels' initial states from channel_init.
  RedundantBlockModel(const RedundantBlockConfig& config, Rng& geometry_rng, Rng& channel_init,
                      std::string_view name = "redundant");
  const RedundantGeometry& nominal_geometry() const { return nominal_; }
  const RedundantGeometry& true_geometry() const { return true_; }
  // Channel i (0-based) for a sample of length dt_s whose eq.-(1) value at the true geometry
  // averages true_value.
  ChannelSample apply(int channel, double true_value, double dt_s, Rng& rng) {
    return channels_.at(channel).apply(true_value, dt_s, rng);
  }
  double bias_mps2(int channel) const { return channels_.at(channel).bias(); }

 private:
  RedundantGeometry nominal_;
  RedundantGeometry true_;
  std::array<ChannelErrorModel, sensing::kRedundantChannels> channels_;
};

}  // namespace hins::sim
