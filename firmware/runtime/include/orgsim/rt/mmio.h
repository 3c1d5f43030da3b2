/* Memory-mapped register access for the firmware runtime. System MMRs have
 * a fixed width (16 or 32 bits, ADSP-BF537 Hardware Reference); an access of
 * the wrong width is a bus error, so every access names its width. */
#ifndef ORGSIM_RT_MMIO_H
#define ORGSIM_RT_MMIO_H

#include <stdint.h>

static inline uint16_t mmr_read16(uint32_t addr) { return *(volatile uint16_t *)addr; }
static inline uint32_t mmr_read32(uint32_t addr) { return *(volatile uint32_t *)addr; }
static inline void mmr_write16(uint32_t addr, uint16_t v) { *(volatile uint16_t *)addr = v; }
static inline void mmr_write32(uint32_t addr, uint32_t v) { *(volatile uint32_t *)addr = v; }
static inline void mmr_set16(uint32_t addr, uint16_t bits) {
  mmr_write16(addr, mmr_read16(addr) | bits);
}
static inline void mmr_clear16(uint32_t addr, uint16_t bits) {
  mmr_write16(addr, mmr_read16(addr) & (uint16_t)~bits);
}

/* Completes pending system writes (SSYNC) / core state changes (CSYNC). */
static inline void rt_ssync(void) { __builtin_bfin_ssync(); }
static inline void rt_csync(void) { __builtin_bfin_csync(); }

/* Disables interrupts and returns the previous IMASK (CLI) / restores it
 * (STI). */
static inline uint32_t rt_irq_save(void) {
  uint32_t imask;
  __asm__ volatile("CLI %0;" : "=d"(imask)::"memory");
  return imask;
}
static inline void rt_irq_restore(uint32_t imask) {
  __asm__ volatile("STI %0;" ::"d"(imask) : "memory");
}

/* CYCLES: core clock cycles since reset (crt0 sets SYSCFG.CCEN). */
static inline uint32_t rt_cycles(void) {
  uint32_t c;
  __asm__ volatile("%0 = CYCLES;" : "=d"(c));
  return c;
}
static inline uint64_t rt_cycles64(void) {
  uint32_t lo, hi;
  __asm__ volatile("%0 = CYCLES; %1 = CYCLES2;" : "=&d"(lo), "=d"(hi));
  return (uint64_t)hi << 32 | lo;
}

/* Places a function in L1 instruction SRAM (one-cycle fetch, no cache
 * misses). Such a function must not call code in SDRAM directly (a CALL
 * reaches +-16 MB): call through a function pointer or mark the callee
 * __attribute__((longcall)). */
#define RT_L1_TEXT __attribute__((section(".l1.text")))
/* Data in L1 data SRAM bank A (lower 16 KB; the upper half is data cache). */
#define RT_L1_DATA __attribute__((section(".l1.data")))
/* Zero-initialised data in L1 data SRAM bank A. */
#define RT_L1_BSS __attribute__((section(".l1.bss")))
/* Data in L1 data bank B (shared with the stack, which grows down from its top). */
#define RT_L1_DATA_B __attribute__((section(".l1.data.b")))

#endif /* ORGSIM_RT_MMIO_H */
