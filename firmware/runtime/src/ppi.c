/* PPI receive driver (all PPI registers 16-bit) with DMA channel 0. */
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/dma.h>
#include <orgsim/rt/gpio.h>
#include <orgsim/rt/irq.h>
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

/* Set by the DMA0 interrupt handlers: the frame is in memory, or the
 * channel stopped with an error. */
static volatile int capture_state;

static void on_dma0_done(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  dma_clear_irq(0, DMA_DONE);
  capture_state = 1;
}

static void on_dma_error(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  if (dma_irq_status(0) & DMA_ERR) {
    dma_clear_irq(0, DMA_ERR);
    capture_state = -1;
  }
}

int ppi_capture_frame(void *buf, uint16_t width, uint16_t height) {
  return ppi_capture_frame_with(buf, width, height, 0);
}

int ppi_capture_frame_with(void *buf, uint16_t width, uint16_t height, uint16_t control) {
  const unsigned ch = 0; /* PMAP PPI at reset */
  ppi_disable();
  dma_stop(ch);
  dma_clear_irq(ch, DMA_DONE | DMA_ERR);
  ppi_clear_status(0xFFFF);
  rt_dcache_invalidate(buf, (unsigned)width * height * 2);
  capture_state = 0;
  /* A frame takes tens of milliseconds: sleep in IDLE until DMA0's
   * DMA_DONE (IRQ_PPI) or a DMA error (IRQ_DMA_ERROR) instead of polling. */
  rt_irq_attach(IRQ_PPI, on_dma0_done, 0);
  rt_irq_attach(IRQ_DMA_ERROR, on_dma_error, 0);
  /* Two bytes per pixel packed into one 16-bit DMA word; one row per
   * line. */
  dma_start(ch, buf, (uint16_t)(WNR | WDSIZE_16 | DMA2D | DI_EN), width, 2, height, 2);
  ppi_configure((uint16_t)(PPI_RX_EXT_FS23 | PPI_PACK_EN | control), (uint16_t)(2 * width), 0,
                height);
  ppi_enable();
  /* Check and IDLE with interrupts off: the DMA interrupt cannot slip in
   * between; its SIC line still wakes the core (SIC_IWR), and the handler
   * runs once they are back on. */
  for (;;) {
    const uint32_t imask = rt_irq_save();
    if (capture_state) {
      rt_irq_restore(imask);
      break;
    }
    __asm__ volatile("idle;");
    rt_irq_restore(imask);
  }
  ppi_disable();
  dma_stop(ch);
  rt_irq_detach(IRQ_PPI);
  rt_irq_detach(IRQ_DMA_ERROR);
  rt_dcache_invalidate(buf, (unsigned)width * height * 2);
  if (capture_state < 0) return -1;
  /* FT_ERR is left out: it reports the length of a frame before this one. */
  return (ppi_status() & (PPI_STATUS_ERRORS & ~PPI_FT_ERR)) ? -1 : 0;
}
