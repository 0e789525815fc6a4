#include "hins/platform/flight_recorder.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <fstream>
#include <span>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "hins/calib/module_calibration.hpp"
#include "hins/sim/allocation_counter.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/run_logs.hpp"

namespace hins::platform {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kSensors = 0, kGnss = 1, kAlt = 2, kCorrected = 3, kAutonomous = 4, kSelected = 5;
constexpr std::size_t kFiles = kRecordedFiles.size();

// The commit record: two slots, the newer valid one counts.
constexpr std::uint32_t kCommitMagic = 0x48524331;  // "HRC1"
struct CommitSlot {
  std::uint32_t magic = kCommitMagic;
  std::uint32_t files = kFiles;
  std::uint64_t seq = 0;
  std::array<std::uint64_t, kFiles> length{};
  std::uint32_t crc = 0;
  std::uint32_t pad = 0;
};
constexpr std::size_t kSlotBytes = 128;
static_assert(sizeof(CommitSlot) <= kSlotBytes);

std::uint32_t slot_crc(const CommitSlot& s) {
  return calib::crc32(&s, offsetof(CommitSlot, crc));
}

std::vector<std::string> header_of(std::size_t file, bool chip_axes) {
  switch (file) {
    case kSensors: return sim::sensors_log_columns(chip_axes);
    case kGnss: return sim::gnss_log_columns();
    case kAlt: return sim::columns::alt();
    default: return sim::columns::nav();
  }
}

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

void fsync_dir(const fs::path& d) {
  const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

// "run-000012" -> 12; -1 for other names.
long number_after(const std::string& name, const std::string& prefix, const std::string& suffix = "") {
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0) return -1;
  if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

std::vector<std::pair<long, fs::path>> numbered(const fs::path& dir, const std::string& prefix, const std::string& suffix = "") {
  std::vector<std::pair<long, fs::path>> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const long n = number_after(e.path().filename().string(), prefix, suffix);
    if (n >= 0 && e.is_directory()) out.emplace_back(n, e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string run_name(long n) {
  char b[32];
  std::snprintf(b, sizeof b, "run-%06ld", n);
  return b;
}
std::string segment_name(long n) {
  char b[32];
  std::snprintf(b, sizeof b, "seg-%04ld", n);
  return b;
}

std::uint64_t dir_bytes(const fs::path& d) {
  std::uint64_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(d, ec))
    if (e.is_regular_file(ec)) total += e.file_size(ec);
  return total;
}

}  // namespace

FlightRecorder::FlightRecorder(const RecorderConfig& cfg) : cfg_(cfg) {
  fds_.fill(-1);
  for (auto& b : buf_) b.reserve(1 << 16);
  line_.reserve(1024);
}

FlightRecorder::~FlightRecorder() { stop(); }

bool FlightRecorder::start() {
  std::error_code ec;
  fs::create_directories(cfg_.dir, ec);
  if (ec) {
    error_ = cfg_.dir.string() + ": " + ec.message();
    return false;
  }
  (void)recover(cfg_.dir);
  const auto runs = numbered(cfg_.dir, "run-");
  const long next = runs.empty() ? 1 : runs.back().first + 1;
  run_dir_ = cfg_.dir / run_name(next);
  fs::create_directory(run_dir_, ec);
  if (ec) {
    error_ = run_dir_.string() + ": " + ec.message();
    return false;
  }
  fsync_dir(cfg_.dir);
  if (!open_segment()) return false;
  writer_ = std::thread([this] { writer_loop(); });
  return true;
}

RecordEntry* FlightRecorder::claim() {
  RecordEntry* e = ring_.claim();
  if (e == nullptr) dropped_.fetch_add(1, std::memory_order_relaxed);
  return e;
}

void FlightRecorder::commit() {
  ring_.publish();
  pushed_.fetch_add(1, std::memory_order_relaxed);
}

void FlightRecorder::stop() {
  if (!writer_.joinable()) return;
  stop_.store(true, std::memory_order_release);
  writer_.join();
}

void FlightRecorder::abandon() {
  if (!writer_.joinable()) return;
  abandon_.store(true, std::memory_order_release);
  stop_.store(true, std::memory_order_release);
  writer_.join();
  for (int& fd : fds_)
    if (fd >= 0) ::close(std::exchange(fd, -1));
  if (commit_fd_ >= 0) ::close(std::exchange(commit_fd_, -1));
}

RecorderStats FlightRecorder::stats() const {
  RecorderStats s;
  s.pushed = pushed_.load();
  s.dropped = dropped_.load();
  s.written = written_.load();
  s.commits = commits_.load();
  s.segments = segments_.load();
  s.deleted_segments = deleted_.load();
  s.write_errors = errors_.load();
  return s;
}

void FlightRecorder::writer_loop() {
  // Below the 100 Hz thread whatever the process started with (a unit's CPUSchedulingPolicy=fifo
  // is inherited by threads): the writer waits on the disk, the loop must not wait on it.
  sched_param normal{};
  (void)pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  // The writer formats into growing strings: its heap use is not the 100 Hz loop's.
  const sim::NotCountedScope not_the_loop;
  auto last_commit = std::chrono::steady_clock::now();
  for (;;) {
    bool took = false;
    while (const RecordEntry* e = ring_.peek()) {
      take(*e);
      ring_.release();
      took = true;
      if (abandon_.load(std::memory_order_acquire)) return;
    }
    if (abandon_.load(std::memory_order_acquire)) return;
    const auto now = std::chrono::steady_clock::now();
    // A second of cycles, or a second of wall time with something waiting (a stalled loop).
    if (since_commit_ > 0 && now - last_commit >= std::chrono::seconds(1)) {
      commit_segment();
      last_commit = now;
    }
    if (since_commit_ == 0) last_commit = now;
    if (!took) {
      if (stop_.load(std::memory_order_acquire) && ring_.peek() == nullptr) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  seal_segment();
}

void FlightRecorder::take(const RecordEntry& e) {
  using sim::append_csv_row;
  if (e.has_sample) {
    std::array<double, sim::kSensorsLogMaxValues> v{};
    const std::size_t n = sim::sensors_log_row(e.sample, cfg_.chip_axes, v);
    line_.clear();
    append_csv_row(line_, std::span<const double>(v.data(), n));
    buf_[kSensors] += line_;
    buf_[kSensors] += '\n';
  }
  for (std::size_t i = 0; i < e.fix_count && i < e.fixes.size(); ++i) {
    line_.clear();
    append_csv_row(line_, sim::gnss_log_row(e.fixes[i]));
    buf_[kGnss] += line_;
    buf_[kGnss] += '\n';
  }
  for (std::size_t i = 0; i < e.alt_count && i < e.alts.size(); ++i) {
    line_.clear();
    append_csv_row(line_, sim::alt_log_row(e.alts[i]));
    buf_[kAlt] += line_;
    buf_[kAlt] += '\n';
  }
  // Like the simulator's logs: a cycle without a sample does not advance the solution.
  if (e.has_sample) {
    const std::array<std::pair<std::size_t, const app::ChannelOutput*>, 3> nav{
        {{kCorrected, &e.nav.corrected}, {kAutonomous, &e.nav.autonomous}, {kSelected, &e.nav.selected}}};
    for (const auto& [file, channel] : nav) {
      std::array<double, 10> v{};
      std::array<std::string_view, 2> texts{};
      if (!sim::nav_log_row(*channel, e.nav.t_us, e.nav.flight_mode, v, texts)) continue;
      line_.clear();
      append_csv_row(line_, v, texts);
      buf_[file] += line_;
      buf_[file] += '\n';
    }
  }
  written_.fetch_add(1, std::memory_order_relaxed);
  ++segment_cycles_;
  if (++since_commit_ >= cfg_.cycles_per_commit) commit_segment();
  std::uint64_t pending = 0;
  for (const auto& b : buf_) pending += b.size();
  if (segment_cycles_ >= cfg_.segment_cycles || segment_bytes_ + pending >= cfg_.max_total_bytes / 4) {
    seal_segment();
    enforce_budget();
    (void)open_segment();
  }
}

bool FlightRecorder::open_segment() {
  ++segment_index_;
  segment_dir_ = run_dir_ / (segment_name(segment_index_) + ".open");
  std::error_code ec;
  fs::create_directory(segment_dir_, ec);
  if (ec) {
    error_ = segment_dir_.string() + ": " + ec.message();
    errors_.fetch_add(1);
    return false;
  }
  for (std::size_t f = 0; f < kFiles; ++f) {
    const fs::path p = segment_dir_ / kRecordedFiles[f];
    fds_[f] = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fds_[f] < 0) {
      error_ = p.string() + ": " + std::strerror(errno);
      errors_.fetch_add(1);
      return false;
    }
    buf_[f].clear();
    sim::append_csv_header(buf_[f], header_of(f, cfg_.chip_axes));
    buf_[f] += '\n';
    len_[f] = 0;
  }
  commit_fd_ = ::open((segment_dir_ / "commit").c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  commit_seq_ = 0;
  segment_cycles_ = 0;
  segment_bytes_ = 0;
  since_commit_ = 1;  // the headers are the first commit
  commit_segment();
  fsync_dir(run_dir_);
  segments_.fetch_add(1);
  return true;
}

void FlightRecorder::commit_segment() {
  if (since_commit_ == 0) return;
  since_commit_ = 0;
  bool ok = true;
  for (std::size_t f = 0; f < kFiles; ++f) {
    if (fds_[f] < 0) {
      buf_[f].clear();
      continue;
    }
    if (!buf_[f].empty()) {
      ok = write_all(fds_[f], buf_[f].data(), buf_[f].size()) && ok;
      len_[f] += buf_[f].size();
      segment_bytes_ += buf_[f].size();
      buf_[f].clear();
    }
    ok = ::fdatasync(fds_[f]) == 0 && ok;
  }
  if (!ok) {
    errors_.fetch_add(1);
    return;  // the commit record stays at the last good lengths
  }
  if (commit_fd_ < 0) return;
  CommitSlot s;
  s.seq = ++commit_seq_;
  s.length = len_;
  s.crc = slot_crc(s);
  std::array<char, kSlotBytes> raw{};
  std::memcpy(raw.data(), &s, sizeof s);
  const off_t at = static_cast<off_t>((s.seq % 2) * kSlotBytes);
  if (::pwrite(commit_fd_, raw.data(), raw.size(), at) != static_cast<ssize_t>(raw.size()) || ::fdatasync(commit_fd_) != 0) {
    errors_.fetch_add(1);
    return;
  }
  commits_.fetch_add(1);
}

void FlightRecorder::seal_segment() {
  if (segment_dir_.empty()) return;
  since_commit_ = std::max<std::uint32_t>(since_commit_, 1);
  commit_segment();
  for (int& fd : fds_)
    if (fd >= 0) {
      (void)::fsync(fd);
      ::close(std::exchange(fd, -1));
    }
  if (commit_fd_ >= 0) ::close(std::exchange(commit_fd_, -1));
  std::error_code ec;
  fs::remove(segment_dir_ / "commit", ec);
  const std::string name = segment_dir_.filename().string();
  const fs::path sealed = segment_dir_.parent_path() / name.substr(0, name.size() - 5);  // drop ".open"
  fs::rename(segment_dir_, sealed, ec);
  if (ec) errors_.fetch_add(1);
  fsync_dir(run_dir_);
  segment_dir_.clear();
}

void FlightRecorder::enforce_budget() {
  // Oldest first: runs by number, their segments by number; the run being written keeps its
  // open segment (never listed: it has the .open suffix).
  std::vector<std::pair<fs::path, std::uint64_t>> segs;
  std::uint64_t total = 0;
  for (const auto& [rn, run] : numbered(cfg_.dir, "run-")) {
    for (const auto& [sn, seg] : numbered(run, "seg-")) {
      const std::uint64_t b = dir_bytes(seg);
      segs.emplace_back(seg, b);
      total += b;
    }
  }
  // Room for the next segment too.
  const std::uint64_t next = cfg_.max_total_bytes / 4;
  for (const auto& [seg, b] : segs) {
    if (total + next <= cfg_.max_total_bytes) break;
    std::error_code ec;
    fs::remove_all(seg, ec);
    if (!ec) {
      total -= b;
      deleted_.fetch_add(1);
    }
  }
}

std::uint64_t FlightRecorder::recorded_bytes(const fs::path& dir) {
  std::uint64_t total = 0;
  for (const auto& [rn, run] : numbered(dir, "run-"))
    for (const auto& [sn, seg] : numbered(run, "seg-")) total += dir_bytes(seg);
  return total;
}

RecoveryReport FlightRecorder::recover(const fs::path& dir) {
  RecoveryReport r;
  for (const auto& [rn, run] : numbered(dir, "run-")) {
    for (const auto& [sn, seg] : numbered(run, "seg-", ".open")) {
      CommitSlot best;
      bool have = false;
      std::ifstream c(seg / "commit", std::ios::binary);
      for (int slot = 0; slot < 2 && c; ++slot) {
        std::array<char, kSlotBytes> raw{};
        if (!c.read(raw.data(), raw.size())) break;
        CommitSlot s;
        std::memcpy(&s, raw.data(), sizeof s);
        if (s.magic != kCommitMagic || s.files != kFiles || s.crc != slot_crc(s)) continue;
        if (!have || s.seq > best.seq) {
          best = s;
          have = true;
        }
      }
      c.close();
      for (std::size_t f = 0; f < kFiles; ++f) {
        const fs::path p = seg / kRecordedFiles[f];
        std::error_code ec;
        const std::uint64_t size = fs::exists(p, ec) ? fs::file_size(p, ec) : 0;
        std::uint64_t keep = have ? std::min<std::uint64_t>(best.length[f], size) : 0;
        if (have && best.length[f] > size)
          r.notes.push_back(p.string() + ": shorter than its commit (" + std::to_string(size) + " < " +
                            std::to_string(best.length[f]) + " bytes)");
        if (keep < size) {
          r.bytes_cut += size - keep;
          fs::resize_file(p, keep, ec);
        }
        if (!have || keep == 0) {
          // Nothing committed: the segment died before its first commit; its files go.
          fs::remove(p, ec);
        } else {
          const int fd = ::open(p.c_str(), O_WRONLY | O_CLOEXEC);
          if (fd >= 0) {
            (void)::fsync(fd);
            ::close(fd);
          }
        }
      }
      std::error_code ec;
      fs::remove(seg / "commit", ec);
      const std::string name = seg.filename().string();
      const fs::path sealed = seg.parent_path() / name.substr(0, name.size() - 5);
      if (!have) {
        fs::remove_all(seg, ec);
        r.notes.push_back(seg.string() + ": no commit, removed");
      } else {
        fs::rename(seg, sealed, ec);
      }
      fsync_dir(run);
      ++r.segments;
    }
  }
  return r;
}

void FlightRecorder::join_run(const fs::path& run_dir, const fs::path& out_dir) {
  const auto segs = numbered(run_dir, "seg-");
  if (segs.empty()) throw std::runtime_error(run_dir.string() + ": no sealed segments (seg-NNNN) to join");
  for (std::size_t i = 1; i < segs.size(); ++i)
    if (segs[i].first != segs[i - 1].first + 1)
      throw std::runtime_error(run_dir.string() + ": segment " + segment_name(segs[i - 1].first + 1) +
                               " is missing (deleted by the disk budget?): the run cannot replay from its start");
  if (segs.front().first != 1)
    throw std::runtime_error(run_dir.string() + ": the first segment (seg-0001) is gone: the run cannot replay from its start");
  fs::create_directories(out_dir);
  for (const char* name : kRecordedFiles) {
    std::ofstream out(out_dir / name, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error((out_dir / name).string() + ": cannot open for writing");
    for (std::size_t i = 0; i < segs.size(); ++i) {
      std::ifstream in(segs[i].second / name, std::ios::binary);
      if (!in) throw std::runtime_error((segs[i].second / name).string() + ": missing");
      std::string line;
      bool header = true;
      while (std::getline(in, line)) {
        if (header) {
          header = false;
          if (i > 0) continue;
        }
        out << line << '\n';
      }
    }
    out.close();
    if (!out) throw std::runtime_error((out_dir / name).string() + ": could not be written completely");
  }
}

}  // namespace hins::platform
