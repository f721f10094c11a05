// Console of hosted (Linux) firmware builds: stderr, unbuffered, so diagnostics interleave
// correctly with a simulator's own output.
#include <cstdio>

#include "hal/hal.hpp"

namespace hal {
void console_write(const char* text) { std::fputs(text, stderr); }
}  // namespace hal
