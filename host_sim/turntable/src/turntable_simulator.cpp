#include "hins/sim/turntable_simulator.hpp"

#include <cmath>
#include <numbers>

#include "hins/calib/axis_tilt.hpp"
#include "hins/sim/accelerometer_at_point.hpp"
#include "hins/sim/gimbal_truth_kinematics.hpp"
#include "hins/sim/truth/interval_quadrature.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

template <class Triad>
Triad drawn(Triad e, double scale_std, double misalignment_std, Rng& rng) {
  for (int i = 0; i < 3; ++i) e.scale_factor[i] += scale_std * rng.normal();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) e.misalignment(i, j) += misalignment_std * rng.normal();
  return e;
}

// The tilts of a true axis relative to the nominal one: the inverse of tilted_axis.
void set_axis(calib::ParamVector& x, const Eigen::Vector3d& e_nominal, const Eigen::Vector3d& e_true) {
  const calib::AxisTiltFrame f = calib::axis_tilt_frame(e_nominal);
  x[calib::kDlambda] = std::asin(-e_true.dot(f.u));
  x[calib::kDmu] = std::atan2(e_true.dot(f.w), e_true.dot(e_nominal));
}

// A triad axis out_i = (1 + sf_i)·((I + M)·in)_i + b_i as a channel: gain·e* with e* a unit axis.
calib::ChannelCalibration triad_axis_truth(const TriadErrors& e, int i, double bias, const Eigen::Vector3d& position) {
  const Eigen::Matrix3d aligned = Eigen::Matrix3d::Identity() + e.misalignment;
  const Eigen::Vector3d v = (1.0 + e.scale_factor[i]) * aligned.row(i).transpose();
  calib::ChannelCalibration c;
  c.value.head<3>() = position;
  set_axis(c.value, Eigen::Vector3d::Unit(i), v.normalized());
  c.value[calib::kBias] = bias;
  c.value[calib::kScale] = v.norm() - 1.0;
  c.estimated = calib::kAllParams;
  return c;
}

double quantised(double v, double step) { return step > 0 ? step * std::round(v / step) : v; }

}  // namespace

TurntableSimulator::TurntableSimulator(const TurntableSetup& setup)
    : setup_(setup),
      site_{setup.table.lat_rad, setup.table.gravity_mps2},
      true_offset_b_m_(setup.table.offset_b_m + setup.table.offset_error_b_m),
      geometry_rng_(substream(setup.seed, SensorStream::kRedundantGeometry)),
      channel_rng_(substream(setup.seed, SensorStream::kRedundantChannels)),
      gyro_rng_(substream(setup.seed, SensorStream::kGyro)),
      accel_rng_(substream(setup.seed, SensorStream::kAccel)),
      draw_rng_(substream(setup.seed, SensorStream::kTurntableModule)),
      encoder_rng_(substream(setup.seed, SensorStream::kTurntableEncoders)),
      temperature_rng_(substream(setup.seed, SensorStream::kTurntableTemperature)),
      block_(setup.module.block, geometry_rng_, channel_rng_, "module"),
      gyro_errors_(drawn(setup.imu.gyro, setup.imu.gyro_scale_std, setup.imu.gyro_misalignment_std_rad, draw_rng_)),
      accel_errors_(drawn(setup.imu.accel, setup.imu.accel_scale_std, setup.imu.accel_misalignment_std_rad, draw_rng_)),
      gyro_(gyro_errors_, gyro_rng_, "imu.gyro"),
      accel_(accel_errors_, accel_rng_, "imu.accel") {
  for (int i = 0; i < sensing::kRedundantChannels; ++i) {
    scale_[i] = setup.module.scale_std * draw_rng_.normal();
    temp_coeff_[i] = setup.module.temp_coeff_std_mps2_per_k * draw_rng_.normal();
  }
  truth_.reference_temp_c = setup.estimator.reference_temp_c;
  truth_.expansion_per_k = setup.module.expansion_per_k;
  truth_.has_imu = setup.imu.enabled;
  for (int i = 0; i < sensing::kRedundantChannels; ++i) {
    const RedundantChannel& n = block_.nominal_geometry().channels[i];
    const RedundantChannel& t = block_.true_geometry().channels[i];
    calib::ChannelCalibration& c = truth_.channels[i];
    c.value.head<3>() = t.rho_b_m - n.rho_b_m;
    set_axis(c.value, n.e_b, t.e_b);
    c.value[calib::kBias] = block_.bias_mps2(i);
    c.value[calib::kScale] = scale_[i];
    c.value[calib::kTempCoeff] = temp_coeff_[i];
    c.estimated = calib::kAllParams;
  }
  if (setup.imu.enabled)
    for (int a = 0; a < 3; ++a) {
      truth_.channels[calib::kFirstGyro + a] = triad_axis_truth(gyro_errors_, a, gyro_.bias()[a], Eigen::Vector3d::Zero());
      truth_.channels[calib::kFirstImuAccel + a] =
          triad_axis_truth(accel_errors_, a, accel_.bias()[a], accel_errors_.position_b_m);
    }
  calib::seal(truth_);
}

TurntableRecord TurntableSimulator::sample(std::int64_t k) {
  static const truth::UnitQuadrature quadrature = truth::composite_gauss_legendre3(2);
  const double dt = 1.0 / setup_.table.sample_rate_hz;
  const double t_end = static_cast<double>(k) * dt;
  const double dtemp = setup_.temperature.at(t_end - 0.5 * dt) - setup_.estimator.reference_temp_c;
  const double grow = 1.0 + setup_.module.expansion_per_k * dtemp;
  const RedundantGeometry& g = block_.true_geometry();

  std::array<double, sensing::kRedundantChannels> a{};
  Eigen::Vector3d rate = Eigen::Vector3d::Zero(), force = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < quadrature.nodes.size(); ++n) {
    const double t = t_end - dt + quadrature.nodes[n] * dt;
    const calib::ModuleKinematics m = gimbal_truth_kinematics(setup_.program.at(t), site_, true_offset_b_m_);
    const double w = quadrature.weights[n];
    for (int i = 0; i < sensing::kRedundantChannels; ++i)
      a[i] += w * specific_force_along(g.channels[i].rho_b_m * grow, g.channels[i].e_b, m.f_O_b_mps2,
                                       m.omega_ib_b_radps, m.domega_ib_b_radps2);
    rate += w * m.omega_ib_b_radps;
    force += w * specific_force_at(accel_errors_.position_b_m * grow, m.f_O_b_mps2, m.omega_ib_b_radps,
                                   m.domega_ib_b_radps2);
  }

  TurntableRecord r;
  r.t_s = t_end;
  for (int i = 0; i < sensing::kRedundantChannels; ++i)
    r.a_mps2[i] = block_.apply(i, (1.0 + scale_[i]) * (a[i] + temp_coeff_[i] * dtemp), dt, channel_rng_).value;
  if (setup_.imu.enabled) {
    r.has_imu = true;
    const Eigen::Vector3d gyro = gyro_.apply(rate, dt, gyro_rng_).value;
    const Eigen::Vector3d acc = accel_.apply(force, dt, accel_rng_).value;
    for (int i = 0; i < 3; ++i) {
      r.gyro_radps[i] = gyro[i];
      r.acc_mps2[i] = acc[i];
    }
  }
  const calib::TableMotion truth = setup_.program.at(t_end);
  const EncoderErrors& e = setup_.table.encoder;
  for (int i = 0; i < 3; ++i) {
    const double angle = (1.0 + e.angle_scale[i]) * truth.angle_rad[i] + e.angle_zero_rad[i] +
                         e.angle_noise_rad * encoder_rng_.normal();
    r.angle_deg[i] = quantised(angle, e.angle_resolution_rad) / kDeg;
    r.rate_dps[i] = ((1.0 + e.rate_scale[i]) * truth.rate_radps[i] + e.rate_noise_radps * encoder_rng_.normal()) / kDeg;
  }
  r.temp_c = setup_.temperature.at(t_end) + setup_.temperature.sensor_noise_c * temperature_rng_.normal();
  return r;
}

std::vector<TurntableRecord> TurntableSimulator::record() {
  const auto n = static_cast<std::int64_t>(std::llround(setup_.program.duration_s * setup_.table.sample_rate_hz));
  std::vector<TurntableRecord> out;
  out.reserve(static_cast<std::size_t>(n + 1));
  for (std::int64_t k = 0; k <= n; ++k) out.push_back(sample(k));
  return out;
}

}  // namespace hins::sim
