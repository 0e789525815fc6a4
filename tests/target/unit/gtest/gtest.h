#pragma once
// A GoogleTest stand-in for the bare-metal target (tests/target/unit): the subset of the
// assertion macros the core's host-free suites use, with no heap, no exceptions, no RTTI and
// no streams. Tests register in a fixed table from their static constructors (so the run
// also checks the startup's constructor calls); failures print file, line and the expression
// through semihosting; the image's exit status is the number of failed tests. Values streamed
// into a failure message (`<< x`) are accepted and not printed.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace testing {

class Test {
 public:
  virtual ~Test() = default;
  virtual void SetUp() {}
  virtual void TearDown() {}
  virtual void TestBody() = 0;
};

namespace internal {

void register_test(const char* suite, const char* name, Test* test);

// Swallows what a failing assertion streams into its message.
struct Message {
  template <class T>
  Message& operator<<(const T&) {
    return *this;
  }
};
void print_failure(const char* file, int line, const char* text);
inline Message report_failure(const char* file, int line, const char* text) {
  print_failure(file, line, text);
  return Message();
}
struct ReturnFromTest {
  void operator=(const Message&) const {}
};

template <class T>
constexpr auto as_value(const T& v) {
  if constexpr (std::is_enum_v<T>) return static_cast<std::underlying_type_t<T>>(v);
  else return v;
}

inline bool double_eq(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return false;
  if (a == b) return true;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if ((ia < 0) != (ib < 0)) return false;
  const std::int64_t d = ia > ib ? ia - ib : ib - ia;
  return d <= 4;  // GoogleTest's 4 ULPs
}
inline bool float_eq(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return false;
  if (a == b) return true;
  std::int32_t ia, ib;
  std::memcpy(&ia, &a, 4);
  std::memcpy(&ib, &b, 4);
  if ((ia < 0) != (ib < 0)) return false;
  const std::int32_t d = ia > ib ? ia - ib : ib - ia;
  return d <= 4;
}
inline bool str_eq(const char* a, const char* b) {
  if (a == nullptr || b == nullptr) return a == b;
  return std::strcmp(a, b) == 0;
}

}  // namespace internal
}  // namespace testing

#define HINS_GT_CLASS(suite, name) suite##_##name##_Test
#define HINS_GT_DEFINE(suite, name, base)                                                  \
  class HINS_GT_CLASS(suite, name) final : public base {                                   \
   public:                                                                                 \
    HINS_GT_CLASS(suite, name)() { ::testing::internal::register_test(#suite, #name, this); } \
    void TestBody() override;                                                              \
  };                                                                                       \
  [[maybe_unused]] HINS_GT_CLASS(suite, name) HINS_GT_CLASS(suite, name##_instance);       \
  void HINS_GT_CLASS(suite, name)::TestBody()
#define TEST(suite, name) HINS_GT_DEFINE(suite, name, ::testing::Test)
#define TEST_F(fixture, name) HINS_GT_DEFINE(fixture, name, fixture)

#define HINS_GT_CHECK(cond, text, on_fail)                                             \
  if (cond) {                                                                           \
  } else                                                                                \
    on_fail ::testing::internal::report_failure(__FILE__, __LINE__, text)
#define HINS_GT_NONFATAL
#define HINS_GT_FATAL return ::testing::internal::ReturnFromTest() =

#define HINS_GT_BIN(a, op, b, kind) \
  HINS_GT_CHECK(::testing::internal::as_value(a) op ::testing::internal::as_value(b), #a " " #op " " #b, kind)

#define EXPECT_TRUE(c) HINS_GT_CHECK(static_cast<bool>(c), #c, HINS_GT_NONFATAL)
#define EXPECT_FALSE(c) HINS_GT_CHECK(!static_cast<bool>(c), "!(" #c ")", HINS_GT_NONFATAL)
#define EXPECT_EQ(a, b) HINS_GT_BIN(a, ==, b, HINS_GT_NONFATAL)
#define EXPECT_NE(a, b) HINS_GT_BIN(a, !=, b, HINS_GT_NONFATAL)
#define EXPECT_LT(a, b) HINS_GT_BIN(a, <, b, HINS_GT_NONFATAL)
#define EXPECT_LE(a, b) HINS_GT_BIN(a, <=, b, HINS_GT_NONFATAL)
#define EXPECT_GT(a, b) HINS_GT_BIN(a, >, b, HINS_GT_NONFATAL)
#define EXPECT_GE(a, b) HINS_GT_BIN(a, >=, b, HINS_GT_NONFATAL)
#define EXPECT_NEAR(a, b, tol) HINS_GT_CHECK(std::fabs((a) - (b)) <= (tol), "|" #a " - " #b "| <= " #tol, HINS_GT_NONFATAL)
#define EXPECT_DOUBLE_EQ(a, b) HINS_GT_CHECK(::testing::internal::double_eq((a), (b)), #a " == " #b " (4 ulp)", HINS_GT_NONFATAL)
#define EXPECT_FLOAT_EQ(a, b) HINS_GT_CHECK(::testing::internal::float_eq((a), (b)), #a " == " #b " (4 ulp)", HINS_GT_NONFATAL)
#define EXPECT_STREQ(a, b) HINS_GT_CHECK(::testing::internal::str_eq((a), (b)), #a " == " #b, HINS_GT_NONFATAL)

#define ASSERT_TRUE(c) HINS_GT_CHECK(static_cast<bool>(c), #c, HINS_GT_FATAL)
#define ASSERT_FALSE(c) HINS_GT_CHECK(!static_cast<bool>(c), "!(" #c ")", HINS_GT_FATAL)
#define ASSERT_EQ(a, b) HINS_GT_BIN(a, ==, b, HINS_GT_FATAL)
#define ASSERT_NE(a, b) HINS_GT_BIN(a, !=, b, HINS_GT_FATAL)
#define ASSERT_LT(a, b) HINS_GT_BIN(a, <, b, HINS_GT_FATAL)
#define ASSERT_LE(a, b) HINS_GT_BIN(a, <=, b, HINS_GT_FATAL)
#define ASSERT_GT(a, b) HINS_GT_BIN(a, >, b, HINS_GT_FATAL)
#define ASSERT_GE(a, b) HINS_GT_BIN(a, >=, b, HINS_GT_FATAL)
#define ASSERT_NEAR(a, b, tol) HINS_GT_CHECK(std::fabs((a) - (b)) <= (tol), "|" #a " - " #b "| <= " #tol, HINS_GT_FATAL)
