#pragma once
// Memory use of the running image, from the linker's symbols and the painted stack.
#include <cstdint>

namespace hal::target {

uint32_t data_bytes();
uint32_t bss_bytes();
uint32_t stack_bytes_total();
uint32_t stack_bytes_used();  // high-water mark since reset
void report_memory_use();     // prints the above over semihosting

}  // namespace hal::target
