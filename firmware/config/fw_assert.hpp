#pragma once
// The firmware's one assertion hook. eigen_assert (see eigen_config.hpp) and the firmware's own
// invariants call it. Each build links exactly one definition:
//   target (hal/target):  record the site, stop the motors, trap;
//   host programs:        print the site and abort;
//   unit tests:           record the site so the test harness fails the current test.
// It is deliberately not [[noreturn]]: the test definition returns so that no exception has to
// unwind through code built with -fno-exceptions.
namespace fw {
void assert_failed(const char* file, int line, const char* expression);
}  // namespace fw

#define FW_ASSERT(condition) \
  ((condition) ? static_cast<void>(0) : ::fw::assert_failed(__FILE__, __LINE__, #condition))
