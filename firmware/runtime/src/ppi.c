/* PPI receive driver (all PPI registers 16-bit) with DMA channel 0. */
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/dma.h>
#include <orgsim/rt/gpio.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/ppi.h>

/* PPI status error bits (LT_ERR_OVR ... ERR_NCOR, not FLD). */
#define PPI_STATUS_ERRORS 0xFB00u

void ppi_pins_enable(void) {
  gpio_set_function(GPIO_PORT_G, 0x00FF, 1);                       /* PPI0-7 */
  gpio_set_function(GPIO_PORT_F, 1u << 15 | 1u << 9 | 1u << 8, 1); /* PPI_CLK, FS1, FS2 */
}

void ppi_configure(uint16_t control, uint16_t samples_per_line, uint16_t delay, uint16_t lines) {
  mmr_write16(PPI_CONTROL, control & (uint16_t)~PPI_PORT_EN);
  mmr_write16(PPI_COUNT, (uint16_t)(samples_per_line - 1));
  mmr_write16(PPI_DELAY, delay);
  mmr_write16(PPI_FRAME, lines);
  rt_ssync();
}

void ppi_enable(void) {
  mmr_set16(PPI_CONTROL, PPI_PORT_EN);
  rt_ssync();
}

void ppi_disable(void) {
  mmr_clear16(PPI_CONTROL, PPI_PORT_EN);
  rt_ssync();
}

uint16_t ppi_status(void) { return mmr_read16(PPI_STATUS); }

void ppi_clear_status(uint16_t bits) {
  mmr_write16(PPI_STATUS, bits);
  rt_ssync();
}

int ppi_capture_frame(void *buf, uint16_t width, uint16_t height) {
  const unsigned ch = 0; /* PMAP PPI at reset */
  ppi_disable();
  dma_stop(ch);
  dma_clear_irq(ch, DMA_DONE | DMA_ERR);
  ppi_clear_status(0xFFFF);
  rt_dcache_invalidate(buf, (unsigned)width * height * 2);
  /* Two bytes per pixel packed into one 16-bit DMA word; one row per
   * line. */
  dma_start(ch, buf, (uint16_t)(WNR | WDSIZE_16 | DMA2D | DI_EN), width, 2, height, 2);
  ppi_configure((uint16_t)(PPI_RX_EXT_FS23 | PPI_PACK_EN), (uint16_t)(2 * width), 0, height);
  ppi_enable();
  const int r = dma_wait(ch);
  ppi_disable();
  dma_stop(ch);
  rt_dcache_invalidate(buf, (unsigned)width * height * 2);
  if (r) return -1;
  return (ppi_status() & PPI_STATUS_ERRORS) ? -1 : 0;
}
