// fw::assert_failed for hosted firmware programs: an assertion is a firmware defect, so report
// the site and abort (the robot link's own 10 ms timeout then cuts the motors). Unit tests link
// their own definition instead (tests/support/test_main.cpp), which is why this is a file of its
// own: the linker only pulls it from the archive when nothing else defines the symbol.
#include <cstdio>
#include <cstdlib>

#include "firmware/config/fw_assert.hpp"

namespace fw {
void assert_failed(const char* file, int line, const char* expression) {
  std::fprintf(stderr, "firmware assertion failed: %s:%d: %s\n", file, line, expression);
  std::abort();
}
}  // namespace fw
