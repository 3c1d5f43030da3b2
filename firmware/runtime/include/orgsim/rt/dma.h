/* DMA controller (ADSP-BF537 Hardware Reference, "Direct Memory Access"):
 * channels 0-11 (peripherals by PERIPHERAL_MAP) and the memory-DMA streams
 * (channel 12 MDMA_D0, 13 MDMA_S0, 14 MDMA_D1, 15 MDMA_S1). Descriptors
 * are sequences of 16-bit elements in memory, in the order the DMA fetches
 * them; NDSIZE says how many of the next descriptor's elements it loads. */
#ifndef ORGSIM_RT_DMA_H
#define ORGSIM_RT_DMA_H

#include <stddef.h>
#include <stdint.h>

#define DMA_CH_MDMA_D0 12
#define DMA_CH_MDMA_S0 13
#define DMA_CH_MDMA_D1 14
#define DMA_CH_MDMA_S1 15
#define DMA_NDSIZE(n) ((uint16_t)((n) << NDSIZE_SHIFT))

/* Large-model descriptor: NDPL NDPH SAL SAH CONFIG X_COUNT X_MODIFY Y_COUNT
 * Y_MODIFY (9 elements; NDSIZE 9 loads all of the next one). */
struct dma_desc_large {
  uint16_t ndpl, ndph, sal, sah, config, x_count;
  int16_t x_modify;
  uint16_t y_count;
  int16_t y_modify;
};
/* Small-model descriptor: NDPL then the same fields (the next descriptor
 * lies in the same 64 KB page as this one; NDSIZE 8 loads all). */
struct dma_desc_small {
  uint16_t ndpl, sal, sah, config, x_count;
  int16_t x_modify;
  uint16_t y_count;
  int16_t y_modify;
};
/* Descriptor-array element: SAL SAH CONFIG X_COUNT X_MODIFY Y_COUNT
 * Y_MODIFY (contiguous; NDSIZE 7 loads all). */
struct dma_desc_array {
  uint16_t sal, sah, config, x_count;
  int16_t x_modify;
  uint16_t y_count;
  int16_t y_modify;
};

uint32_t dma_base(unsigned ch);

/* Fills a descriptor; `config` is the work unit's DMAx_CONFIG (FLOW and
 * NDSIZE say what follows it). */
void dma_desc_large_set(struct dma_desc_large *d, const void *next, const void *start,
                        uint16_t config, uint16_t x_count, int16_t x_modify, uint16_t y_count,
                        int16_t y_modify);
void dma_desc_small_set(struct dma_desc_small *d, const void *next, const void *start,
                        uint16_t config, uint16_t x_count, int16_t x_modify, uint16_t y_count,
                        int16_t y_modify);
void dma_desc_array_set(struct dma_desc_array *d, const void *start, uint16_t config,
                        uint16_t x_count, int16_t x_modify, uint16_t y_count, int16_t y_modify);

/* Register-programmed work unit (FLOW stop or autobuffer): writes
 * START_ADDR, X/Y_COUNT, X/Y_MODIFY and then CONFIG (with DMAEN). */
void dma_start(unsigned ch, const void *start, uint16_t config, uint16_t x_count, int16_t x_modify,
               uint16_t y_count, int16_t y_modify);
/* Starts a descriptor list or array: NEXT_DESC_PTR (list) or
 * CURR_DESC_PTR (array) = `first`, then CONFIG = `config` (FLOW and NDSIZE
 * of the first descriptor fetch, DMAEN, WNR, WDSIZE, ...). */
void dma_start_list(unsigned ch, const void *first, uint16_t config);
void dma_start_array(unsigned ch, const void *first, uint16_t config);
void dma_stop(unsigned ch);

uint16_t dma_irq_status(unsigned ch);
void dma_clear_irq(unsigned ch, uint16_t bits); /* W1C DMA_DONE / DMA_ERR */
int dma_running(unsigned ch);
/* Waits for DMA_DONE (the last work unit must have DI_EN) or DMA_ERR.
 * Returns 0, or -1 on DMA_ERR. */
int dma_wait(unsigned ch);
/* Waits until DMA_RUN is clear (or DMA_ERR). */
int dma_wait_idle(unsigned ch);
void dma_set_peripheral_map(unsigned ch, unsigned pmap);

/* Memory DMA: copies `bytes` (a multiple of the word size `wdsize_bytes`,
 * 1/2/4) from src to dst on stream 0 or 1, waits, returns 0 or -1. Flushes
 * src from the data cache before and invalidates dst after. */
int mdma_copy(unsigned stream, void *dst, const void *src, size_t bytes, unsigned wdsize_bytes);
/* Starts a memory-DMA transfer from prepared descriptor lists (large
 * model) for the source and destination channels of `stream`. */
void mdma_start_lists(unsigned stream, const struct dma_desc_large *src_first,
                      const struct dma_desc_large *dst_first, uint16_t src_config,
                      uint16_t dst_config);
/* Waits for the destination channel of `stream` (the source finishes
 * first). */
int mdma_wait(unsigned stream);

#endif /* ORGSIM_RT_DMA_H */
