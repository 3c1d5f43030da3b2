/* EMAC driver (32-bit registers) with DMA1 (RX) and DMA2 (TX), one frame at
 * a time, each as two large descriptors (buffer, status word) as the
 * Linux bfin_mac driver lays them out. */
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/dma.h>
#include <orgsim/rt/emac.h>
#include <orgsim/rt/mmio.h>
#include <string.h>

#define RX_CH 1
#define TX_CH 2
#define EMAC_POLLS 20000000u
#define MDIO_POLLS 100000u

struct frame_dma {
  struct dma_desc_large buffer, status;
  volatile uint32_t status_word;
};

static struct frame_dma tx_dma __attribute__((aligned(32)));
static struct frame_dma rx_dma __attribute__((aligned(32)));
static uint8_t tx_buf[EMAC_MAX_FRAME + 4] __attribute__((aligned(32)));
static uint8_t rx_buf[EMAC_MAX_FRAME + 4] __attribute__((aligned(32)));

static int mdio_wait(void) {
  for (uint32_t n = 0; n < MDIO_POLLS; ++n) {
    if (!(mmr_read32(EMAC_STAADD) & EMAC_STAADD_STABUSY)) return 0;
  }
  return -1;
}

uint16_t emac_mdio_read(unsigned phy, unsigned reg) {
  mdio_wait();
  mmr_write32(EMAC_STAADD, (phy & 31) << EMAC_STAADD_PHYAD_SHIFT |
                               (reg & 31) << EMAC_STAADD_REGAD_SHIFT | EMAC_STAADD_STABUSY);
  mdio_wait();
  return (uint16_t)mmr_read32(EMAC_STADAT);
}

void emac_mdio_write(unsigned phy, unsigned reg, uint16_t value) {
  mdio_wait();
  mmr_write32(EMAC_STADAT, value);
  mmr_write32(EMAC_STAADD, (phy & 31) << EMAC_STAADD_PHYAD_SHIFT |
                               (reg & 31) << EMAC_STAADD_REGAD_SHIFT | EMAC_STAADD_STAOP |
                               EMAC_STAADD_STABUSY);
  mdio_wait();
}

void emac_init(const uint8_t mac[6], int loopback) {
  mmr_write32(EMAC_OPMODE, 0);
  /* MDC = SCLK / (2 * (MDCDIV + 1)) at most 2.5 MHz. */
  uint32_t mdcdiv = rt_sclk_hz() / (2u * 2500000u);
  if (mdcdiv) --mdcdiv;
  if (rt_sclk_hz() / (2 * (mdcdiv + 1)) > 2500000u) ++mdcdiv;
  mmr_write32(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | (mdcdiv & 0x3F) << EMAC_SYSCTL_MDCDIV_SHIFT);
  mmr_write32(EMAC_ADDRLO, (uint32_t)mac[0] | (uint32_t)mac[1] << 8 | (uint32_t)mac[2] << 16 |
                               (uint32_t)mac[3] << 24);
  mmr_write32(EMAC_ADDRHI, (uint32_t)mac[4] | (uint32_t)mac[5] << 8);
  mmr_write32(EMAC_OPMODE, EMAC_OPMODE_FDMODE | (loopback ? EMAC_OPMODE_LB : 0));
  dma_set_peripheral_map(RX_CH, DMA_PMAP_EMAC_RX);
  dma_set_peripheral_map(TX_CH, DMA_PMAP_EMAC_TX);
  rt_ssync();
}

void emac_start(void) {
  mmr_write32(EMAC_OPMODE, mmr_read32(EMAC_OPMODE) | EMAC_OPMODE_RE | EMAC_OPMODE_TE);
  rt_ssync();
}

void emac_stop(void) {
  mmr_write32(EMAC_OPMODE, mmr_read32(EMAC_OPMODE) & ~(EMAC_OPMODE_RE | EMAC_OPMODE_TE));
  dma_stop(RX_CH);
  dma_stop(TX_CH);
}

static void setup(struct frame_dma *f, void *buf, uint16_t dir) {
  const uint16_t first = (uint16_t)(DMAEN | dir | WDSIZE_32 | FLOW_LARGE | DMA_NDSIZE(7));
  f->status_word = 0;
  dma_desc_large_set(&f->buffer, &f->status, buf, first, 0, 4, 0, 0);
  dma_desc_large_set(&f->status, 0, (const void *)&f->status_word,
                     (uint16_t)(DMAEN | WNR | WDSIZE_32 | DI_EN | FLOW_STOP), 0, 4, 0, 0);
  rt_dcache_flush(f, sizeof *f);
}

void emac_rx_arm(void) {
  setup(&rx_dma, rx_buf, WNR);
  rt_dcache_invalidate(rx_buf, sizeof rx_buf);
  dma_stop(RX_CH);
  dma_clear_irq(RX_CH, DMA_DONE | DMA_ERR);
  dma_start_list(RX_CH, &rx_dma.buffer, rx_dma.buffer.config);
}

static int wait_done(unsigned ch) {
  for (uint32_t n = 0; n < EMAC_POLLS; ++n) {
    const uint16_t s = dma_irq_status(ch);
    if (s & DMA_ERR) return -1;
    if (s & DMA_DONE) return 0;
  }
  return -1;
}

uint32_t emac_tx(const void *frame, unsigned len) {
  if (len > EMAC_MAX_FRAME) return 0;
  tx_buf[0] = (uint8_t)len;
  tx_buf[1] = (uint8_t)(len >> 8);
  memcpy(tx_buf + 2, frame, len);
  rt_dcache_flush(tx_buf, len + 2);
  setup(&tx_dma, tx_buf, 0);
  dma_stop(TX_CH);
  dma_clear_irq(TX_CH, DMA_DONE | DMA_ERR);
  dma_start_list(TX_CH, &tx_dma.buffer, tx_dma.buffer.config);
  mmr_write32(EMAC_OPMODE, mmr_read32(EMAC_OPMODE) | EMAC_OPMODE_TE);
  rt_ssync();
  if (wait_done(TX_CH)) return 0;
  rt_dcache_invalidate((const void *)&tx_dma.status_word, 4);
  dma_clear_irq(TX_CH, DMA_DONE);
  return tx_dma.status_word;
}

int emac_rx(void *buf, unsigned max, uint32_t *status) {
  if (wait_done(RX_CH)) return -1;
  dma_clear_irq(RX_CH, DMA_DONE);
  rt_dcache_invalidate(&rx_dma, sizeof rx_dma);
  rt_dcache_invalidate(rx_buf, sizeof rx_buf);
  const uint32_t st = rx_dma.status_word;
  if (status) *status = st;
  if (!(st & EMAC_RX_COMP) || !(st & EMAC_RX_OK)) return -1;
  unsigned len = st & EMAC_RX_FRLEN_MASK;
  len = len >= 4 ? len - 4 : 0; /* FRLEN counts the FCS */
  if (len > max) len = max;
  memcpy(buf, rx_buf + 2, len); /* RXDWA: one halfword before the frame */
  return (int)len;
}
