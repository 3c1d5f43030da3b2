/* Driver of the FPGA Hessian-response accelerator (orgsim/rt/accel.h,
 * docs/rtl.md "FPGA vision accelerator"). */
#include "orgsim/rt/accel.h"

#include "orgsim/bf537.h"
#include "orgsim/rt/cache.h"
#include "orgsim/rt/dma.h"
#include "orgsim/rt/gpio.h"
#include "orgsim/rt/mmio.h"

static uint16_t irq_mask;

static inline uint16_t reg_read(uint32_t off) { return mmr_read16(ACCEL_BASE + off); }
static inline void reg_write(uint32_t off, uint16_t v) { mmr_write16(ACCEL_BASE + off, v); }

int accel_init(unsigned irq_pin) {
  const uint32_t ambctl1 = mmr_read32(EBIU_AMBCTL1);
  mmr_write32(EBIU_AMBCTL1, (ambctl1 & 0x0000FFFFu) | (uint32_t)ACCEL_AMBCTL_BANK3 << 16);
  /* bank 3 enabled (AMBEN = 4: banks 0-3) */
  mmr_write16(EBIU_AMGCTL, (uint16_t)((mmr_read16(EBIU_AMGCTL) & ~0x000Eu) | 0x0008u));
  rt_ssync();
  irq_mask = (uint16_t)(1u << irq_pin);
  gpio_set_function(GPIO_PORT_F, irq_mask, 0);
  gpio_set_input(GPIO_PORT_F, irq_mask);
  gpio_irq_a(GPIO_PORT_F, irq_mask, 0, 0, 0);
  if (reg_read(ACCEL_ID) != ACCEL_ID_VALUE) return -1;
  reg_write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
  reg_write(ACCEL_STATUS, ACCEL_STATUS_DONE | ACCEL_STATUS_ERRORS);
  return 0;
}

void accel_range(int32_t n, int32_t step, int32_t filter, int32_t *lo, int32_t *hi) {
  const int32_t r = (filter - 1) / 2;
  *lo = (r + step - 1) / step;
  *hi = n - 1 - r >= 0 ? (n - 1 - r) / step : -1;
}

/* Image rows [y0, y1) into DATA_IN on stream 0, as 16-bit words from the
 * even address at or below each row's first pixel (CTRL.ODD tells the
 * block when that is the byte below). */
static void feed_rows(const accel_job *j, int32_t y0, int32_t y1) {
  const int odd = (int)((uintptr_t)j->pixels & 1u);
  const uint16_t words = (uint16_t)((j->width + odd + 1) / 2);
  const uint8_t *base = j->pixels - odd;
  const uint8_t *first = base + (ptrdiff_t)y0 * j->stride;
  for (int32_t y = y0; y < y1; ++y)
    rt_dcache_flush(base + (ptrdiff_t)y * j->stride, (size_t)words * 2u);
  dma_clear_irq(DMA_CH_MDMA_D0, DMA_DONE | DMA_ERR);
  dma_clear_irq(DMA_CH_MDMA_S0, DMA_DONE | DMA_ERR);
  dma_start(DMA_CH_MDMA_D0, (const void *)(ACCEL_BASE + ACCEL_DATA_IN),
            (uint16_t)(WNR | WDSIZE_16 | DMA2D | DI_EN), words, 0, (uint16_t)(y1 - y0), 0);
  dma_start(DMA_CH_MDMA_S0, first, (uint16_t)(WDSIZE_16 | DMA2D), words, 2, (uint16_t)(y1 - y0),
            (int16_t)(j->stride - 2 * (words - 1)));
}

/* One sample row's n samples out of DATA_OUT into `row` on stream 1. */
static void drain_row(int32_t *row, int32_t n) {
  dma_clear_irq(DMA_CH_MDMA_D1, DMA_DONE | DMA_ERR);
  dma_clear_irq(DMA_CH_MDMA_S1, DMA_DONE | DMA_ERR);
  dma_start(DMA_CH_MDMA_D1, row, (uint16_t)(WNR | WDSIZE_16 | DI_EN), (uint16_t)(2 * n), 2, 0, 0);
  dma_start(DMA_CH_MDMA_S1, (const void *)(ACCEL_BASE + ACCEL_DATA_OUT), WDSIZE_16,
            (uint16_t)(2 * n), 0, 0, 0);
}

int accel_run(const accel_job *j) {
  const int32_t L = j->filter, step = 1 << j->step_log2, r = (L - 1) / 2;
  if (j->width < 2 || j->width > ACCEL_MAX_WIDTH || j->height < 2 || L > ACCEL_MAX_FILTER ||
      L < 9 || L % 3 || !((L / 3) & 1) || j->step_log2 < 0 || j->step_log2 > 3 ||
      (((uintptr_t)j->stride | (uintptr_t)j->out) & 1) || j->stride < j->width)
    return -1;
  int32_t i0, i1, c0, c1;
  accel_range(j->height, step, L, &i0, &i1);
  accel_range(j->width, step, L, &c0, &c1);
  const accel_norm_t nm = accel_norm(L);
  reg_write(ACCEL_WIDTH, (uint16_t)j->width);
  reg_write(ACCEL_HEIGHT, (uint16_t)j->height);
  reg_write(ACCEL_LOBE, (uint16_t)(L / 3));
  reg_write(ACCEL_STEP_LOG2, (uint16_t)j->step_log2);
  reg_write(ACCEL_M_LO, (uint16_t)nm.m);
  reg_write(ACCEL_M_HI, (uint16_t)(nm.m >> 16));
  reg_write(ACCEL_MXY_LO, (uint16_t)nm.mxy);
  reg_write(ACCEL_MXY_HI, (uint16_t)(nm.mxy >> 16));
  reg_write(ACCEL_SHIFTS, (uint16_t)(nm.sh | nm.shxy << 8));
  const uint16_t ctrl = (uint16_t)(ACCEL_CTRL_IRQ_EN | (j->trace ? ACCEL_CTRL_TRACE : 0) |
                                   (((uintptr_t)j->pixels & 1u) ? ACCEL_CTRL_ODD : 0));
  reg_write(ACCEL_CTRL, (uint16_t)(ctrl | ACCEL_CTRL_START));
  const int32_t ny = i1 >= i0 ? i1 - i0 + 1 : 0, nx = c1 >= c0 ? c1 - c0 + 1 : 0;
  if (reg_read(ACCEL_SAMPLES_X) != (uint16_t)nx || reg_read(ACCEL_SAMPLES_Y) != (uint16_t)ny ||
      (reg_read(ACCEL_STATUS) & ACCEL_STATUS_ERR_CFG)) {
    reg_write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
    reg_write(ACCEL_STATUS, ACCEL_STATUS_DONE | ACCEL_STATUS_ERRORS);
    return -1;
  }
  int rc = 0;
  if (ny > 0 && nx > 0) {
    /* sample row i needs the image rows up to i * step + r */
    int32_t fed = i0 * step + r + 1;
    feed_rows(j, 0, fed);
    for (int32_t k = 0; k < ny && rc == 0; ++k) {
      if (dma_wait(DMA_CH_MDMA_D0)) rc = -1;
      int32_t *row = j->out + (ptrdiff_t)(i0 + k) * j->out_stride + c0;
      drain_row(row, nx);
      if (k + 1 < ny) {
        const int32_t next = (i0 + k + 1) * step + r + 1;
        feed_rows(j, fed, next);
        fed = next;
      }
      if (dma_wait(DMA_CH_MDMA_D1)) rc = -1;
      rt_dcache_invalidate(row, (size_t)nx * sizeof(int32_t));
    }
  }
  /* The interrupt: the PF pin's request reaches the SIC (IRQ_PORTFG_A is
   * shared with the other port F/G pins: the block's STATUS says whether
   * it is ours). It comes a few FPGA clocks after the last sample; a bound
   * keeps a dead block from hanging the core. */
  uint16_t st = 0;
  if (rc == 0) {
    int32_t polls = ACCEL_IRQ_POLLS;
    for (;;) {
      if (mmr_read32(SIC_ISR) & (1u << IRQ_PORTFG_A)) {
        st = reg_read(ACCEL_STATUS);
        if (st & (ACCEL_STATUS_DONE | ACCEL_STATUS_ERRORS)) break;
      }
      if (--polls == 0) {
        reg_write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
        st = (uint16_t)(reg_read(ACCEL_STATUS) | ACCEL_RUN_NO_IRQ);
        break;
      }
    }
  } else {
    reg_write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
    st = (uint16_t)(reg_read(ACCEL_STATUS) | ACCEL_STATUS_ERR_READ);
  }
  reg_write(ACCEL_STATUS, ACCEL_STATUS_DONE | ACCEL_STATUS_ERRORS);
  reg_write(ACCEL_CTRL, ctrl & (uint16_t)~ACCEL_CTRL_IRQ_EN);
  return st;
}
