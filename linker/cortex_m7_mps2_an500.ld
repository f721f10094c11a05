/* Cassie firmware image for an ARM Cortex-M7 with double-precision FPU.
 *
 * Memory map of the ARM MPS2 AN500 FPGA image (Cortex-M7), as emulated by QEMU's mps2-an500:
 * SSRAM1 at 0x00000000 holds the image and serves as flash; SSRAM2/3 at 0x20000000 is data RAM.
 * The lengths are deliberately those of a typical Cortex-M7 microcontroller (2 MiB flash,
 * 512 KiB RAM) rather than the FPGA board's larger RAMs, so that the budgets enforced here are
 * the ones a real board would impose.
 *
 * There is no heap section: nothing may allocate (tools/check_no_heap.sh enforces it on the ELF).
 */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 2048K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 512K
}

STACK_SIZE = 32K;   /* main stack (MSP); interrupts run on it too. See tools/stack_report.py. */

ENTRY(Reset_Handler)

SECTIONS
{
  /* The vector table must be first: the core reads the initial SP and the reset vector from
   * address 0 (VTOR resets to 0). */
  .isr_vector : ALIGN(4)
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*); __exidx_end = .; } > FLASH

  /* Static constructors, run by the startup code before main. */
  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  /* The stack comes first in RAM, so that an overflow runs off the bottom of RAM into unmapped
   * memory and faults, instead of silently corrupting .data/.bss. 8-byte aligned (AAPCS). */
  .stack (NOLOAD) : ALIGN(8)
  {
    _sstack = .;
    . = . + STACK_SIZE;
    . = ALIGN(8);
    _estack = .;
  } > RAM

  /* Initialised data: stored in flash (LMA), copied to RAM (VMA) by the startup code. */
  _sidata = LOADADDR(.data);
  .data : ALIGN(8)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(8);
    _edata = .;
  } > RAM AT > FLASH

  /* Zero-initialised data, cleared by the startup code. */
  .bss (NOLOAD) : ALIGN(8)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    _ebss = .;
  } > RAM

  ASSERT(_sstack == ORIGIN(RAM), "the stack must start at the bottom of RAM (overflow must fault)")
  ASSERT(_ebss <= ORIGIN(RAM) + LENGTH(RAM), "RAM budget exceeded: stack + .data + .bss > RAM")
  ASSERT(_sidata + (_edata - _sdata) <= ORIGIN(FLASH) + LENGTH(FLASH), "flash budget exceeded")

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
