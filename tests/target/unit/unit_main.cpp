// The runner of the core's host-free unit suites on the target (tests/target/unit/gtest/gtest.h).
// Prints each test through semihosting and exits with the number of failed tests.
#include <gtest/gtest.h>

#include "hins/m7/cortex_m7.hpp"
#include "hins/m7/semihosting.hpp"

namespace {

namespace sh = hins::m7::semihosting;

struct Entry {
  const char* suite;
  const char* name;
  testing::Test* test;
};
constexpr int kMaxTests = 256;
Entry g_tests[kMaxTests];
int g_count = 0;
bool g_overflow = false;
int g_failures_in_test = 0;

void print_int(int v) {
  char b[12];
  int n = 0;
  if (v < 0) {
    sh::write0("-");
    v = -v;
  }
  do {
    b[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  char out[12];
  for (int i = 0; i < n; ++i) out[i] = b[n - 1 - i];
  out[n] = '\0';
  sh::write0(out);
}

}  // namespace

namespace testing::internal {
void register_test(const char* suite, const char* name, Test* test) {
  if (g_count == kMaxTests) {
    g_overflow = true;
    return;
  }
  g_tests[g_count++] = {suite, name, test};
}
void print_failure(const char* file, int line, const char* text) {
  ++g_failures_in_test;
  sh::write0("  FAILED ");
  sh::write0(file);
  sh::write0(":");
  print_int(line);
  sh::write0(": ");
  sh::write0(text);
  sh::write0("\n");
}
}  // namespace testing::internal

// Some suites print what they measured with std::printf. newlib's printf would bring stdio and
// its buffers from the heap (the link refuses it), so this one writes the format text only,
// through semihosting: the values are not formatted on the target.
extern "C" int printf(const char* format, ...) {
  sh::write0(format);
  return 0;
}

int hins_main() {
  // A test that faulted was recorded and the watchdog reset the board (mps2 board.cpp): report it.
  if (const hins::m7::FaultRecord* f = hins::m7::last_fault()) {
    sh::write0("FAULT in a test: exception ");
    print_int(static_cast<int>(f->exception));
    sh::write0("\n");
    sh::exit(254);
  }
  if (g_overflow) {
    sh::write0("more than 256 tests registered\n");
    sh::exit(255);
  }
  int failed = 0;
  for (int i = 0; i < g_count; ++i) {
    g_failures_in_test = 0;
    g_tests[i].test->SetUp();
    g_tests[i].test->TestBody();
    g_tests[i].test->TearDown();
    sh::write0(g_failures_in_test == 0 ? "[  OK  ] " : "[FAILED] ");
    sh::write0(g_tests[i].suite);
    sh::write0(".");
    sh::write0(g_tests[i].name);
    sh::write0("\n");
    if (g_failures_in_test != 0) ++failed;
  }
  sh::write0("target unit tests: ");
  print_int(g_count);
  sh::write0(" run, ");
  print_int(failed);
  sh::write0(" failed\n");
  sh::exit(failed);
}
