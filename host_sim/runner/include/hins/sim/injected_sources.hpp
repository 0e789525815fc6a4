#pragma once
// Seam (b): exact SI samples injected right after the driver layer. The runner places each
// cycle's inputs here before the cycle runs (outside the firmware's zero-allocation loop);
// the firmware reads them through the same interfaces the drivers implement.
#include <array>
#include <cstddef>
#include <vector>

#include "hins/sensing/aiding_samples.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::sim {

class InjectedSampleSource final : public sensing::CycleSampleSource {
 public:
  // The samples of cycles whose ticks went unserved wait here, as a board's FIFOs hold them,
  // up to kBacklog cycles (the oldest is dropped beyond that).
  static constexpr std::size_t kBacklog = 64;
  void set(const sensing::CycleSample& s) {
    if (count_ == kBacklog) pop();
    ring_[(first_ + count_) % kBacklog] = s;
    ++count_;
  }
  void clear() { first_ = count_ = 0; }
  bool read(std::int64_t cycle_end_us, sensing::CycleSample& out) override {
    while (count_ > 0 && ring_[first_].t_us < cycle_end_us) pop();  // no longer asked for
    if (count_ == 0 || ring_[first_].t_us != cycle_end_us) return false;
    out = ring_[first_];
    pop();
    return true;
  }

 private:
  void pop() {
    first_ = (first_ + 1) % kBacklog;
    --count_;
  }
  std::array<sensing::CycleSample, kBacklog> ring_{};
  std::size_t first_ = 0, count_ = 0;
};

// Items that reach the firmware at a known cycle (t_rx); the firmware drains them by polling.
template <class Item, class Interface>
class InjectedQueue final : public Interface {
 public:
  explicit InjectedQueue(std::size_t capacity = 16) { items_.reserve(capacity); }
  // Called by the runner before each cycle; clear() keeps the capacity (no allocation in the loop).
  void clear() { items_.clear(); next_ = 0; }
  void push(const Item& item) { items_.push_back(item); }
  bool poll(std::int64_t, Item& out) override {
    if (next_ >= items_.size()) return false;
    out = items_[next_++];
    return true;
  }

 private:
  std::vector<Item> items_;
  std::size_t next_ = 0;
};

using InjectedGnssSource = InjectedQueue<sensing::GnssFix, sensing::GnssFixSource>;
using InjectedAltSource = InjectedQueue<sensing::AltSample, sensing::AltSource>;

}  // namespace hins::sim
