#pragma once
// A lock-free single-producer single-consumer ring of N fixed-size slots (N a power of two):
// the 100 Hz thread writes a slot and publishes it with one release store, the recorder's
// writer thread reads it after an acquire load. Neither side ever waits or allocates; a full
// ring refuses the push (the producer counts it), it never overwrites what the writer has not
// taken yet.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace hins::platform {

template <typename T, std::size_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "N must be a power of two");

 public:
  // Producer: the slot to fill, or nullptr when full. publish() makes it visible.
  T* claim() {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) return nullptr;
    return &slots_[head & (N - 1)];
  }
  void publish() { head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  bool push(const T& v) {
    T* s = claim();
    if (s == nullptr) return false;
    *s = v;
    publish();
    return true;
  }

  // Consumer: the oldest published slot, or nullptr when empty. release() frees it.
  const T* peek() const {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return nullptr;
    return &slots_[tail & (N - 1)];
  }
  void release() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

  std::size_t size() const { return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire); }
  static constexpr std::size_t capacity() { return N; }

 private:
  std::array<T, N> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace hins::platform
