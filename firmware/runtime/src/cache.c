/* Data and instruction cache maintenance by address range (32-byte lines). */
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/mmio.h>
#include <stdint.h>

#define LINE 32u

void rt_dcache_flush(const void *addr, size_t bytes) {
  uintptr_t a = (uintptr_t)addr & ~(uintptr_t)(LINE - 1);
  const uintptr_t end = (uintptr_t)addr + bytes;
  for (; a < end; a += LINE) __asm__ volatile("FLUSH [%0];" ::"a"(a) : "memory");
  rt_ssync();
}

void rt_dcache_invalidate(const void *addr, size_t bytes) {
  uintptr_t a = (uintptr_t)addr & ~(uintptr_t)(LINE - 1);
  const uintptr_t end = (uintptr_t)addr + bytes;
  for (; a < end; a += LINE) __asm__ volatile("FLUSHINV [%0];" ::"a"(a) : "memory");
  rt_ssync();
}

void rt_icache_invalidate(const void *addr, size_t bytes) {
  uintptr_t a = (uintptr_t)addr & ~(uintptr_t)(LINE - 1);
  const uintptr_t end = (uintptr_t)addr + bytes;
  for (; a < end; a += LINE) __asm__ volatile("IFLUSH [%0];" ::"a"(a) : "memory");
  rt_ssync();
}

int rt_caches_enabled(void) {
  return (mmr_read32(IMEM_CONTROL) & IMEM_IMC) != 0 ||
         (mmr_read32(DMEM_CONTROL) & DMEM_DMC_AB_CACHE) != 0;
}
