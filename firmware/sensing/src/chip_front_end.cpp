#include "hins/sensing/chip_front_end.hpp"

namespace hins::sensing {

namespace {
double max_of(double a, double b) { return a > b ? a : b; }
double min_of(double a, double b) { return a < b ? a : b; }
}  // namespace

ChipFrontEnd::ChipFrontEnd(int axes, const ChipTiming& timing)
    : axes_(axes < kMaxAxes ? axes : kMaxAxes),
      timing_(timing),
      timeline_(timing.nominal_period_us),
      edges_(timing.watermark) {}

void ChipFrontEnd::restart(std::int64_t t_us) {
  timeline_.reset();
  edges_.restart(t_us);
  first_ = 0;
  size_ = 0;
  total_read_ = 0;
  read_started_us_ = t_us;
  recent_marks_.fill(-1);
  last_settled_checked_ = -1;
  stuck_run_ = 0;
}

void ChipFrontEnd::begin_read(std::int64_t t_us) { read_started_us_ = t_us; }

void ChipFrontEnd::push(const double* values, std::uint8_t saturated_axes) {
  Sample s{total_read_, {}, saturated_axes};
  for (int k = 0; k < axes_; ++k) s.value[k] = values[k];
  if (size_ > 0) {
    const Sample& newest = at(size_ - 1);
    bool same = true;
    for (int k = 0; k < axes_; ++k) same = same && newest.value[k] == s.value[k];
    stuck_run_ = same ? stuck_run_ + 1 : 0;
  }
  if (size_ == kCapacity) {
    first_ = (first_ + 1) % kCapacity;
    --size_;
  }
  ring_[(first_ + size_) % kCapacity] = s;
  ++size_;
  ++total_read_;
}

void ChipFrontEnd::end_read() { edges_.drained(read_started_us_, total_read_); }

void ChipFrontEnd::edge(std::int64_t t_us) {
  const std::int64_t index = edges_.index_of(t_us);
  if (index < 0 || index <= recent_marks_[0]) return;  // before the restart, or seen already
  if (timeline_.add(index, t_us) == SampleTimeline::Mark::restarted) ++timeline_restarts_;
  for (int k = kRecentMarks - 1; k > 0; --k) recent_marks_[k] = recent_marks_[k - 1];
  recent_marks_[0] = index;
}

void ChipFrontEnd::finish_cycle() {
  const std::int64_t expected = edges_.settled_index();
  if (expected < 0 || expected == last_settled_checked_) return;
  last_settled_checked_ = expected;
  bool seen = false;
  for (std::int64_t m : recent_marks_) seen = seen || m == expected;
  if (!seen) ++missing_edges_;
}

// The sample's local slope per µs, from its neighbours (central where both exist). Used only
// for the parts of a sample's interval that a window boundary cuts off, and for extrapolation.
double ChipFrontEnd::slope(int i, int axis, double period_us) const {
  const bool has_prev = i > 0, has_next = i + 1 < size_;
  if (has_prev && has_next) return (at(i + 1).value[axis] - at(i - 1).value[axis]) / (2.0 * period_us);
  if (has_prev) return (at(i).value[axis] - at(i - 1).value[axis]) / period_us;
  if (has_next) return (at(i + 1).value[axis] - at(i).value[axis]) / period_us;
  return 0.0;
}

bool ChipFrontEnd::average(std::int64_t from_us, std::int64_t to_us, double* out, WindowQuality& q) const {
  q = WindowQuality{};
  if (!timeline_.locked() || size_ == 0 || to_us <= from_us) return false;
  const double a = static_cast<double>(from_us), b = static_cast<double>(to_us);
  const double period = timeline_.period_us();
  const double delay = timing_.group_delay_samples * period;
  std::array<double, kMaxAxes> integral{};
  // ∫ over [lo, hi] ∩ (a, b] of sample i's local line value + slope·(τ − centre).
  auto integrate = [&](int i, double centre, double lo, double hi) {
    const double l = max_of(lo, a), h = min_of(hi, b);
    if (h <= l) return 0.0;
    const double offset = 0.5 * (l + h) - centre;
    for (int k = 0; k < axes_; ++k) integral[k] += (h - l) * (at(i).value[k] + slope(i, k, period) * offset);
    q.saturated_axes = static_cast<std::uint8_t>(q.saturated_axes | at(i).saturated_axes);
    return h - l;
  };
  const double first_centre = timeline_.time_us(at(0).index) - delay;
  const double last_centre = timeline_.time_us(at(size_ - 1).index) - delay;
  const double first_lo = first_centre - 0.5 * period, last_hi = last_centre + 0.5 * period;
  q.extrapolated_us += integrate(0, first_centre, a, first_lo);
  for (int i = 0; i < size_; ++i) {
    const double centre = timeline_.time_us(at(i).index) - delay;
    integrate(i, centre, centre - 0.5 * period, centre + 0.5 * period);
  }
  q.extrapolated_us += integrate(size_ - 1, last_centre, last_hi, b);
  for (int k = 0; k < axes_; ++k) out[k] = integral[k] / (b - a);
  return true;
}

}  // namespace hins::sensing
