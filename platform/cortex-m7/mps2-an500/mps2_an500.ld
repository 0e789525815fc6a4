/* mps2-an500 (qemu-system-arm -M mps2-an500): code in ZBT SSRAM1 at 0 (the image's "flash"),
 * data in ZBT SSRAM2/3 at 0x20000000. The regions are the board's; the budgets (flash 256 KiB,
 * static RAM 128 KiB) are checked by tests/target/check_budgets.py, not here.
 * No heap: there is no heap section and no _sbrk; the ASSERTs below fail the link of any
 * image that pulls in an allocator (docs/cortex-m7.md). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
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
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  .noinit (NOLOAD) : ALIGN(8) { *(.noinit .noinit.*) } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . += HINS_STACK_SIZE;
    __stack_top = .;
  } > RAM

}

ASSERT(!DEFINED(malloc) && !DEFINED(_malloc_r) && !DEFINED(free) && !DEFINED(_free_r) && !DEFINED(calloc)
       && !DEFINED(realloc), "hins: an allocator (malloc/free) was linked in; the flight image has no heap")
ASSERT(!DEFINED(_Znwj) && !DEFINED(_Znaj) && !DEFINED(_ZnwjRKSt9nothrow_t) && !DEFINED(_ZnajRKSt9nothrow_t),
       "hins: operator new was linked in; the flight image has no heap")
ASSERT(!DEFINED(__cxa_allocate_exception) && !DEFINED(__cxa_throw) && !DEFINED(__cxa_atexit)
       && !DEFINED(__cxa_guard_acquire), "hins: C++ runtime support (__cxa_*) was linked in")
