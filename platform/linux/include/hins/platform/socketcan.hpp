#pragma once
// hal::CanBus on a SocketCAN raw socket (can0 on an MCP2515 / MCP251xFD). Receive filters are
// the kernel's (CAN_RAW_FILTER); error frames are subscribed to (CAN_RAW_ERR_FILTER) and
// decoded into the controller state (error counters, error-passive, bus-off) by CanStateDecoder,
// which is plain logic over the frame layout so that it is tested without a CAN socket. Sending
// never blocks the cycle: a full transmit queue (EAGAIN / ENOBUFS) drops the frame, counted in
// tx_dropped, Status::busy. Bus-off: sends answer bus_off, and after restart_ms the backend
// asks the kernel to restart the controller (rtnetlink IFLA_CAN_RESTART; with the interface's
// own restart-ms the kernel does it and this request is refused harmlessly). The controller's
// "restarted" error frame clears the state.
#include <cstdint>
#include <string>
#include <vector>

#include "hins/hal/can.hpp"
#include "hins/platform/linux_clock.hpp"

namespace hins::platform {

// struct can_frame's content (linux/can.h): can_id with the EFF/RTR/ERR flags in its top bits.
struct RawCanFrame {
  std::uint32_t can_id = 0;
  std::uint8_t len = 0;
  std::uint8_t data[8] = {};
};

struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;   // bits of the identifier that must match
  bool extended = false;
};

enum class RawKind : std::uint8_t { data, remote, error };

class CanStateDecoder {
 public:
  // Classifies one received frame; a data frame is converted into out (its time left to the
  // caller), an error frame updates the state.
  RawKind take(const RawCanFrame& f, hal::CanFrame& out);
  const hal::CanErrorCounters& counters() const { return c_; }
  hal::CanErrorCounters& counters() { return c_; }
  std::uint32_t error_frames() const { return error_frames_; }
  std::uint32_t restarts() const { return restarts_; }
  std::uint32_t bus_offs() const { return bus_offs_; }

  // hal frame → raw frame (false for an invalid one: dlc > 8, id out of range).
  static bool to_raw(const hal::CanFrame& in, RawCanFrame& out);

 private:
  hal::CanErrorCounters c_;
  std::uint32_t error_frames_ = 0;
  std::uint32_t restarts_ = 0;
  std::uint32_t bus_offs_ = 0;
};

// What a write() of one frame to the raw socket means for the cycle: written; the transmit queue
// full (EAGAIN, ENOBUFS: the frame is dropped, never waited for); the interface down (bus-off
// with the kernel's own restart, or `ip link set down`); anything else an I/O error. error is
// errno after a failed or short write.
hal::Status send_status(bool written, int error);

// When to ask the kernel for a controller restart: restart_ms after the bus-off began, then
// again every restart_ms while the controller stays off; never while it is on the bus.
class BusOffRecovery {
 public:
  explicit BusOffRecovery(std::uint32_t restart_ms) : wait_us_(static_cast<hal::TimeUs>(restart_ms) * 1000) {}
  // The controller's state as last decoded, and the time.
  bool restart_due(bool bus_off, hal::TimeUs now_us) {
    if (!bus_off) {
      since_us_ = last_us_ = -1;
      return false;
    }
    if (since_us_ < 0) since_us_ = now_us;
    if (now_us - since_us_ < wait_us_) return false;
    if (last_us_ >= 0 && now_us - last_us_ < wait_us_) return false;
    last_us_ = now_us;
    ++requests_;
    return true;
  }
  std::uint32_t requests() const { return requests_; }

 private:
  hal::TimeUs wait_us_;
  hal::TimeUs since_us_ = -1;  // bus-off since
  hal::TimeUs last_us_ = -1;   // last restart requested
  std::uint32_t requests_ = 0;
};

class SocketCanBus final : public hal::CanBus {
 public:
  explicit SocketCanBus(const LinuxMonotonicClock& clock) : clock_(clock) {}
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;
  // No filters: every frame. false with error() set.
  bool open(const std::string& interface, const std::vector<CanFilter>& filters, std::uint32_t restart_ms);
  hal::Status send(const hal::CanFrame& frame) override;
  hal::Status receive(hal::CanFrame& out) override;
  hal::CanErrorCounters error_counters() const override { return decoder_.counters(); }
  const CanStateDecoder& decoder() const { return decoder_; }
  const std::string& error() const { return error_; }

 private:
  void maybe_restart();
  bool request_restart();
  const LinuxMonotonicClock& clock_;
  int fd_ = -1;
  int ifindex_ = 0;
  BusOffRecovery recovery_{100};
  CanStateDecoder decoder_;
  std::string error_;
};

}  // namespace hins::platform
