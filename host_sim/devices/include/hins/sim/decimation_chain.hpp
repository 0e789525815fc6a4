#pragma once
// A chip's digital signal path, in the model: each output sample is the average of the input
// over the chip's own sample interval (the decimator), then a short linear-phase FIR low-pass
// over those averages. Group delay from input to output, in samples: 1/2 + (taps − 1)/2. It
// stands in for the datasheet chain with the datasheet's delay; the drivers compensate that
// delay, the models produce it.
#include <array>
#include <vector>

namespace hins::sim {

class DecimationChain {
 public:
  static constexpr int kMaxAxes = 6;
  using Values = std::array<double, kMaxAxes>;
  explicit DecimationChain(std::vector<double> taps) : taps_(std::move(taps)), history_(taps_.size()) {}

  double group_delay_samples() const { return 0.5 + 0.5 * static_cast<double>(taps_.size() - 1); }
  // Restart after power-up: the history holds the first average, no zeros.
  void reset() { filled_ = false; }
  Values push(const Values& interval_average) {
    if (!filled_) {
      for (Values& h : history_) h = interval_average;
      filled_ = true;
    }
    for (std::size_t i = history_.size() - 1; i > 0; --i) history_[i] = history_[i - 1];
    history_[0] = interval_average;
    Values y{};
    for (std::size_t i = 0; i < taps_.size(); ++i)
      for (int k = 0; k < kMaxAxes; ++k) y[k] += taps_[i] * history_[i][k];
    return y;
  }

 private:
  std::vector<double> taps_;
  std::vector<Values> history_;
  bool filled_ = false;
};

// Average of f over [t0, t1] by 3-point Gauss-Legendre (exact to degree 5: at 1 ms intervals
// and motions of a few Hz the error is below 1e-12 relative).
template <class F>
DecimationChain::Values interval_average(const F& f, double t0, double t1) {
  constexpr double kNode = 0.7745966692414834;  // sqrt(3/5)
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  const DecimationChain::Values a = f(mid - half * kNode), b = f(mid), c = f(mid + half * kNode);
  DecimationChain::Values out{};
  for (int k = 0; k < DecimationChain::kMaxAxes; ++k) out[k] = (5.0 * a[k] + 8.0 * b[k] + 5.0 * c[k]) / 18.0;
  return out;
}

// The decimator's input integral over the current sample interval, accumulated whenever the
// model catches up and not only at the sample's tick: a chip integrates continuously, and the
// model must never evaluate its stimulus before the time it last caught up to. The truth
// generator knows only its latest cycle; a sample interval straddling a cycle boundary
// evaluated in one piece at its tick read the truth clamped at the boundary (up to 0.006 m/s²,
// 38 LSB, on the arm chips at 360 deg/s, like a 40 µs timing error).
class RunningIntegral {
 public:
  using Values = DecimationChain::Values;
  explicit RunningIntegral(double t_s) : start_s_(t_s), to_s_(t_s) {}
  // Integrates f from where the last call stopped up to t_s (nothing if t_s is not later).
  template <class F>
  void integrate_to(const F& f, double t_s) {
    if (t_s <= to_s_) return;
    const Values avg = interval_average(f, to_s_, t_s);
    for (int k = 0; k < DecimationChain::kMaxAxes; ++k) sum_[k] += avg[k] * (t_s - to_s_);
    to_s_ = t_s;
  }
  // The average since the last take (the sample interval ending where integration stopped);
  // the next interval starts there.
  Values take() {
    Values avg{};
    for (int k = 0; k < DecimationChain::kMaxAxes; ++k) avg[k] = sum_[k] / (to_s_ - start_s_);
    sum_ = {};
    start_s_ = to_s_;
    return avg;
  }

 private:
  double start_s_, to_s_;
  Values sum_{};
};

}  // namespace hins::sim
