#include "hins/sim/socketcan_reader.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "hins/sim/input_error.hpp"

namespace hins::sim {
namespace {

[[noreturn]] void fail(const std::string& iface, const std::string& what, int err) {
  std::string hint;
  if (err == EAFNOSUPPORT) hint = " (this kernel has no SocketCAN: load can and can_raw, or read a candump log)";
  if (err == ENODEV) hint = " (no such interface: see `ip link`)";
  // A device that is absent or refuses is a runtime failure (exit 1), not bad input.
  throw std::runtime_error("cannot open CAN interface '" + iface + "': " + what + ": " + std::strerror(err) + hint);
}

}  // namespace

SocketCanReader::SocketCanReader(const std::string& iface) : iface_(iface) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) throw InputError("bad CAN interface name '" + iface + "'");
  fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd_ < 0) fail(iface, "socket(AF_CAN)", errno);
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, iface.c_str(), iface.size() + 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const int err = errno;
    ::close(fd_);
    fail(iface, "interface index", err);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const int err = errno;
    ::close(fd_);
    fail(iface, "bind", err);
  }
}

SocketCanReader::~SocketCanReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanReader::read(CandumpRecord& out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, timeout_ms);
  if (n < 0 && errno == EINTR) return false;
  if (n < 0) throw InputError("CAN interface '" + iface_ + "': poll: " + std::strerror(errno));
  if (n == 0) return false;
  can_frame f{};
  const ssize_t got = ::read(fd_, &f, sizeof f);
  if (got < 0) throw InputError("CAN interface '" + iface_ + "': read: " + std::strerror(errno));
  out = {};
  out.iface = iface_;
  out.time_us = std::chrono::duration_cast<std::chrono::microseconds>(
                    std::chrono::system_clock::now().time_since_epoch()).count();
  out.kind = (f.can_id & CAN_RTR_FLAG) != 0 ? CandumpKind::remote : CandumpKind::data;
  if (static_cast<std::size_t>(got) != sizeof f) out.kind = CandumpKind::fd;
  out.frame.extended = (f.can_id & CAN_EFF_FLAG) != 0;
  out.frame.id = f.can_id & (out.frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.frame.dlc = f.len > 8 ? 8 : f.len;
  std::memcpy(out.frame.data.data(), f.data, out.frame.dlc);
  out.frame.time_us = out.time_us;
  return true;
}

}  // namespace hins::sim
