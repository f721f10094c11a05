// fw::assert_failed for the gait optimizer programs (the dynamics headers route eigen_assert here).
// Alone in its file so the archive member is only pulled in by programs that define no handler of
// their own (the unit tests define theirs in tests/support/test_main.cpp).
#include <cstdio>
#include <cstdlib>

#include "firmware/config/fw_assert.hpp"

namespace fw {
void assert_failed(const char* file, int line, const char* expression) {
  std::fprintf(stderr, "assertion failed: %s:%d: %s\n", file, line, expression);
  std::abort();
}
}  // namespace fw
