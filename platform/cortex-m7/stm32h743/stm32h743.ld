/* STM32H743ZI (NUCLEO-H743ZI2): 2 MiB flash at 0x08000000 (booting through its alias at 0),
 * the hot state in the 128 KiB DTCM at 0x20000000 (zero wait states, not cached, not shared
 * with any DMA master): .data, .bss, .noinit and the stack. AXI SRAM (512 KiB at 0x24000000)
 * is unused. No heap: no heap section, no _sbrk, and the ASSERTs below (docs/cortex-m7.md).
 * NOT YET RUN ON HARDWARE. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 2M
  DTCM  (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  AXI   (rwx) : ORIGIN = 0x24000000, LENGTH = 512K
}

ENTRY(hins_reset_handler)
HINS_STACK_SIZE = 16K;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    KEEP(*(.isr_vector_irq))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(8);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .data : ALIGN(8)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end = .;
  } > DTCM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > DTCM

  .noinit (NOLOAD) : ALIGN(8) { *(.noinit .noinit.*) } > DTCM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . += HINS_STACK_SIZE;
    __stack_top = .;
  } > DTCM
}

ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(free) && !DEFINED(_free_r) && !DEFINED(calloc)
       && !DEFINED(realloc), "hins: an allocator (malloc/free) was linked in; the flight image has no heap")
ASSERT(!DEFINED(_Znwj) && !DEFINED(_Znaj) && !DEFINED(_ZnwjRKSt9nothrow_t) && !DEFINED(_ZnajRKSt9nothrow_t),
       "hins: operator new was linked in; the flight image has no heap")
ASSERT(!DEFINED(__cxa_allocate_exception) && !DEFINED(__cxa_throw) && !DEFINED(__cxa_atexit)
       && !DEFINED(__cxa_guard_acquire), "hins: C++ runtime support (__cxa_*) was linked in")
