/* Memory layout of vision_bench.elf (bare metal in the operating
 * environment: a platform module with module.core.caches=all, as `orgsim
 * bench vision` runs it, or orgsim-run --environment operating --caches
 * all; see docs/vision.md "Benchmark").
 *
 * Code, constants, data, heap and stack in SDRAM, as under uClinux on the
 * SRV-1 (32 MB board SDRAM, thesis 3.1.1); the first 4 KB stay free so that
 * a jump to address 0 still hits orgsim-run's EMUEXCPT guard. The I-cache
 * and the D-cache cover SDRAM.
 *
 * L1 data SRAM for frames placed in L1: with the data cache on, bank A's
 * upper 16 KB (0xFF804000-0xFF807FFF) are cache ways (DMEM_CONTROL
 * ACACHE_BSRAM, which is how caches=all behaves: one 16 KB
 * data cache bank). The program may use bank A's lower 16 KB and all 32 KB
 * of bank B. The 4 KB scratchpad holds the command line; not used. */
OUTPUT_FORMAT("elf32-bfin")
OUTPUT_ARCH(bfin)
ENTRY(__start)

MEMORY {
  sdram (rwx) : ORIGIN = 0x00001000, LENGTH = 0x01FFF000
}

SECTIONS {
  .text : {
    *(.text.start)
    *(.text .text.*)
  } > sdram
  .rodata : ALIGN(4) {
    *(.rodata .rodata.*)
  } > sdram
  .data : ALIGN(4) {
    *(.data .data.*)
    *(.sdata .sdata.*)
  } > sdram
  .bss (NOLOAD) : ALIGN(4) {
    __bss_start = .;
    *(.bss .bss.*)
    *(.sbss .sbss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > sdram
  /DISCARD/ : { *(.eh_frame) *(.init) *(.fini) *(.ctors) *(.dtors) }

  __heap_start = ALIGN(__bss_end, 32);
  __stack_top = ORIGIN(sdram) + LENGTH(sdram);
  __heap_end = __stack_top - 0x10000;   /* 64 KB of stack */

  __l1_a_start = 0xFF800000;
  __l1_a_end = 0xFF804000;
  __l1_b_start = 0xFF900000;
  __l1_b_end = 0xFF908000;
}
