// Reset and exception entry of the Cortex-M7 image.
//
// Order at reset matters: the FPU is enabled before any instruction that could touch it (with
// -mfloat-abi=hard the compiler may use VFP registers even to copy memory), so Reset_Handler is a
// naked function that sets CPACR first and only then enters C++. Then .data is copied from flash,
// .bss zeroed, the stack painted (for the high-water report), static constructors run, firmware_main called.
// firmware_main's return ends the run: memory use is reported over semihosting and the program exits.
#include <cstdint>

#include "hal/target/semihosting.hpp"
#include "hal/target/target_memory.hpp"

int firmware_main();  // firmware/main.cpp

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void Reset_Handler();
void reset_continue();
void Default_Handler();
void HardFault_Handler();
void SysTick_Handler();
}

namespace {
constexpr uint32_t kStackPaint = 0xA5A5A5A5u;

uint32_t current_sp() {
  uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}
}  // namespace

extern "C" __attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88   \n"  // CPACR
      "ldr r1, [r0]          \n"
      "orr r1, r1, #(0xF << 20) \n"  // CP10 and CP11: full access
      "str r1, [r0]          \n"
      "dsb                   \n"
      "isb                   \n"
      "b reset_continue      \n");
}

extern "C" __attribute__((noreturn, used)) void reset_continue() {
  uint32_t* src = &_sidata;
  for (uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  // Paint the unused stack below the current frame (with a margin for this function's frame).
  const uint32_t paint_top = current_sp() - 64;
  for (volatile uint32_t* p = &_sstack; reinterpret_cast<uint32_t>(p) < paint_top;) *p++ = kStackPaint;

  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();

  const int status = firmware_main();
  hal::target::report_memory_use();
  hal::target::semihosting_exit(status == 0);
}

namespace hal::target {
uint32_t stack_bytes_used() {
  const uint32_t* p = &_sstack;
  while (p < &_estack && *p == kStackPaint) ++p;
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&_estack) - reinterpret_cast<uintptr_t>(p));
}
uint32_t stack_bytes_total() {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&_estack) - reinterpret_cast<uintptr_t>(&_sstack));
}
uint32_t data_bytes() {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&_edata) - reinterpret_cast<uintptr_t>(&_sdata));
}
uint32_t bss_bytes() {
  return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&_ebss) - reinterpret_cast<uintptr_t>(&_sbss));
}
}  // namespace hal::target

extern "C" void Default_Handler() {
  hal::target::semihosting_write("unexpected exception\n");
  hal::target::semihosting_exit(false);
}

extern "C" void HardFault_Handler() {
  hal::target::semihosting_write("HardFault (stack overflow, bad access or undefined instruction)\n");
  hal::target::semihosting_exit(false);
}

// ARMv7-M vector table: initial SP, then the 15 system exceptions; external interrupts unused.
using Vector = void (*)();
__attribute__((section(".isr_vector"), used)) const Vector g_vector_table[16] = {
    reinterpret_cast<Vector>(&_estack),  // initial main stack pointer
    Reset_Handler,
    Default_Handler,    // NMI
    HardFault_Handler,  // HardFault
    HardFault_Handler,  // MemManage (not enabled: escalates to HardFault)
    HardFault_Handler,  // BusFault
    HardFault_Handler,  // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    Default_Handler,  // SVCall
    Default_Handler,  // DebugMonitor
    nullptr,
    Default_Handler,  // PendSV
    SysTick_Handler,
};
