#include "hal/target/semihosting.hpp"

#include <cstdint>

namespace hal::target {

namespace {
constexpr uint32_t kSysWrite0 = 0x04;
constexpr uint32_t kSysExit = 0x18;
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;
constexpr uint32_t kAdpStoppedRunTimeErrorUnknown = 0x20023;

uint32_t semihosting_call(uint32_t operation, const void* argument) {
  register uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
}  // namespace

void semihosting_write(const char* text) { semihosting_call(kSysWrite0, text); }

void semihosting_exit(bool success) {
  // On 32-bit ARM, SYS_EXIT takes the reason code itself as its argument.
  const uint32_t reason = success ? kAdpStoppedApplicationExit : kAdpStoppedRunTimeErrorUnknown;
  semihosting_call(kSysExit, reinterpret_cast<const void*>(static_cast<uintptr_t>(reason)));
  for (;;) asm volatile("udf #0");
}

}  // namespace hal::target
