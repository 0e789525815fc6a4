#include "hins/fusion/corrected_channel.hpp"

#include <cmath>

namespace hins::fusion {

FusionConfigCheck CorrectedChannel::start(const nav::NavState& s, std::int64_t t_us, const FusionConfig& cfg) {
  running_ = false;
  comp_ = ImuCompensation{};
  ins_.reset(s);
  const FusionConfigCheck c = filter_.reset(s, t_us, cfg);
  running_ = c.ok;
  return c;
}

void CorrectedChannel::step(const nav::ImuIncrement& raw, std::int64_t t_us) {
  if (!running_) return;
  nav::ImuIncrement inc = raw;
  // The fed-back biases are the estimate of a Gauss-Markov process, which forgets itself with
  // its correlation time: so must the compensation, or the residual's model (mean zero) is wrong.
  if (raw.dt_s > 0) {
    const FusionConfig& c = filter_.config();
    comp_.gyro_bias_radps *= std::exp(-raw.dt_s / c.gyro_bias_tau_s);
    comp_.accel_bias_mps2 *= std::exp(-raw.dt_s / c.accel_bias_tau_s);
  }
  comp_.compensate(inc);
  ins_.update(inc);
  filter_.propagate(ins_.state(), inc, t_us);
}

UpdateResult CorrectedChannel::fuse(const sensing::GnssFix& fix) {
  if (!running_) return UpdateResult{FixError::not_initialised, 0, {}, {}};
  const UpdateResult r = filter_.update(fix);
  filter_.apply_corrections(ins_.mutable_state(), comp_);
  return r;
}

}  // namespace hins::fusion
