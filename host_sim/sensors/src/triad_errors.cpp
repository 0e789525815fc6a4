#include "hins/sim/triad_errors.hpp"

#include <numbers>
#include <string>

#include "config_check.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kG0 = 9.80665;  // standard gravity: the unit of datasheet "g" and "µg"
constexpr double kMicroG = 1e-6 * kG0;

const TriadErrors& validated(const TriadErrors& e, std::string_view name) {
  validate(e, name);
  return e;
}

}  // namespace

ChannelErrors TriadErrors::axis(int i) const {
  return ChannelErrors{.bias = bias[i],
                       .bias_std = bias_std[i],
                       .instability_std = instability_std,
                       .instability_tau_s = instability_tau_s,
                       .scale_factor = scale_factor[i],
                       .noise_density = noise_density,
                       .range = range,
                       .bits = bits,
                       .odr_hz = odr_hz};
}

GyroErrors::GyroErrors() {
  instability_std = 5.0 * kDegPerHour;
  instability_tau_s = 100;
  scale_factor = Eigen::Vector3d(1e-3, 0, 0);  // the seed scenario's x-gyro scale-factor error
  noise_density = 0.0028 * kDeg;
  range = 2000 * kDeg;
  bits = 16;
  odr_hz = 1000;
}

AccelErrors::AccelErrors() {
  instability_std = 50 * kMicroG;
  instability_tau_s = 100;
  noise_density = 70 * kMicroG;
  range = 16 * kG0;
  bits = 16;
  odr_hz = 1000;
}

void validate(const TriadErrors& e, std::string_view name) {
  check::finite(e.bias, name, "bias");
  check::non_negative(e.bias_std, name, "bias_std");
  check::finite(e.scale_factor, name, "scale_factor");
  if (!e.misalignment.allFinite() || e.misalignment.diagonal().cwiseAbs().maxCoeff() != 0)
    check::fail(name, "misalignment", "(matrix)", "finite with a zero diagonal");
  for (int i = 0; i < 3; ++i) validate(e.axis(i), name);
}

TriadErrorModel::TriadErrorModel(const TriadErrors& errors, Rng& init, std::string_view name)
    : alignment_(Eigen::Matrix3d::Identity() + validated(errors, name).misalignment),
      axes_{ChannelErrorModel(errors.axis(0), init, name),
            ChannelErrorModel(errors.axis(1), init, name),
            ChannelErrorModel(errors.axis(2), init, name)} {}

TriadSample TriadErrorModel::apply(const Eigen::Vector3d& true_value, double dt_s, Rng& rng) {
  const Eigen::Vector3d aligned = alignment_ * true_value;
  TriadSample out;
  for (int i = 0; i < 3; ++i) {
    const ChannelSample s = axes_[i].apply(aligned[i], dt_s, rng);
    out.value[i] = s.value;
    if (s.saturated) out.saturated_axes = static_cast<std::uint8_t>(out.saturated_axes | (1u << i));
  }
  return out;
}

Eigen::Vector3d TriadErrorModel::bias() const {
  return {axes_[0].bias(), axes_[1].bias(), axes_[2].bias()};
}

}  // namespace hins::sim
