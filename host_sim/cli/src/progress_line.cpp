#include "hins/sim/progress_line.hpp"

#include <cstdio>

namespace hins::sim {

namespace {
constexpr double kRedrawEvery_s = 0.25;
}

ProgressLine::ProgressLine(std::ostream& out, bool enabled, std::string label, std::optional<double> total_s)
    : out_(out), enabled_(enabled), label_(std::move(label)), total_s_(total_s) {}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ProgressLine::text(const std::string& label, double t_s, std::optional<double> total_s, double elapsed_s) {
  char buf[160];
  if (total_s && *total_s > 0) {
    const double done = t_s / *total_s;
    const double left_s = done > 0 ? elapsed_s * (1 - done) / done : 0;
    std::snprintf(buf, sizeof buf, ": %.1f / %.1f s simulated (%.0f %%), %.0f s elapsed, about %.0f s left", t_s,
                  *total_s, 100 * done, elapsed_s, left_s);
  } else {
    std::snprintf(buf, sizeof buf, ": %.1f s simulated, %.0f s elapsed", t_s, elapsed_s);
  }
  return label + buf;
}

void ProgressLine::update(std::int64_t t_us, double elapsed_s) {
  if (!enabled_ || elapsed_s - last_draw_s_ < kRedrawEvery_s) return;
  last_draw_s_ = elapsed_s;
  out_ << "\r\x1b[K" << text(label_, static_cast<double>(t_us) * 1e-6, total_s_, elapsed_s) << std::flush;
  shown_ = true;
}

void ProgressLine::finish() {
  if (!shown_) return;
  out_ << "\r\x1b[K" << std::flush;
  shown_ = false;
}

}  // namespace hins::sim
