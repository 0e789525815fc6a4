// The progress line: what it says, that it redraws in place at most 4 times a second, that it
// erases itself, and that disabled (not a terminal, --quiet) it writes nothing at all.
#include <gtest/gtest.h>

#include <sstream>

#include "hins/sim/progress_line.hpp"

namespace hins::sim {
namespace {

TEST(ProgressLine, SaysTheShareDoneAndTheTimeLeft) {
  // 120 of 930 s after 8 s of wall time: 12.9 %, and 8 * (930 - 120) / 120 = 54 s left.
  EXPECT_EQ(ProgressLine::text("hins-sim run seed", 120.0, 930.0, 8.0),
            "hins-sim run seed: 120.0 / 930.0 s simulated (13 %), 8 s elapsed, about 54 s left");
  EXPECT_EQ(ProgressLine::text("hins-sim replay s.csv", 42.0, std::nullopt, 3.0),
            "hins-sim replay s.csv: 42.0 s simulated, 3 s elapsed");
}

TEST(ProgressLine, RedrawsInPlaceAtMostFourTimesASecondAndErasesItself) {
  std::ostringstream out;
  {
    ProgressLine p(out, true, "run", 100.0);
    p.update(10'000'000, 1.0);
    p.update(20'000'000, 1.1);  // too soon after the last draw
    p.update(30'000'000, 1.3);
    const std::string s = out.str();
    EXPECT_NE(s.find("\r\x1b[Krun: 10.0 / 100.0 s"), std::string::npos) << s;
    EXPECT_EQ(s.find("20.0 / 100.0"), std::string::npos) << s;
    EXPECT_NE(s.find("\r\x1b[Krun: 30.0 / 100.0 s"), std::string::npos) << s;
  }
  EXPECT_EQ(out.str().substr(out.str().size() - 4), "\r\x1b[K");  // erased at the end
}

TEST(ProgressLine, DisabledWritesNothing) {
  std::ostringstream out;
  {
    ProgressLine p(out, false, "run", 100.0);
    p.update(10'000'000, 1.0);
    p.finish();
  }
  EXPECT_TRUE(out.str().empty());
}

}  // namespace
}  // namespace hins::sim
