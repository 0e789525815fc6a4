#include "hins/platform/socketcan.hpp"

#include <cerrno>
#include <cstring>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/netlink.h>
#include <linux/can/raw.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

namespace hins::platform {

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::open(const std::string& interface, const std::vector<CanFilter>& filters, std::uint32_t restart_ms) {
  recovery_ = BusOffRecovery(restart_ms);
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    error_ = std::string("no CAN sockets (") + std::strerror(errno) + ")";
    return false;
  }
  ifindex_ = static_cast<int>(if_nametoindex(interface.c_str()));
  if (ifindex_ == 0) {
    error_ = std::strerror(errno);
    return false;
  }
  if (!filters.empty()) {
    std::vector<can_filter> kf;
    for (const CanFilter& f : filters) {
      can_filter k{};
      k.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0u);
      k.can_mask = f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG;  // match the frame format too, data frames only
      kf.push_back(k);
    }
    if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kf.data(), static_cast<socklen_t>(kf.size() * sizeof(can_filter))) != 0) {
      error_ = std::string("CAN_RAW_FILTER refused (") + std::strerror(errno) + ")";
      return false;
    }
  }
  const can_err_mask_t err = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED | CAN_ERR_PROT |
                             CAN_ERR_ACK | CAN_ERR_BUSERROR;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err, sizeof err) != 0) {
    error_ = std::string("CAN_RAW_ERR_FILTER refused (") + std::strerror(errno) + ")";
    return false;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex_;
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    error_ = std::string("cannot bind (") + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

hal::Status SocketCanBus::send(const hal::CanFrame& frame) {
  if (fd_ < 0) return hal::Status::not_ready;
  maybe_restart();
  if (decoder_.counters().bus_off) {
    ++decoder_.counters().tx_dropped;
    return hal::Status::bus_off;
  }
  RawCanFrame raw;
  if (!CanStateDecoder::to_raw(frame, raw)) return hal::Status::invalid_arg;
  can_frame k{};
  k.can_id = raw.can_id;
  k.len = raw.len;
  std::memcpy(k.data, raw.data, 8);
  const ssize_t n = ::write(fd_, &k, sizeof k);
  const hal::Status st = send_status(n == static_cast<ssize_t>(sizeof k), n < 0 ? errno : EIO);
  if (st != hal::Status::ok) ++decoder_.counters().tx_dropped;
  return st;
}

hal::Status send_status(bool written, int error) {
  if (written) return hal::Status::ok;
  if (error == EAGAIN || error == EWOULDBLOCK || error == ENOBUFS) return hal::Status::busy;
  if (error == ENETDOWN) return hal::Status::bus_off;
  return hal::Status::io_error;
}

hal::Status SocketCanBus::receive(hal::CanFrame& out) {
  if (fd_ < 0) return hal::Status::not_ready;
  for (;;) {
    can_frame k{};
    const ssize_t n = ::read(fd_, &k, sizeof k);
    if (n < 0) {
      maybe_restart();
      return errno == EAGAIN || errno == EWOULDBLOCK ? hal::Status::not_ready : hal::Status::io_error;
    }
    if (n != static_cast<ssize_t>(sizeof k)) continue;  // a CAN FD frame: not ours
    RawCanFrame raw;
    raw.can_id = k.can_id;
    raw.len = k.len;
    std::memcpy(raw.data, k.data, 8);
    const RawKind kind = decoder_.take(raw, out);
    if (kind == RawKind::data) {
      out.time_us = clock_.now_us();
      return hal::Status::ok;
    }
  }
}

void SocketCanBus::maybe_restart() {
  if (recovery_.restart_due(decoder_.counters().bus_off, clock_.now_us())) (void)request_restart();
}

// RTM_NEWLINK with IFLA_LINKINFO { IFLA_INFO_KIND "can", IFLA_INFO_DATA { IFLA_CAN_RESTART 1 } }:
// what `ip link set can0 type can restart` sends. Needs CAP_NET_ADMIN; fire and forget.
bool SocketCanBus::request_restart() {
  const int nl = ::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC | SOCK_NONBLOCK, NETLINK_ROUTE);
  if (nl < 0) return false;
  alignas(NLMSG_ALIGNTO) char buf[256] = {};
  auto* nh = reinterpret_cast<nlmsghdr*>(buf);
  nh->nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  nh->nlmsg_type = RTM_NEWLINK;
  nh->nlmsg_flags = NLM_F_REQUEST;
  auto* ifi = reinterpret_cast<ifinfomsg*>(NLMSG_DATA(nh));
  ifi->ifi_family = AF_UNSPEC;
  ifi->ifi_index = ifindex_;
  auto put = [&](rtattr* parent, unsigned short type, const void* data, unsigned short len) {
    auto* a = reinterpret_cast<rtattr*>(buf + NLMSG_ALIGN(nh->nlmsg_len));
    a->rta_type = type;
    a->rta_len = static_cast<unsigned short>(RTA_LENGTH(len));
    if (len) std::memcpy(RTA_DATA(a), data, len);
    nh->nlmsg_len = NLMSG_ALIGN(nh->nlmsg_len) + RTA_ALIGN(a->rta_len);
    if (parent) parent->rta_len = static_cast<unsigned short>(buf + nh->nlmsg_len - reinterpret_cast<char*>(parent));
    return a;
  };
  rtattr* linkinfo = put(nullptr, IFLA_LINKINFO, nullptr, 0);
  put(linkinfo, IFLA_INFO_KIND, "can", 3);
  rtattr* data = put(linkinfo, IFLA_INFO_DATA, nullptr, 0);
  const std::uint32_t one = 1;
  put(data, IFLA_CAN_RESTART, &one, sizeof one);
  linkinfo->rta_len = static_cast<unsigned short>(buf + nh->nlmsg_len - reinterpret_cast<char*>(linkinfo));
  sockaddr_nl to{};
  to.nl_family = AF_NETLINK;
  const ssize_t n = ::sendto(nl, buf, nh->nlmsg_len, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  ::close(nl);
  return n == static_cast<ssize_t>(nh->nlmsg_len);
}

}  // namespace hins::platform
