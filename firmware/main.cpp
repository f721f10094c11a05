// The firmware's main loop, shared by the bare-metal target and POSIX programs (the backend is
// chosen at link time, see hal/hal.hpp). The target's startup code calls firmware_main()
// directly; hosted programs enter through main().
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

#if !defined(CASSIE_TARGET_BUILD)
int main() { return firmware_main(); }
#endif
