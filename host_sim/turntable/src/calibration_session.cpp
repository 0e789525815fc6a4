#include "hins/sim/calibration_session.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "hins/sim/turntable_reference.hpp"

namespace hins::sim {
namespace {

std::string short_number(double v) {
  std::ostringstream s;
  s.precision(2);
  s << std::scientific << v;
  return s.str();
}

std::string qualified(int channel, int p) {
  return std::string(calib::channel_name(channel)) + "." + calib::param_name(p);
}

}  // namespace

const char* param_unit(int channel, int p) {
  const bool gyro = channel >= calib::kFirstGyro && channel < calib::kFirstImuAccel;
  switch (p) {
    case calib::kDrhoX: case calib::kDrhoY: case calib::kDrhoZ: return "m";
    case calib::kDlambda: case calib::kDmu: return "rad";
    case calib::kBias: return gyro ? "rad/s" : "m/s²";
    case calib::kScale: return "1";
    case calib::kTempCoeff: return gyro ? "rad/s/K" : "m/s²/K";
  }
  return "?";
}

calib::ModuleCalibratorConfig calibrator_config(const TurntableSetup& s) {
  calib::ModuleCalibratorConfig c;
  for (int i = 0; i < calib::kRedundant; ++i)
    c.redundant[i] = {s.module.block.nominal.channels[i].rho_b_m, s.module.block.nominal.channels[i].e_b};
  c.imu = s.estimator.imu;
  c.redundant_params = s.estimator.redundant_params;
  c.gyro_params = s.estimator.gyro_params;
  c.accel_params = s.estimator.accel_params;
  c.expansion_per_k = s.estimator.expansion_per_k;
  c.reference_temp_c = s.estimator.reference_temp_c;
  return c;
}

std::string CalibrationOutcome::failure() const {
  if (failed_channel < 0) return "";
  if (status == calib::SolveStatus::kTooFewSamples)
    return std::string("channel ") + calib::channel_name(failed_channel) + ": too few samples for its parameters";
  return std::string("channel ") + calib::channel_name(failed_channel) + ": the data do not separate " +
         qualified(failed_channel, weakest_param) + " from the other parameters";
}

CalibrationOutcome calibrate_records(const TurntableSetup& setup, const std::vector<TurntableRecord>& records,
                                     bool keep_history) {
  auto cal = std::make_unique<calib::ModuleCalibrator>(calibrator_config(setup));
  CalibrationOutcome out;
  const double period = setup.estimator.report_period_s;
  const double t0 = records.empty() ? 0.0 : records.front().t_s;
  long next_report = 1;
  const auto report = [&](double t) {
    calib::SolveStatus status;
    cal->solve(status);
    for (int c = 0; c < cal->channel_count(); ++c) {
      const calib::ChannelEstimator& ch = cal->channel(c);
      if (ch.weakest_param() >= 0 || ch.samples() <= calib::kParamCount) continue;  // not solved yet
      out.history.push_back({t, c, ch.estimate(), ch.stddev()});
    }
  };
  for (std::size_t k = 1; k < records.size(); ++k) {
    cal->add(reference_sample(records[k - 1], records[k], setup.table));
    const double elapsed = records[k].t_s - t0;
    if (keep_history && elapsed >= next_report * period * (1 - 1e-12)) {
      report(elapsed);
      next_report = static_cast<long>(std::floor(elapsed / period * (1 + 1e-12))) + 1;
    }
  }
  calib::SolveStatus status;
  out.failed_channel = cal->solve(status);
  out.status = status;
  if (out.failed_channel >= 0) {
    out.weakest_param = cal->channel(out.failed_channel).weakest_param();
    return out;
  }
  out.result = cal->result();
  return out;
}

ProgramObservability assess_program(const TurntableSetup& setup) {
  auto cal = std::make_unique<calib::ModuleCalibrator>(calibrator_config(setup));
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double dt = 1.0 / setup.table.sample_rate_hz;
  const auto n = static_cast<long>(std::llround(setup.program.duration_s * setup.table.sample_rate_hz));
  TurntableRecord previous, current;
  const auto ideal = [&](long k, TurntableRecord& r) {
    r.t_s = static_cast<double>(k) * dt;
    const calib::TableMotion m = setup.program.at(r.t_s);
    for (int a = 0; a < 3; ++a) {
      r.angle_deg[a] = m.angle_rad[a] / kDeg;
      r.rate_dps[a] = m.rate_radps[a] / kDeg;
    }
    r.temp_c = setup.temperature.at(r.t_s);
  };
  ideal(0, previous);
  for (long k = 1; k <= n; ++k) {
    ideal(k, current);
    cal->add(reference_sample(previous, current, setup.table));
    previous = current;
  }
  ProgramObservability out;
  out.channels = cal->channel_count();
  int unseen = 0;
  std::string first, list;
  for (int c = 0; c < out.channels; ++c) {
    out.reports[c] = cal->observability(c, channel_noise_sd(setup, c), setup.estimator.prior,
                                        setup.estimator.seen_fraction);
    for (int p = 0; p < calib::kParamCount; ++p) {
      if (!(out.reports[c].unseen & calib::param_bit(p))) continue;
      const bool gyro = cal->is_gyro(c);
      const double prior = (gyro ? setup.estimator.prior.gyro : setup.estimator.prior.accelerometer)[p];
      if (unseen++ == 0)
        first = qualified(c, p) + " (it would be known to ±" + short_number(out.reports[c].posterior_sd[p]) + " " +
                param_unit(c, p) + " of its a-priori ±" + short_number(prior) + " " + param_unit(c, p) + ")";
      list += ' ';
      list += qualified(c, p);
    }
  }
  if (unseen > 0)
    out.refusal = "program '" + setup.program.name + "' cannot see " + std::to_string(unseen) +
                  (unseen == 1 ? " parameter: " : " parameters, first ") + first + "; unseen:" + list;
  return out;
}

}  // namespace hins::sim
