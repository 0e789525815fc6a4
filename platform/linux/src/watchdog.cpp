#include "hins/platform/watchdog.hpp"

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <linux/watchdog.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

namespace hins::platform {

DevWatchdog::~DevWatchdog() { close(); }

hal::Status DevWatchdog::start(std::uint32_t timeout_ms) {
  if (fd_ >= 0) return hal::Status::ok;
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_APPEND);
  if (fd_ < 0) return hal::Status::not_ready;
  struct stat st{};
  device_ = fstat(fd_, &st) == 0 && S_ISCHR(st.st_mode);
  if (device_) {
    int seconds = static_cast<int>((timeout_ms + 999) / 1000);
    if (seconds < 1) seconds = 1;
    if (ioctl(fd_, WDIOC_SETTIMEOUT, &seconds) == 0) device_timeout_s_ = static_cast<std::uint32_t>(seconds);
    int now = 0;
    if (ioctl(fd_, WDIOC_GETTIMEOUT, &now) == 0 && now > 0) device_timeout_s_ = static_cast<std::uint32_t>(now);
  }
  return hal::Status::ok;
}

void DevWatchdog::kick() {
  if (fd_ < 0) return;
  const char k = 'k';
  if (::write(fd_, &k, 1) == 1) ++kicks_;
}

void DevWatchdog::close() {
  if (fd_ < 0) return;
  const char magic = 'V';  // the kernel's "magic close": a clean stop disarms the watchdog
  (void)!::write(fd_, &magic, 1);
  ::close(fd_);
  fd_ = -1;
}

SdNotifyWatchdog::~SdNotifyWatchdog() {
  if (fd_ >= 0) ::close(fd_);
}

hal::Status SdNotifyWatchdog::start(std::uint32_t timeout_ms) {
  const char* sock = std::getenv("NOTIFY_SOCKET");
  const char* usec = std::getenv("WATCHDOG_USEC");
  if (sock == nullptr || *sock == '\0' || usec == nullptr) return hal::Status::not_ready;
  char* end = nullptr;
  watchdog_usec_ = std::strtoull(usec, &end, 10);
  if (end == usec || *end != '\0' || watchdog_usec_ == 0) return hal::Status::invalid_arg;
  // Our kicks come every cycle; systemd's timeout must leave room for the stall we accept.
  if (watchdog_usec_ < static_cast<std::uint64_t>(timeout_ms) * 1000) return hal::Status::invalid_arg;
  socket_ = sock;
  if (socket_.size() >= sizeof(sockaddr_un::sun_path)) return hal::Status::invalid_arg;
  fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) return hal::Status::io_error;
  return notify("STATUS=hins-fw watchdog armed") ? hal::Status::ok : hal::Status::io_error;
}

bool SdNotifyWatchdog::notify(const std::string& state) {
  if (fd_ < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, socket_.data(), socket_.size());
  if (addr.sun_path[0] == '@') addr.sun_path[0] = '\0';  // abstract namespace
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_.size());
  const ssize_t n = ::sendto(fd_, state.data(), state.size(), MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&addr), len);
  return n == static_cast<ssize_t>(state.size());
}

void SdNotifyWatchdog::kick() {
  static const std::string kWatchdog = "WATCHDOG=1";
  if (notify(kWatchdog)) ++kicks_;
}

}  // namespace hins::platform
