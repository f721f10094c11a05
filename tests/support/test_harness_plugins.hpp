#pragma once
// Test-run plumbing shared by every test binary (see test_main.cpp).
#include <Eigen/Core>

namespace test_support {

// Permits Eigen heap allocation for the lifetime of the object. Only host-only code under test
// (the MuJoCo reference, for instance) may need it; firmware code never does.
class ScopedAllowEigenHeap {
 public:
  ScopedAllowEigenHeap() : previous_(Eigen::internal::is_malloc_allowed()) {
    Eigen::internal::set_is_malloc_allowed(true);
  }
  ~ScopedAllowEigenHeap() { Eigen::internal::set_is_malloc_allowed(previous_); }
  ScopedAllowEigenHeap(const ScopedAllowEigenHeap&) = delete;
  ScopedAllowEigenHeap& operator=(const ScopedAllowEigenHeap&) = delete;

 private:
  bool previous_;
};

// Number of fw::assert_failed calls since the current test started (lets a test that provokes an
// assertion on purpose check for it and then clear it).
int assertion_count();
void clear_assertions();

}  // namespace test_support
