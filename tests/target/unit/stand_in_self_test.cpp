// The gtest stand-in's own check (target_unit_stand_in_detects_failures): of these four tests
// exactly two must fail, so the image must exit with status 2. A stand-in whose assertions
// could not fail would pass every suite.
#include <gtest/gtest.h>

namespace {

int g_after_fatal = 0;

TEST(StandIn, PassingAssertionsPass) {
  EXPECT_EQ(2 + 2, 4);
  EXPECT_NEAR(0.1 + 0.2, 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(0.1 + 0.2, 0.3);  // within 4 ulp
  ASSERT_TRUE(true);
}

TEST(StandIn, AFailingExpectationFailsTheTest) {
  EXPECT_LT(3, 2) << "three is not below two";
}

TEST(StandIn, AFatalAssertionEndsTheTest) {
  ASSERT_FALSE(true);
  g_after_fatal = 1;  // never reached
}

TEST(StandIn, TheFatalAssertionReturned) { EXPECT_EQ(g_after_fatal, 0); }

}  // namespace
