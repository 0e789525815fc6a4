#pragma once
// The last kHistoryCapacity cycles of what the extremum fit needs: the lateral samples and the
// navigation solution's lift phase at each cycle end, "raw" (every correction already applied to
// the attitude taken out again, so the phase has no jumps and a fit window may straddle a
// correction). Fixed-size ring, indexed by the cycle count.
#include <array>
#include <cstdint>

namespace hins::roll {

enum class LateralAxis : std::uint8_t { y = 0, z = 1 };
const char* to_string(LateralAxis a);  // "y", "z"

inline constexpr int kMinHalfWindow = 4;
inline constexpr int kMaxHalfWindow = 96;
// A window of 2·96 + 1 samples, its predecessor, and up to a revolution of detection delay.
inline constexpr int kHistoryCapacity = 320;

struct HistoryEntry {
  std::int64_t t_us = 0, dt_us = 0;  // the interval (t_us - dt_us, t_us]
  double phase_rad = 0;              // raw lift phase at t_us, unwrapped
  std::array<double, 2> f_mps2{};    // lateral specific force, interval averages (LateralAxis order)
  std::array<bool, 2> usable{};      // valid and not saturated
  bool expected_lift_settled = true; // RollInputs::expected_lift_settled (in usable's padding)
  double spin_rate_radps = 0;
  double expected_lift_mps2 = 0;     // |f_⊥| the navigation solution expects
};

class LateralHistory {
 public:
  void clear() { count_ = 0; }
  // Appends the next cycle and returns its index (0, 1, 2, ...).
  std::int64_t push(const HistoryEntry& e);
  std::int64_t newest() const { return count_ - 1; }   // -1 when empty
  std::int64_t oldest() const { return count_ > kHistoryCapacity ? count_ - kHistoryCapacity : 0; }
  bool holds(std::int64_t i) const { return i >= oldest() && i <= newest(); }
  const HistoryEntry& at(std::int64_t i) const { return ring_[static_cast<std::size_t>(i % kHistoryCapacity)]; }

  // Raw phase at time t_us (µs, fractional), linear between the cycle ends that bracket it,
  // searched from cycle hint. false when t_us is outside the history or spans a gap.
  bool phase_at(double t_us, std::int64_t hint, double& phase_rad) const;
  // The time at which the raw phase passes phase_rad, searched outwards from cycle hint over at
  // most max_cycles cycles either side. false when not bracketed there.
  bool time_at_phase(double phase_rad, std::int64_t hint, int max_cycles, double& t_us) const;

 private:
  std::array<HistoryEntry, kHistoryCapacity> ring_{};
  std::int64_t count_ = 0;
};

}  // namespace hins::roll
