// The firmware's main loop, shared by every build: the target's startup code calls
// firmware_main() after reset, and hosted programs call it from their own main() once they have
// configured their backend (hal/udp/). The backend is chosen at link time (hal/hal.hpp).
#include "firmware/firmware.hpp"
#include "hal/hal.hpp"

int firmware_main() {
  if (hal::init() != hal::Status::kOk) {
    hal::console_write("hal::init failed\n");
    return 1;
  }
  fw::firmware_init();
  while (!hal::should_stop()) {
    hal::wait_next_tick();
    fw::firmware_tick();
  }
  fw::firmware_report();
  return 0;
}
