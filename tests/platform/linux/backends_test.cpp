// platform/linux's HAL backends on what this machine has: the tick against the real clock,
// the watchdogs on a fake file and a notify socket, the CAN state decoder on kernel-layout
// frames, the edge-timestamp mapper, termios on a pseudo-terminal, the SPSC ring. The kernel
// here has neither AF_CAN nor a gpiochip: those backends are checked to fail cleanly, and
// their logic through the seams; the VM issue runs the real kernel paths.
#include <fcntl.h>
#include <cerrno>
#include <linux/can.h>
#include <linux/can/error.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hins/platform/cycle_loop.hpp"
#include "hins/platform/edge_timestamps.hpp"
#include "hins/platform/gpiod_line.hpp"
#include "hins/platform/linux_clock.hpp"
#include "hins/platform/periodic_tick.hpp"
#include "hins/platform/socketcan.hpp"
#include "hins/platform/spidev.hpp"
#include "hins/platform/spsc_ring.hpp"
#include "hins/platform/termios_serial.hpp"
#include "hins/platform/watchdog.hpp"
#include "hins/test/scratch_dir.hpp"

namespace {

using namespace hins;
using namespace hins::platform;
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- clock and tick ----

TEST(LinuxClock, StartsAtZeroAndIsMonotonic) {
  const LinuxMonotonicClock clock;
  const hal::TimeUs a = clock.now_us();
  EXPECT_GE(a, 0);
  EXPECT_LT(a, 1'000'000);  // made just now
  std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_GE(clock.now_us() - a, 2000);
  EXPECT_EQ(clock.to_firmware_us(clock.epoch_ns() - 1), -1);  // floor, not truncation
  EXPECT_GT(LinuxMonotonicClock::resolution_ns(), 0);
}

TEST(LinuxTick, ServesTheNewestElapsedTickAndCountsTheOthers) {
  using S = LinuxPeriodicTick::Served;
  const S on_time = LinuxPeriodicTick::serve(10000, 10400, 10000);
  EXPECT_EQ(on_time.tick_us, 10000);
  EXPECT_EQ(on_time.missed, 0u);
  EXPECT_EQ(on_time.next_deadline_us, 20000);
  const S late = LinuxPeriodicTick::serve(10000, 19999, 10000);  // late, but within the period
  EXPECT_EQ(late.missed, 0u);
  const S behind = LinuxPeriodicTick::serve(10000, 35000, 10000);  // 20000 and 30000 passed too
  EXPECT_EQ(behind.tick_us, 30000);
  EXPECT_EQ(behind.missed, 2u);
  EXPECT_EQ(behind.next_deadline_us, 40000);
}

TEST(LinuxTick, RealClockTicksOnTheGridAndADelayedCycleIsCountedAsMissed) {
  const LinuxMonotonicClock clock;
  LinuxPeriodicTick tick(clock, 10000);
  hal::TimeUs prev = -1;
  std::uint64_t accounted = 0;  // ticks served + missed: every grid point exactly once
  hal::TimeUs first = -1;
  std::uint32_t missed_after_delay = 0;
  for (int k = 0; k < 30; ++k) {
    const hal::TickResult t = tick.wait_next();
    ASSERT_FALSE(tick.interrupted());
    EXPECT_EQ(t.tick_time_us % 10000, 0) << "tick " << k << " off the 10 ms grid";
    EXPECT_GE(clock.now_us(), t.tick_time_us) << "released before its deadline";
    if (first < 0) first = t.tick_time_us;
    if (prev >= 0) {
      EXPECT_EQ(t.tick_time_us, prev + 10000 * (1 + static_cast<hal::TimeUs>(t.missed)));
    }
    if (k == 21) missed_after_delay = t.missed;
    accounted += 1 + (k == 0 ? 0 : t.missed);
    prev = t.tick_time_us;
    if (k == 20) std::this_thread::sleep_for(std::chrono::milliseconds(35));  // a deliberately slow cycle
  }
  EXPECT_GE(missed_after_delay, 2u) << "a 35 ms cycle lets at least the next two ticks pass";
  EXPECT_EQ(accounted, static_cast<std::uint64_t>((prev - first) / 10000 + 1));
  EXPECT_EQ(tick.stats().ticks, 30u);
  EXPECT_GE(tick.stats().missed, missed_after_delay);
}

// ---- watchdog ----

TEST(Watchdog, DeviceFileKickedOnlyAfterACycleWithinBudgetAndDisarmedOnClose) {
  const fs::path f = hins::test::fresh_scratch_dir("wd_gate") / "watchdog";
  { std::ofstream(f).put('\0'); }
  fs::resize_file(f, 0);
  DevWatchdog wd(f.string());
  ASSERT_EQ(wd.start(1000), hal::Status::ok);
  CycleGate gate(wd, 8000);
  EXPECT_TRUE(gate.end_cycle(3000, 0));
  EXPECT_FALSE(gate.end_cycle(8001, 0));  // over budget
  EXPECT_FALSE(gate.end_cycle(2000, 1));  // on time, but a tick was missed before it
  EXPECT_TRUE(gate.end_cycle(8000, 0));
  EXPECT_EQ(slurp(f), "kk");
  EXPECT_EQ(gate.kicked(), 2u);
  EXPECT_EQ(gate.withheld(), 2u);
  wd.close();
  EXPECT_EQ(slurp(f), "kkV");  // the magic close: a clean stop disarms the watchdog
  DevWatchdog absent((f.parent_path() / "no" / "such").string());
  EXPECT_EQ(absent.start(1000), hal::Status::not_ready);
}

TEST(Watchdog, AStuckCycleStopsTheKicksUntilItReturns) {
  const fs::path f = hins::test::fresh_scratch_dir("wd_stuck") / "watchdog";
  { std::ofstream touch(f); }
  DevWatchdog wd(f.string());
  ASSERT_EQ(wd.start(1000), hal::Status::ok);
  CycleGate gate(wd, 10000);
  const LinuxMonotonicClock clock;
  LinuxPeriodicTick tick(clock, 10000);
  std::atomic<bool> stop{false}, stuck{false}, release{false};
  LoopStats stats;
  std::thread loop([&] {
    std::uint64_t n = 0;
    stats = run_cycle_loop(tick, clock, &gate, stop, 60, [&](const hal::TickResult&) {
      if (++n == 20) {
        stuck = true;
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  });
  while (!stuck) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto during_a = fs::file_size(f);
  std::this_thread::sleep_for(std::chrono::milliseconds(250));  // 25 periods without a cycle ending
  const auto during_b = fs::file_size(f);
  release = true;
  loop.join();
  EXPECT_EQ(during_a, during_b) << "the watchdog was kicked while the cycle was stuck";
  EXPECT_LE(during_a, 19u) << "at most one kick per cycle before the stuck one";
  EXPECT_GT(fs::file_size(f), during_b) << "the kicks resume once the cycle returns";
  EXPECT_EQ(stats.cycles, 60u);
  // The stuck cycle itself (over budget) and the one after it (ticks missed) are never kicked.
  EXPECT_GE(stats.withheld, 2u);
  EXPECT_GE(stats.missed_ticks, 20u);
  EXPECT_EQ(stats.kicked + stats.withheld, stats.cycles);
  EXPECT_EQ(fs::file_size(f), stats.kicked);
}

class NotifySocket {
 public:
  explicit NotifySocket(const fs::path& p) : path_(p) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", p.c_str());
    ok_ = bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~NotifySocket() { close(fd_); }
  bool ok() const { return ok_; }
  std::vector<std::string> drain() {
    std::vector<std::string> out;
    char b[256];
    for (ssize_t n; (n = recv(fd_, b, sizeof b, 0)) > 0;) out.emplace_back(b, static_cast<std::size_t>(n));
    return out;
  }

 private:
  fs::path path_;
  int fd_ = -1;
  bool ok_ = false;
};

TEST(Watchdog, SystemdNotifyByHand) {
  // A short path: sun_path holds 108 bytes.
  const fs::path sock = fs::path("/tmp") / ("hins-notify-" + std::to_string(getpid()));
  fs::remove(sock);
  NotifySocket listener(sock);
  ASSERT_TRUE(listener.ok());
  unsetenv("NOTIFY_SOCKET");
  SdNotifyWatchdog none;
  EXPECT_EQ(none.start(1000), hal::Status::not_ready);  // not started by systemd
  setenv("NOTIFY_SOCKET", sock.c_str(), 1);
  setenv("WATCHDOG_USEC", "500000", 1);
  SdNotifyWatchdog too_short;
  EXPECT_EQ(too_short.start(1000), hal::Status::invalid_arg);  // systemd would fire first
  setenv("WATCHDOG_USEC", "2000000", 1);
  SdNotifyWatchdog wd;
  ASSERT_EQ(wd.start(1000), hal::Status::ok);
  EXPECT_EQ(wd.watchdog_usec(), 2000000u);
  CycleGate gate(wd, 10000);
  gate.end_cycle(100, 0);
  gate.end_cycle(20000, 0);  // withheld
  gate.end_cycle(100, 0);
  EXPECT_TRUE(wd.notify("STOPPING=1"));
  const std::vector<std::string> got = listener.drain();
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].rfind("STATUS=", 0), 0u);
  EXPECT_EQ(got[1], "WATCHDOG=1");
  EXPECT_EQ(got[2], "WATCHDOG=1");
  EXPECT_EQ(got[3], "STOPPING=1");
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  fs::remove(sock);
}

// ---- CAN ----

RawCanFrame raw(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  RawCanFrame f;
  f.can_id = id;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

TEST(SocketCan, DecoderTakesDataFramesAndTracksTheControllerState) {
  CanStateDecoder d;
  hal::CanFrame out;
  EXPECT_EQ(d.take(raw(0x080, {1, 2, 3}), out), RawKind::data);
  EXPECT_EQ(out.id, 0x080u);
  EXPECT_FALSE(out.extended);
  EXPECT_EQ(out.dlc, 3);
  EXPECT_EQ(out.data[2], 3);
  EXPECT_EQ(d.take(raw(0x1ABCDE | CAN_EFF_FLAG, {9}), out), RawKind::data);
  EXPECT_TRUE(out.extended);
  EXPECT_EQ(out.id, 0x1ABCDEu);
  EXPECT_EQ(d.take(raw(0x080 | CAN_RTR_FLAG, {}), out), RawKind::remote);

  // Error-passive with the counters (data[6] TX, data[7] RX), as the kernel's drivers send it.
  EXPECT_EQ(d.take(raw(CAN_ERR_FLAG | CAN_ERR_CRTL, {0, CAN_ERR_CRTL_TX_PASSIVE, 0, 0, 0, 0, 130, 7}), out), RawKind::error);
  EXPECT_TRUE(d.counters().error_passive);
  EXPECT_FALSE(d.counters().bus_off);
  EXPECT_EQ(d.counters().tx_errors, 130);
  EXPECT_EQ(d.counters().rx_errors, 7);
  // Bus-off, then the controller's restart.
  d.take(raw(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 255, 7}), out);
  EXPECT_TRUE(d.counters().bus_off);
  EXPECT_EQ(d.bus_offs(), 1u);
  d.take(raw(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 255, 7}), out);
  EXPECT_EQ(d.bus_offs(), 1u);  // the same bus-off
  d.take(raw(CAN_ERR_FLAG | CAN_ERR_RESTARTED, {0, 0, 0, 0, 0, 0, 0, 0}), out);
  EXPECT_FALSE(d.counters().bus_off);
  EXPECT_FALSE(d.counters().error_passive);
  EXPECT_EQ(d.counters().tx_errors, 0);
  EXPECT_EQ(d.restarts(), 1u);
  EXPECT_EQ(d.error_frames(), 4u);
}

TEST(SocketCan, FramesToTheKernelLayout) {
  hal::CanFrame f;
  f.id = 0x111;
  f.dlc = 8;
  f.data[7] = 0xAB;
  RawCanFrame r;
  ASSERT_TRUE(CanStateDecoder::to_raw(f, r));
  EXPECT_EQ(r.can_id, 0x111u);
  EXPECT_EQ(r.len, 8);
  EXPECT_EQ(r.data[7], 0xAB);
  f.extended = true;
  f.id = 0x1FFFFFFF;
  ASSERT_TRUE(CanStateDecoder::to_raw(f, r));
  EXPECT_EQ(r.can_id, 0x1FFFFFFFu | CAN_EFF_FLAG);
  f.extended = false;
  f.id = 0x800;  // beyond 11 bits
  EXPECT_FALSE(CanStateDecoder::to_raw(f, r));
  f.id = 0x100;
  f.dlc = 9;
  EXPECT_FALSE(CanStateDecoder::to_raw(f, r));
}

TEST(SocketCan, BusOffRestartIsRequestedAfterTheDelayThenEveryDelayUntilBackOnTheBus) {
  BusOffRecovery r(100);
  EXPECT_FALSE(r.restart_due(false, 0));
  EXPECT_FALSE(r.restart_due(true, 1'000'000));   // bus-off begins
  EXPECT_FALSE(r.restart_due(true, 1'099'999));
  EXPECT_TRUE(r.restart_due(true, 1'100'000));    // 100 ms later: ask
  EXPECT_FALSE(r.restart_due(true, 1'150'000));   // not again at once
  EXPECT_TRUE(r.restart_due(true, 1'200'000));    // still off: ask again
  EXPECT_FALSE(r.restart_due(false, 1'210'000));  // restarted
  EXPECT_FALSE(r.restart_due(true, 1'250'000));   // a new bus-off waits its own delay
  EXPECT_TRUE(r.restart_due(true, 1'350'000));
  EXPECT_EQ(r.requests(), 3u);
}

TEST(SocketCan, AFullTransmitQueueDropsTheFrameWithoutWaiting) {
  EXPECT_EQ(send_status(true, 0), hal::Status::ok);
  EXPECT_EQ(send_status(false, EAGAIN), hal::Status::busy);   // the socket's queue (non-blocking)
  EXPECT_EQ(send_status(false, ENOBUFS), hal::Status::busy);  // the interface's queue (txqueuelen)
  EXPECT_EQ(send_status(false, ENETDOWN), hal::Status::bus_off);
  EXPECT_EQ(send_status(false, EIO), hal::Status::io_error);
}

TEST(SocketCan, OpeningAnAbsentInterfaceFailsWithAReason) {
  const LinuxMonotonicClock clock;
  SocketCanBus bus(clock);
  EXPECT_FALSE(bus.open("hinsnocan0", {{0x080, 0x7FF, false}}, 100));
  EXPECT_FALSE(bus.error().empty());
  hal::CanFrame f;
  EXPECT_EQ(bus.send(f), hal::Status::not_ready);
  EXPECT_EQ(bus.receive(f), hal::Status::not_ready);
}

// ---- GPIO edge timestamps ----

TEST(EdgeTimestamps, KernelReleaseDecidesTheClock) {
  EXPECT_EQ(kernel_edge_clock("5.6.19-v7l+"), EdgeClock::realtime);
  EXPECT_EQ(kernel_edge_clock("4.19.0-21-arm64"), EdgeClock::realtime);
  EXPECT_EQ(kernel_edge_clock("5.7.0"), EdgeClock::monotonic);
  EXPECT_EQ(kernel_edge_clock("6.1.0-18-amd64"), EdgeClock::monotonic);
  EXPECT_EQ(kernel_edge_clock("10.0"), EdgeClock::monotonic);
  EXPECT_EQ(kernel_edge_clock("linux"), EdgeClock::unknown);
}

TEST(EdgeTimestamps, RealtimeStampsAreMovedOntoTheMonotonicClock) {
  const std::int64_t mono = 5'000'000'000;               // 5 s after boot
  const std::int64_t real = 1'750'000'000'000'000'000;   // a date in 2025
  EdgeTimestampMapper m;
  std::int64_t out = 0;
  ASSERT_TRUE(m.to_monotonic(mono - 3'000'000, mono, real, out));  // an edge 3 ms ago, monotonic
  EXPECT_EQ(out, mono - 3'000'000);
  EXPECT_EQ(m.clock(), EdgeClock::monotonic);
  ASSERT_TRUE(m.to_monotonic(real - 4'000'000, mono, real, out));  // 4 ms ago, realtime (kernel < 5.7)
  EXPECT_EQ(out, mono - 4'000'000);
  EXPECT_EQ(m.clock(), EdgeClock::realtime);
  EXPECT_EQ(m.realtime_edges(), 1u);
  EXPECT_FALSE(m.to_monotonic(mono - 60'000'000'000, mono, real, out));  // a minute old: neither
  EXPECT_EQ(m.rejected_edges(), 1u);

  // Without a real-time clock the board may boot with CLOCK_REALTIME near CLOCK_MONOTONIC: the
  // kernel's release decides, not the values.
  EdgeTimestampMapper pre57;
  pre57.assume(EdgeClock::realtime);
  const std::int64_t real_near = mono + 500'000'000;
  ASSERT_TRUE(pre57.to_monotonic(real_near - 2'000'000, mono, real_near, out));
  EXPECT_EQ(out, mono - 2'000'000);
  EdgeTimestampMapper post57;
  post57.assume(EdgeClock::monotonic);
  ASSERT_TRUE(post57.to_monotonic(mono - 2'000'000, mono, real_near, out));
  EXPECT_EQ(out, mono - 2'000'000);
  EXPECT_FALSE(post57.to_monotonic(real - 1000, mono, real, out));
}

TEST(GpiodLine, AnAbsentChipFailsWithAReason) {
  const LinuxMonotonicClock clock;
  GpiodLine line(clock);
  EXPECT_FALSE(line.open("hins-no-such-gpiochip", 5, false, "hins-test"));
  EXPECT_FALSE(line.error().empty());
  hal::EdgeEvent e{};
  EXPECT_EQ(line.read_edge(e), hal::Status::not_ready);
  EXPECT_FALSE(line.level());
}

// ---- serial on a pseudo-terminal ----

TEST(TermiosSerial, RawNonBlockingBytesBothWaysOnAPty) {
  int master = -1, slave = -1;
  char name[128] = {};
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  TermiosSerial port;
  ASSERT_TRUE(port.open(name, 115200)) << port.error();
  close(slave);
  std::uint8_t buf[64];
  std::size_t n = 99;
  EXPECT_EQ(port.read(buf, sizeof buf, n), hal::Status::ok);
  EXPECT_EQ(n, 0u);  // nothing waiting: no block
  // Raw: bytes a line discipline would eat or translate (CR, ^C, ^S, 0xB5) pass unchanged.
  const std::uint8_t ubx[] = {0xB5, 0x62, 0x0D, 0x03, 0x13, 0x11, 0x0A, 0x00};
  ASSERT_EQ(write(master, ubx, sizeof ubx), static_cast<ssize_t>(sizeof ubx));
  std::size_t got = 0;
  for (int i = 0; i < 100 && got < sizeof ubx; ++i) {
    ASSERT_EQ(port.read(buf + got, sizeof buf - got, n), hal::Status::ok);
    got += n;
    if (n == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(got, sizeof ubx);
  EXPECT_EQ(std::vector<std::uint8_t>(buf, buf + got), std::vector<std::uint8_t>(ubx, ubx + sizeof ubx));
  ASSERT_EQ(port.write(ubx, sizeof ubx), hal::Status::ok);
  std::uint8_t back[16];
  ssize_t r = -1;
  for (int i = 0; i < 100 && r <= 0; ++i) {
    r = read(master, back, sizeof back);
    if (r <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(r, static_cast<ssize_t>(sizeof ubx));
  EXPECT_EQ(std::vector<std::uint8_t>(back, back + r), std::vector<std::uint8_t>(ubx, ubx + sizeof ubx));
  EXPECT_EQ(port.set_baud(460800), hal::Status::ok);
  EXPECT_EQ(port.baud(), 460800u);
  EXPECT_EQ(port.set_baud(12345), hal::Status::invalid_arg);
  close(master);
}

TEST(TermiosSerial, RefusesWhatIsNoTty) {
  TermiosSerial port;
  EXPECT_FALSE(port.open("/dev/null", 115200));
  EXPECT_EQ(port.error(), "not a tty");
  EXPECT_FALSE(port.open("/dev/hins-no-such-tty", 115200));
}

TEST(Spidev, RefusesWhatIsNoSpidev) {
  SpidevDevice spi;
  EXPECT_FALSE(spi.open("/dev/null", {}));
  EXPECT_NE(spi.error().find("not a spidev device"), std::string::npos) << spi.error();
  EXPECT_FALSE(spi.open("/dev/hins-no-such-spidev", {}));
  std::uint8_t b[2] = {};
  EXPECT_EQ(spi.transfer(b, b, 2), hal::Status::not_ready);
}

// ---- the recorder's ring ----

TEST(SpscRing, OneProducerOneConsumerInOrderAndFullRefuses) {
  SpscRing<std::uint64_t, 8> ring;
  for (std::uint64_t i = 0; i < 8; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));  // full: refused, nothing overwritten
  EXPECT_EQ(*ring.peek(), 0u);
  ring.release();
  EXPECT_TRUE(ring.push(8));

  SpscRing<std::uint64_t, 64> big;
  constexpr std::uint64_t kCount = 20000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount;) {
      if (big.push(i)) ++i;
      else std::this_thread::yield();
    }
  });
  std::uint64_t expect = 0;
  bool in_order = true;
  while (expect < kCount) {
    if (const std::uint64_t* v = big.peek()) {
      in_order = in_order && *v == expect;
      ++expect;
      big.release();
    } else {
      std::this_thread::yield();
    }
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(big.peek(), nullptr);
}

}  // namespace
