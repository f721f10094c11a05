// Negative test of tools/check_no_heap.sh: an image whose firmware_main allocates with `new`
// must be rejected by the heap-symbol check (see `make target-heap-negative`).
#include <cstdint>

namespace {
// The pointer escapes through a volatile global so the compiler cannot elide the allocation.
uint32_t* volatile g_escape = nullptr;
}

int firmware_main() {
  g_escape = new uint32_t[16];
  g_escape[3] = 7;
  return 0;
}
