#pragma once
// hal::Watchdog on Linux: the kernel's /dev/watchdog, or systemd's service watchdog
// (WatchdogSec= in the unit: WATCHDOG_USEC and NOTIFY_SOCKET in the environment, "WATCHDOG=1"
// sent as a datagram by hand, no libsystemd). CycleGate decides: a kick follows only a cycle
// that completed within its budget with no tick missed, so a stuck or overrunning loop stops
// the kicks and the watchdog (the kernel's reset, systemd's restart) acts.
#include <cstdint>
#include <string>

#include "hins/hal/watchdog.hpp"

namespace hins::platform {

// /dev/watchdog (or any file: a test's fake). start() opens it and, on a watchdog device, sets
// the timeout (WDIOC_SETTIMEOUT); kick() writes one byte; close() writes the magic 'V' first so
// that a clean stop disarms it (a crash leaves it armed).
class DevWatchdog final : public hal::Watchdog {
 public:
  explicit DevWatchdog(std::string path) : path_(std::move(path)) {}
  ~DevWatchdog() override;
  DevWatchdog(const DevWatchdog&) = delete;
  DevWatchdog& operator=(const DevWatchdog&) = delete;
  hal::Status start(std::uint32_t timeout_ms) override;
  void kick() override;
  void close();
  const std::string& path() const { return path_; }
  std::uint32_t kicks() const { return kicks_; }
  // The timeout the device took (seconds granularity on most drivers); 0 for a plain file.
  std::uint32_t device_timeout_s() const { return device_timeout_s_; }

 private:
  std::string path_;
  int fd_ = -1;
  bool device_ = false;
  std::uint32_t kicks_ = 0;
  std::uint32_t device_timeout_s_ = 0;
};

// systemd's watchdog over NOTIFY_SOCKET (a path, or '@' for the abstract namespace).
class SdNotifyWatchdog final : public hal::Watchdog {
 public:
  SdNotifyWatchdog() = default;
  ~SdNotifyWatchdog() override;
  SdNotifyWatchdog(const SdNotifyWatchdog&) = delete;
  SdNotifyWatchdog& operator=(const SdNotifyWatchdog&) = delete;
  // Reads NOTIFY_SOCKET and WATCHDOG_USEC; not_ready when either is missing (not started by
  // systemd with WatchdogSec=), invalid_arg when systemd's timeout is shorter than timeout_ms.
  hal::Status start(std::uint32_t timeout_ms) override;
  void kick() override;  // WATCHDOG=1
  bool notify(const std::string& state);  // READY=1, STOPPING=1, STATUS=...
  std::uint64_t watchdog_usec() const { return watchdog_usec_; }
  std::uint32_t kicks() const { return kicks_; }

 private:
  int fd_ = -1;
  std::string socket_;
  std::uint64_t watchdog_usec_ = 0;
  std::uint32_t kicks_ = 0;
};

// The rule "kicked only after a cycle that completed within its budget".
class CycleGate {
 public:
  CycleGate(hal::Watchdog& watchdog, std::uint32_t budget_us) : wd_(watchdog), budget_us_(budget_us) {}
  // cycle_us: from the tick's release to the end of the cycle's work; missed: the tick's count.
  // Returns true when it kicked.
  bool end_cycle(std::int64_t cycle_us, std::uint32_t missed) {
    if (cycle_us >= 0 && cycle_us <= static_cast<std::int64_t>(budget_us_) && missed == 0) {
      wd_.kick();
      ++kicked_;
      return true;
    }
    ++withheld_;
    return false;
  }
  std::uint64_t kicked() const { return kicked_; }
  std::uint64_t withheld() const { return withheld_; }
  std::uint32_t budget_us() const { return budget_us_; }

 private:
  hal::Watchdog& wd_;
  std::uint32_t budget_us_;
  std::uint64_t kicked_ = 0;
  std::uint64_t withheld_ = 0;
};

}  // namespace hins::platform
