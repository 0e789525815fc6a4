// One chip's timing front end on synthetic FIFO data (no device model): an emulated chip with
// its own period and phase, whose samples are interval averages centred D samples before their
// data-ready time, drained every 10 ms with a watermark edge per drain.
#include "hins/sensing/chip_front_end.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using hins::sensing::ChipFrontEnd;
using hins::sensing::ChipTiming;
using hins::sensing::WindowQuality;

struct EmulatedChip {
  double period_us, phase_us, delay_samples;
  std::function<double(double)> x;  // the signal at time t (µs)
  int watermark = 5;
  std::int64_t next = 0;  // next sample to deliver
  // Sample k: written at t_k, the mean of x over its interval centred at t_k − D·T (exact for
  // the linear and quadratic signals used here by Simpson's rule).
  double t_of(std::int64_t k) const { return phase_us + period_us * static_cast<double>(k); }
  double value(std::int64_t k) const {
    const double c = t_of(k) - delay_samples * period_us, h = 0.5 * period_us;
    return (x(c - h) + 4.0 * x(c) + x(c + h)) / 6.0;
  }
  // One cycle: drain everything written by now, then the edges of the drain before.
  void cycle(ChipFrontEnd& fe, std::int64_t now_us, bool drop_edge = false) {
    const std::int64_t first = next;
    fe.begin_read(now_us);
    while (t_of(next) <= static_cast<double>(now_us)) {
      const double v = value(next++);
      fe.push(&v, 0);
    }
    fe.end_read();
    // The edge of this cycle's FIFO fill: the watermark-th sample after the previous drain.
    const std::int64_t e = first + watermark - 1;
    if (!drop_edge && e < next) fe.edge(std::llround(t_of(e)));
    fe.finish_cycle();
  }
};

void run(EmulatedChip& chip, ChipFrontEnd& fe, int cycles, std::int64_t& now) {
  for (int n = 0; n < cycles; ++n) chip.cycle(fe, now += 10000);
}

// Linear signal: the average over any window is the value at its mid-time, exactly, whatever
// the chip's period, phase and delay, including windows that cut samples in two.
TEST(ChipFrontEnd, AveragesOfALinearSignalAreItsMidWindowValue) {
  for (const double period : {990.1, 1000.0, 1010.1}) {
    EmulatedChip chip{period, 317.0, 2.0, [](double t) { return 3.0 + 2.5e-3 * t; }};
    ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
    fe.restart(0);
    std::int64_t now = 0;
    run(chip, fe, 5, now);
    for (int n = 0; n < 50; ++n) {
      chip.cycle(fe, now += 10000);
      const std::int64_t to = now - 10000, from = to - 10000;
      double avg = 0;
      WindowQuality q;
      ASSERT_TRUE(fe.average(from, to, &avg, q));
      EXPECT_EQ(q.extrapolated_us, 0.0);
      // Edge times are rounded to the µs. With a period this close to rational the rounding
      // errors of successive marks repeat instead of averaging out: up to 1 µs of phase and
      // slope error remain (2.5e-3 per µs).
      EXPECT_NEAR(avg, chip.x(0.5 * static_cast<double>(from + to)), 2.5e-3) << "period " << period;
    }
  }
}

// With no latency the window runs up to the drain: its tail (≈D·T + T/2) is not yet delivered
// and is extrapolated along the last sample's slope: still exact for a linear signal.
TEST(ChipFrontEnd, ExtrapolatesTheUndeliveredTailLinearly) {
  EmulatedChip chip{1004.0, 55.0, 2.0, [](double t) { return -1.0 + 4e-3 * t; }};
  ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
  fe.restart(0);
  std::int64_t now = 0;
  run(chip, fe, 5, now);
  chip.cycle(fe, now += 10000);
  double avg = 0;
  WindowQuality q;
  ASSERT_TRUE(fe.average(now - 10000, now, &avg, q));
  EXPECT_GT(q.extrapolated_us, 1500.0);
  EXPECT_LT(q.extrapolated_us, 3600.0);
  EXPECT_NEAR(avg, chip.x(now - 5000.0), 2e-3);
}

// Curvature: a parabola spanning 100 m/s² over the window. A split sample uses its local slope,
// so the error is second order in the sample period and small against 20-bit resolution.
TEST(ChipFrontEnd, AQuadraticSignalIsAveragedToSecondOrder) {
  auto x = [](double t) { return 1e-9 * (t - 3e5) * (t - 3e5); };  // m/s², t in µs
  EmulatedChip chip{997.0, 400.0, 2.0, x};
  ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
  fe.restart(0);
  std::int64_t now = 0;
  run(chip, fe, 5, now);
  double worst = 0;
  for (int n = 0; n < 40; ++n) {
    chip.cycle(fe, now += 10000);
    const double to = static_cast<double>(now - 10000), from = to - 10000;
    // Exact mean of the parabola over (from, to].
    auto F = [](double t) { return 1e-9 * std::pow(t - 3e5, 3) / 3.0; };
    const double exact = (F(to) - F(from)) / (to - from);
    double avg = 0;
    WindowQuality q;
    ASSERT_TRUE(fe.average(now - 20000, now - 10000, &avg, q));
    worst = std::max(worst, std::abs(avg - exact));
  }
  EXPECT_LT(worst, 2e-5);  // 20-bit ADXL355 at ±8 g: 1.5e-4 m/s² per LSB
}

TEST(ChipFrontEnd, ALostWatermarkEdgeIsCountedAndTheClockHolds) {
  EmulatedChip chip{1000.0, 10.0, 2.0, [](double t) { return 1e-3 * t; }};
  ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
  fe.restart(0);
  std::int64_t now = 0;
  run(chip, fe, 5, now);
  ASSERT_EQ(fe.missing_edges(), 0u);
  chip.cycle(fe, now += 10000, /*drop_edge=*/true);
  chip.cycle(fe, now += 10000);
  EXPECT_EQ(fe.missing_edges(), 1u);
  EXPECT_EQ(fe.timeline_restarts(), 0u);
  EXPECT_TRUE(fe.timeline().locked());
}

TEST(ChipFrontEnd, StuckOutputIsRecognised) {
  EmulatedChip chip{1000.0, 10.0, 2.0, [](double) { return 0.125; }};
  ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
  fe.restart(0);
  std::int64_t now = 0;
  run(chip, fe, 4, now);
  EXPECT_FALSE(fe.stuck());  // 40 identical samples: not yet
  run(chip, fe, 2, now);
  EXPECT_TRUE(fe.stuck());
}

TEST(ChipFrontEnd, NothingIsAveragedBeforeTheClockLocks) {
  EmulatedChip chip{1000.0, 10.0, 2.0, [](double t) { return t; }};
  ChipFrontEnd fe(1, ChipTiming{1000.0, 2.0, 5});
  fe.restart(0);
  std::int64_t now = 0;
  double avg = 0;
  WindowQuality q;
  chip.cycle(fe, now += 10000);  // one edge: a phase, no period yet
  EXPECT_FALSE(fe.average(0, 10000, &avg, q));
  chip.cycle(fe, now += 10000);
  EXPECT_TRUE(fe.average(0, 10000, &avg, q));
}

}  // namespace
