/* L1 cache maintenance for DMA buffers in cacheable SDRAM: flush before a
 * DMA reads memory the core wrote, invalidate before the core reads what a
 * DMA wrote (32-byte lines; FLUSH/FLUSHINV/IFLUSH). */
#ifndef ORGSIM_RT_CACHE_H
#define ORGSIM_RT_CACHE_H

#include <stddef.h>

void rt_dcache_flush(const void *addr, size_t bytes);
void rt_dcache_invalidate(const void *addr, size_t bytes); /* FLUSHINV: dirty lines written back */
void rt_icache_invalidate(const void *addr, size_t bytes);

/* Whether the start-up enabled the caches (IMEM/DMEM_CONTROL). */
int rt_caches_enabled(void);

#endif /* ORGSIM_RT_CACHE_H */
