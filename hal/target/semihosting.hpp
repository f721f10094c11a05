#pragma once
// ARM semihosting (the debugger/QEMU console): the target's only output channel in this build.
namespace hal::target {

void semihosting_write(const char* text);
// Ends the program: exit status 0 for success, 1 otherwise (QEMU exits with it).
[[noreturn]] void semihosting_exit(bool success);

}  // namespace hal::target
