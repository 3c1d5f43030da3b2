/* Memory layout of the firmware runtime's apps (docs/firmware.md "Memory
 * layout"), for a BF537 with the CM-BF537E's 32 MB SDRAM:
 *
 *   L1 instruction SRAM 0xFFA00000, 48 KB: start-up, event vectors, the
 *     runtime's boot code (which runs before SDRAM works) and .l1.text of
 *     the app. 0xFFA10000-0xFFA13FFF is instruction cache.
 *   L1 data bank A 0xFF800000, lower 16 KB: .l1.data / .l1.bss. The upper
 *     16 KB is the data cache (DMEM_CONTROL DMC = bank A cache).
 *   L1 data bank B 0xFF900000, 32 KB: .l1.data.b from the bottom, the stack
 *     (one stack: IVG15 and every event handler) from the top.
 *   Scratchpad 0xFFB00000, 4 KB: .scratch.
 *   SDRAM: the first 4 KB unused, then .text, .rodata, .data, .bss, the
 *     heap up to the end of SDRAM (__heap_end).
 *
 * Every section is loaded at its run address (an ELF loader, or the boot
 * ROM from an LDR stream), so nothing is copied at start-up. */
OUTPUT_FORMAT("elf32-bfin")
OUTPUT_ARCH(bfin)
ENTRY(__start)

MEMORY {
  sdram (rwx)   : ORIGIN = 0x00001000, LENGTH = 0x01FFF000
  l1code (rx)   : ORIGIN = 0xFFA00000, LENGTH = 0xC000
  l1data_a (rw) : ORIGIN = 0xFF800000, LENGTH = 0x4000
  l1data_b (rw) : ORIGIN = 0xFF900000, LENGTH = 0x8000
  scratch (rw)  : ORIGIN = 0xFFB00000, LENGTH = 0x1000
}

__stack_size = DEFINED(__stack_size) ? __stack_size : 0x4000;
/* Cache switches for boot.c (-Wl,--defsym=__rt_dcache_policy=1 ...):
 * data cache 0 write-back, 1 write-through, 2 off; instruction cache 1 on,
 * 0 off. */
__rt_dcache_policy = DEFINED(__rt_dcache_policy) ? __rt_dcache_policy : 0;
__rt_icache = DEFINED(__rt_icache) ? __rt_icache : 1;

SECTIONS {
  .l1.text : ALIGN(8) {
    __l1_text_start = .;
    KEEP(*(.text.start))
    KEEP(*(.l1.text.vectors))
    *(.l1.text .l1.text.*)
    . = ALIGN(8);
    __l1_text_end = .;
  } > l1code

  .text : ALIGN(8) {
    *(.text .text.*)
  } > sdram
  .rodata : ALIGN(32) {
    KEEP(*(.rodata.orgsim_runtime))
    *(.rodata .rodata.*)
  } > sdram
  .data : ALIGN(32) {
    *(.data .data.*)
    *(.sdata .sdata.*)
  } > sdram
  .bss (NOLOAD) : ALIGN(32) {
    __bss_start = .;
    *(.bss .bss.*)
    *(.sbss .sbss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > sdram

  .l1.data : ALIGN(4) {
    *(.l1.data .l1.data.*)
  } > l1data_a
  .l1.bss (NOLOAD) : ALIGN(4) {
    __l1_bss_start = .;
    *(.l1.bss .l1.bss.*)
    . = ALIGN(4);
    __l1_bss_end = .;
  } > l1data_a

  .l1.data.b : ALIGN(4) {
    *(.l1.data.b .l1.data.b.*)
    . = ALIGN(4);
    __l1_data_b_end = .;
  } > l1data_b

  .scratch (NOLOAD) : ALIGN(4) {
    *(.scratch .scratch.*)
  } > scratch

  /DISCARD/ : { *(.eh_frame) *(.init) *(.fini) *(.ctors) *(.dtors) *(.comment) }

  __stack_top = ORIGIN(l1data_b) + LENGTH(l1data_b);
  __stack_limit = __stack_top - __stack_size;
  __heap_start = ALIGN(__bss_end, 32);
  __heap_end = ORIGIN(sdram) + LENGTH(sdram);
}
ASSERT(__l1_data_b_end <= __stack_limit, "L1 data bank B: .l1.data.b overlaps the stack")
