#include "hins/sim/redundant_block.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "config_check.hpp"

namespace hins::sim {
namespace {

constexpr double kG0 = 9.80665;
constexpr double kMicroG = 1e-6 * kG0;

const RedundantBlockConfig& validated(const RedundantBlockConfig& c, std::string_view name) {
  validate(c, name);
  return c;
}

RedundantGeometry draw_true_geometry(const RedundantBlockConfig& c, Rng& rng) {
  RedundantGeometry g = c.nominal;
  for (std::size_t i = 0; i < g.channels.size(); ++i) {
    const double placement_rms = std::hypot(c.placement_error_rel * c.nominal.channels[i].rho_b_m.norm(),
                                            c.placement_error_m);
    ChannelGeometryError e = c.fixed_errors[i];
    for (int k = 0; k < 3; ++k) e.drho_m[k] += placement_rms / std::sqrt(3.0) * rng.normal();
    e.dlambda_rad += c.axis_error_rad / std::sqrt(2.0) * rng.normal();
    e.dmu_rad += c.axis_error_rad / std::sqrt(2.0) * rng.normal();
    g.channels[i] = perturbed(c.nominal.channels[i], e);
  }
  return g;
}

ChannelErrors channel_errors(const RedundantBlockConfig& c, std::size_t i) {
  ChannelErrors e = c.channel;
  if (c.range_override_mps2[i] > 0) e.range = c.range_override_mps2[i];
  return e;
}

template <std::size_t... I>
std::array<ChannelErrorModel, sizeof...(I)> make_channels(const RedundantBlockConfig& c, Rng& init,
                                                          std::string_view name,
                                                          std::index_sequence<I...>) {
  // Braced init evaluates in order: channel 1 draws first.
  return {ChannelErrorModel(channel_errors(c, I), init, name)...};
}

}  // namespace

ChannelErrors reference_redundant_channel_errors() {
  return ChannelErrors{.bias = 0,
                       .bias_std = 5 * kMicroG,
                       .instability_std = 0,
                       .instability_tau_s = 100,
                       .scale_factor = 0,
                       .noise_density = 25 * kMicroG,
                       .range = 8 * kG0,
                       .bits = 20,
                       .odr_hz = 1000};
}

void validate(const RedundantBlockConfig& c, std::string_view name) {
  validate(c.nominal, std::string(name) + ".nominal");
  check::non_negative(c.placement_error_rel, name, "placement_error_rel");
  check::non_negative(c.placement_error_m, name, "placement_error_m");
  check::non_negative(c.axis_error_rad, name, "axis_error_rad");
  for (std::size_t i = 0; i < c.fixed_errors.size(); ++i) {
    const std::string field = "fixed_errors[" + std::to_string(i) + "]";
    check::finite(c.fixed_errors[i].drho_m, name, field + ".drho_m");
    check::finite(c.fixed_errors[i].dlambda_rad, name, field + ".dlambda_rad");
    check::finite(c.fixed_errors[i].dmu_rad, name, field + ".dmu_rad");
  }
  validate(c.channel, std::string(name) + ".channel");
  for (std::size_t i = 0; i < c.range_override_mps2.size(); ++i) {
    const std::string field = "range_override_mps2[" + std::to_string(i) + "]";
    check::non_negative(c.range_override_mps2[i], name, field);
    validate(channel_errors(c, i), std::string(name) + "." + field);
  }
}

RedundantBlockModel::RedundantBlockModel(const RedundantBlockConfig& config, Rng& geometry_rng,
                                         Rng& channel_init, std::string_view name)
    : nominal_(validated(config, name).nominal),
      true_(draw_true_geometry(config, geometry_rng)),
      channels_(make_channels(config, channel_init, std::string(name) + ".channel",
                              std::make_index_sequence<sensing::kRedundantChannels>{})) {}

}  // namespace hins::sim
