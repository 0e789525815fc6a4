#pragma once
// The corrected channel's recent states, one per cycle, so that a fix is compared with the
// navigation state at its time of validity rather than at its (later) arrival: at 400 m/s every
// 10 ms of latency is 4 m, and at 360 deg/s the lever arm turns by 3.6 deg.
#include <array>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "hins/nav/nav_state.hpp"

namespace hins::fusion {

struct NavSnapshot {
  std::int64_t t_us = 0;  // end of the cycle's interval, firmware clock
  nav::NavState state;
  Eigen::Vector3d omega_ib_b_radps = Eigen::Vector3d::Zero();  // mean rate over the interval ending at t_us
};

class NavHistory {
 public:
  static constexpr int kCapacity = 64;  // 640 ms at 100 Hz: covers any receiver latency seen in practice

  void clear() { size_ = 0; }
  // Appends; the oldest snapshot drops out when full. Times must increase.
  void push(const NavSnapshot& s);
  int size() const { return size_; }
  // i = 0 is the oldest.
  NavSnapshot& operator[](int i) { return buf_[static_cast<std::size_t>((head_ + i) % kCapacity)]; }
  const NavSnapshot& operator[](int i) const { return buf_[static_cast<std::size_t>((head_ + i) % kCapacity)]; }
  // The state at t_us, linear between the neighbouring snapshots (attitude by slerp), the rate of
  // the interval containing t_us. False when t_us is outside [oldest, newest].
  bool at(std::int64_t t_us, NavSnapshot& out) const;

 private:
  std::array<NavSnapshot, kCapacity> buf_{};
  int head_ = 0;  // index of the oldest
  int size_ = 0;
};

}  // namespace hins::fusion
