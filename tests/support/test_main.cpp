// Entry point of every test binary. Besides running CppUTest it
//  - forbids Eigen heap allocation around every test (EIGEN_RUNTIME_NO_MALLOC, see
//    firmware/config/eigen_config.hpp) and turns any fw::assert_failed — an Eigen allocation, a
//    bounds violation, a firmware invariant — into a failure of the test that caused it;
//  - counts tests and prints one machine-readable line that tools/run_tests.sh sums up;
//  - runs without CppUTest's own new/delete leak detector: MuJoCo keeps process-wide caches that
//    it reports as leaks, and the sanitized build's LeakSanitizer checks leaks properly.
#include <Eigen/Core>
#include <cstdio>
#include <cstring>

#include "tests/support/test_harness_plugins.hpp"

#include "CppUTest/CommandLineTestRunner.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"
#include "CppUTest/TestPlugin.h"
#include "CppUTest/TestRegistry.h"

namespace {

struct AssertionRecord {
  int count = 0;
  char first_site[512] = {};
};
AssertionRecord g_assertions;

class FirmwareRulesPlugin : public TestPlugin {
 public:
  FirmwareRulesPlugin() : TestPlugin("FirmwareRules") {}

  void preTestAction(UtestShell&, TestResult& result) override {
    failures_before_ = result.getFailureCount();
    test_support::clear_assertions();
    Eigen::internal::set_is_malloc_allowed(false);
  }

  void postTestAction(UtestShell& test, TestResult& result) override {
    Eigen::internal::set_is_malloc_allowed(true);
    if (g_assertions.count > 0) {
      char message[700];
      std::snprintf(message, sizeof message, "%d firmware assertion(s); first: %s",
                    g_assertions.count, g_assertions.first_site);
      TestFailure failure(&test, test.getFile().asCharString(), test.getLineNumber(), message);
      result.addFailure(failure);
      test_support::clear_assertions();
    }
    if (result.getFailureCount() > failures_before_) {
      ++failed_;
    } else {
      ++passed_;
    }
  }

  int passed() const { return passed_; }
  int failed() const { return failed_; }

 private:
  size_t failures_before_ = 0;
  int passed_ = 0;
  int failed_ = 0;
};

}  // namespace

namespace fw {
void assert_failed(const char* file, int line, const char* expression) {
  if (g_assertions.count++ == 0) {
    std::snprintf(g_assertions.first_site, sizeof g_assertions.first_site, "%s:%d: %s", file, line,
                  expression);
  }
}
}  // namespace fw

namespace test_support {
int assertion_count() { return g_assertions.count; }
void clear_assertions() {
  g_assertions.count = 0;
  g_assertions.first_site[0] = '\0';
}
}  // namespace test_support

int main(int argc, char** argv) {
  MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
  static FirmwareRulesPlugin plugin;
  TestRegistry* registry = TestRegistry::getCurrentRegistry();
  registry->installPlugin(&plugin);
  int result = 0;
  {
    CommandLineTestRunner runner(argc, argv, registry);
    result = runner.runAllTestsMain();
  }
  std::printf("TEST-COUNTS %d %d\n", plugin.passed(), plugin.failed());
  return result;
}
