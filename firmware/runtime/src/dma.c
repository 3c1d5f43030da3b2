/* DMA and memory-DMA driver. Channel registers: NEXT_DESC_PTR, START_ADDR,
 * CURR_DESC_PTR, CURR_ADDR 32-bit; the rest 16-bit. */
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/dma.h>
#include <orgsim/rt/mmio.h>

uint32_t dma_base(unsigned ch) { return DMA0_BASE + (ch & 15) * DMA_CHANNEL_STRIDE; }

void dma_desc_large_set(struct dma_desc_large *d, const void *next, const void *start,
                        uint16_t config, uint16_t x_count, int16_t x_modify, uint16_t y_count,
                        int16_t y_modify) {
  d->ndpl = (uint16_t)(uintptr_t)next;
  d->ndph = (uint16_t)((uintptr_t)next >> 16);
  d->sal = (uint16_t)(uintptr_t)start;
  d->sah = (uint16_t)((uintptr_t)start >> 16);
  d->config = config;
  d->x_count = x_count;
  d->x_modify = x_modify;
  d->y_count = y_count;
  d->y_modify = y_modify;
}

void dma_desc_small_set(struct dma_desc_small *d, const void *next, const void *start,
                        uint16_t config, uint16_t x_count, int16_t x_modify, uint16_t y_count,
                        int16_t y_modify) {
  d->ndpl = (uint16_t)(uintptr_t)next;
  d->sal = (uint16_t)(uintptr_t)start;
  d->sah = (uint16_t)((uintptr_t)start >> 16);
  d->config = config;
  d->x_count = x_count;
  d->x_modify = x_modify;
  d->y_count = y_count;
  d->y_modify = y_modify;
}

void dma_desc_array_set(struct dma_desc_array *d, const void *start, uint16_t config,
                        uint16_t x_count, int16_t x_modify, uint16_t y_count, int16_t y_modify) {
  d->sal = (uint16_t)(uintptr_t)start;
  d->sah = (uint16_t)((uintptr_t)start >> 16);
  d->config = config;
  d->x_count = x_count;
  d->x_modify = x_modify;
  d->y_count = y_count;
  d->y_modify = y_modify;
}

void dma_start(unsigned ch, const void *start, uint16_t config, uint16_t x_count, int16_t x_modify,
               uint16_t y_count, int16_t y_modify) {
  const uint32_t b = dma_base(ch);
  mmr_write32(b + DMA_START_ADDR, (uint32_t)(uintptr_t)start);
  mmr_write16(b + DMA_X_COUNT, x_count);
  mmr_write16(b + DMA_X_MODIFY, (uint16_t)x_modify);
  mmr_write16(b + DMA_Y_COUNT, y_count);
  mmr_write16(b + DMA_Y_MODIFY, (uint16_t)y_modify);
  mmr_write16(b + DMA_CONFIG, config | DMAEN);
  rt_ssync();
}

void dma_start_list(unsigned ch, const void *first, uint16_t config) {
  const uint32_t b = dma_base(ch);
  mmr_write32(b + DMA_NEXT_DESC_PTR, (uint32_t)(uintptr_t)first);
  mmr_write16(b + DMA_CONFIG, config | DMAEN);
  rt_ssync();
}

void dma_start_array(unsigned ch, const void *first, uint16_t config) {
  const uint32_t b = dma_base(ch);
  mmr_write32(b + DMA_CURR_DESC_PTR, (uint32_t)(uintptr_t)first);
  mmr_write16(b + DMA_CONFIG, config | DMAEN);
  rt_ssync();
}

void dma_stop(unsigned ch) {
  const uint32_t b = dma_base(ch);
  mmr_write16(b + DMA_CONFIG, mmr_read16(b + DMA_CONFIG) & (uint16_t)~DMAEN);
  rt_ssync();
}

uint16_t dma_irq_status(unsigned ch) { return mmr_read16(dma_base(ch) + DMA_IRQ_STATUS); }

void dma_clear_irq(unsigned ch, uint16_t bits) {
  mmr_write16(dma_base(ch) + DMA_IRQ_STATUS, bits);
  rt_ssync();
}

int dma_running(unsigned ch) { return (dma_irq_status(ch) & DMA_RUN) != 0; }

int dma_wait(unsigned ch) {
  uint16_t s;
  while (!((s = dma_irq_status(ch)) & (DMA_DONE | DMA_ERR))) {
  }
  return (s & DMA_ERR) ? -1 : 0;
}

int dma_wait_idle(unsigned ch) {
  uint16_t s;
  while (((s = dma_irq_status(ch)) & DMA_RUN) && !(s & DMA_ERR)) {
  }
  return (s & DMA_ERR) ? -1 : 0;
}

void dma_set_peripheral_map(unsigned ch, unsigned pmap) {
  mmr_write16(dma_base(ch) + DMA_PERIPHERAL_MAP, (uint16_t)((pmap & 0xF) << PMAP_SHIFT));
}

static unsigned dst_channel(unsigned stream) { return stream ? DMA_CH_MDMA_D1 : DMA_CH_MDMA_D0; }
static unsigned src_channel(unsigned stream) { return stream ? DMA_CH_MDMA_S1 : DMA_CH_MDMA_S0; }

int mdma_copy(unsigned stream, void *dst, const void *src, size_t bytes, unsigned wdsize_bytes) {
  const uint16_t wdsize = wdsize_bytes == 4 ? WDSIZE_32 : wdsize_bytes == 2 ? WDSIZE_16 : WDSIZE_8;
  size_t words = bytes / wdsize_bytes;
  /* X_COUNT is 16-bit: a longer copy is 2D, rows of up to 32768 words. */
  uint16_t x = (uint16_t)words, y = 1;
  uint16_t dim = 0;
  if (words > 0xFFFF) {
    x = 0x8000;
    while (words % x) x >>= 1;
    y = (uint16_t)(words / x);
    dim = DMA2D;
  }
  rt_dcache_flush(src, bytes);
  rt_dcache_invalidate(dst, bytes);
  const int16_t m = (int16_t)wdsize_bytes;
  dma_clear_irq(dst_channel(stream), DMA_DONE | DMA_ERR);
  dma_clear_irq(src_channel(stream), DMA_DONE | DMA_ERR);
  /* Destination first: the source then streams into a ready channel. */
  dma_start(dst_channel(stream), dst, (uint16_t)(WNR | wdsize | dim | DI_EN), x, m, y, m);
  dma_start(src_channel(stream), src, (uint16_t)(wdsize | dim), x, m, y, m);
  const int r = mdma_wait(stream);
  rt_dcache_invalidate(dst, bytes);
  return r;
}

void mdma_start_lists(unsigned stream, const struct dma_desc_large *src_first,
                      const struct dma_desc_large *dst_first, uint16_t src_config,
                      uint16_t dst_config) {
  dma_clear_irq(dst_channel(stream), DMA_DONE | DMA_ERR);
  dma_clear_irq(src_channel(stream), DMA_DONE | DMA_ERR);
  dma_start_list(dst_channel(stream), dst_first, dst_config);
  dma_start_list(src_channel(stream), src_first, src_config);
}

int mdma_wait(unsigned stream) {
  const int d = dma_wait(dst_channel(stream));
  const int s = (dma_irq_status(src_channel(stream)) & DMA_ERR) ? -1 : 0;
  return d | s;
}
