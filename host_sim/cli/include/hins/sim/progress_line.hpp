#pragma once
// The progress line of a long run on a terminal's stderr: simulated time flown, share done and
// an estimate of the time left, redrawn in place at most a few times a second and erased at
// the end. hins-sim shows it only when stderr is a terminal and --quiet is not given, so logs
// of a batch job and every output file are unaffected.
#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace hins::sim {

class ProgressLine {
 public:
  // label: "run seed"; total_s: the flight's length, when known (a replay's is not).
  ProgressLine(std::ostream& out, bool enabled, std::string label, std::optional<double> total_s);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { finish(); }

  // The flight reached t_us of simulated time, elapsed_s of wall time after the start.
  void update(std::int64_t t_us, double elapsed_s);
  // Wall time since construction, s.
  double elapsed_s() const;
  // Erases the line (once).
  void finish();

  // The text of the line for the given state (no control characters).
  static std::string text(const std::string& label, double t_s, std::optional<double> total_s, double elapsed_s);

 private:
  std::ostream& out_;
  bool enabled_;
  bool shown_ = false;
  std::string label_;
  std::optional<double> total_s_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_draw_s_ = -1;
};

}  // namespace hins::sim
