/* The organism library on the BF537 (organism.h): the EMAC with a receive
 * ring on DMA1 and a transmit queue on DMA2, the 1 kHz tick from GP timer
 * 7, the protocol engine run from those interrupts, and the app-side waits
 * (IDLE between interrupts) with the once-a-second neighbour table. */
#include <orgsim/organism.h>
#include <orgsim/runtime.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RX_CH 1
#define TX_CH 2
#define RING 16u
/* 2 (length or RXDWA halfword) + 1518 + status room, whole cache lines. */
#define BUF_BYTES 1568u

struct frame_desc {
  struct dma_desc_large buffer, status;
};

/* Descriptors and status words in L1 data: the DMA reaches it and the core
 * sees its writes without cache maintenance. The buffers live in SDRAM. */
static struct frame_desc rx_desc[RING] RT_L1_BSS __attribute__((aligned(4)));
static volatile uint32_t rx_status[RING] RT_L1_BSS;
static struct frame_desc tx_desc[RING] RT_L1_BSS __attribute__((aligned(4)));
static volatile uint32_t tx_status[RING] RT_L1_BSS;
static uint8_t rx_buf[RING][BUF_BYTES] __attribute__((aligned(32)));
static uint8_t tx_buf[RING][BUF_BYTES] __attribute__((aligned(32)));

static unsigned rx_next;
/* Transmit queue: slots [tx_head, tx_head + tx_count) hold frames, the
 * first one on DMA2 while tx_busy. */
static unsigned tx_head, tx_count, tx_busy;
static uint32_t tx_errors, rx_errors;

static struct org_engine engine;
static struct org_tx_peer tx_peers[ORG_MAX_NEIGHBOURS];
static struct org_rx_peer rx_peers[ORG_MAX_NEIGHBOURS];
static volatile uint32_t now_ms;
static uint8_t quiet;

/* The neighbour table as it was at a whole second, for the console. */
static struct {
  uint32_t at_ms;
  unsigned count;
  uint8_t master_id;
  struct org_neighbour nb[ORG_MAX_NEIGHBOURS];
} snapshot;
static volatile uint8_t snapshot_pending;

/* ---- transmit --------------------------------------------------------------- */

static void tx_kick(void) {
  if (tx_busy || !tx_count) return;
  const unsigned k = tx_head;
  tx_status[k] = 0;
  dma_stop(TX_CH);
  dma_clear_irq(TX_CH, DMA_DONE | DMA_ERR);
  dma_start_list(TX_CH, &tx_desc[k].buffer, tx_desc[k].buffer.config);
  tx_busy = 1;
}

static uint8_t *io_tx_begin(void *ctx) {
  (void)ctx;
  if (tx_count >= RING) return 0;
  return tx_buf[(tx_head + tx_count) % RING] + 2;
}

static void io_tx_end(void *ctx, unsigned len) {
  (void)ctx;
  uint8_t *b = tx_buf[(tx_head + tx_count) % RING];
  b[0] = (uint8_t)len; /* the EMAC's 16-bit byte count, little-endian */
  b[1] = (uint8_t)(len >> 8);
  rt_dcache_flush(b, len + 2);
  ++tx_count;
  tx_kick();
}

static unsigned io_tx_free(void *ctx) {
  (void)ctx;
  return RING - tx_count;
}

static void io_event(void *ctx, const char *name, uint32_t value) {
  (void)ctx;
  orgsim_marker(name, value);
}

static void on_tx_done(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  const uint16_t st = dma_irq_status(TX_CH);
  dma_clear_irq(TX_CH, DMA_DONE | DMA_ERR);
  if (!tx_busy) return;
  if ((st & DMA_ERR) || !(tx_status[tx_head] & EMAC_TX_OK)) ++tx_errors;
  tx_busy = 0;
  tx_head = (tx_head + 1) % RING;
  --tx_count;
  tx_kick();
  org_engine_pump(&engine, now_ms);
}

/* ---- receive ---------------------------------------------------------------- */

static void on_rx_done(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  /* Cleared first: a frame completing while these are handled raises it
   * again. */
  dma_clear_irq(RX_CH, DMA_DONE | DMA_ERR);
  for (unsigned n = 0; n < RING; ++n) {
    const uint32_t st = rx_status[rx_next];
    if (!st) break;
    rx_status[rx_next] = 0;
    if ((st & EMAC_RX_COMP) && (st & EMAC_RX_OK)) {
      unsigned len = st & EMAC_RX_FRLEN_MASK;
      len = len >= 4 ? len - 4 : 0; /* FRLEN counts the FCS */
      uint8_t *b = rx_buf[rx_next];
      rt_dcache_invalidate(b, len + 2);
      org_engine_receive(&engine, b + 2, len, now_ms); /* RXDWA halfword first */
    } else {
      ++rx_errors;
    }
    rx_next = (rx_next + 1) % RING;
  }
}

/* ---- tick ------------------------------------------------------------------- */

static void take_snapshot(uint32_t at) {
  snapshot.at_ms = at;
  snapshot.count = 0;
  for (unsigned p = 0; p < engine.peers; ++p) {
    if (engine.nb[p].used) snapshot.nb[snapshot.count++] = engine.nb[p];
  }
  snapshot.master_id = engine.cfg.master     ? engine.cfg.id
                       : engine.master_known ? engine.master_id
                                             : 0;
  snapshot_pending = 1;
}

static void on_tick(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  gptimer_clear_status(TIMER_STATUS_TIMIL(ORG_TIMER));
  const uint32_t t = now_ms + 1;
  now_ms = t;
  org_engine_tick(&engine, t);
  if (t % 1000u == 0) take_snapshot(t);
}

/* ---- start ------------------------------------------------------------------ */

static void ring_setup(void) {
  const uint16_t rx_buffer_cfg = (uint16_t)(DMAEN | WNR | WDSIZE_32 | FLOW_LARGE | DMA_NDSIZE(7));
  const uint16_t rx_status_cfg =
      (uint16_t)(DMAEN | WNR | WDSIZE_32 | DI_EN | FLOW_LARGE | DMA_NDSIZE(7));
  for (unsigned k = 0; k < RING; ++k) {
    rx_status[k] = 0;
    dma_desc_large_set(&rx_desc[k].buffer, &rx_desc[k].status, rx_buf[k], rx_buffer_cfg, 0, 4, 0,
                       0);
    dma_desc_large_set(&rx_desc[k].status, &rx_desc[(k + 1) % RING].buffer,
                       (const void *)&rx_status[k], rx_status_cfg, 0, 4, 0, 0);
    dma_desc_large_set(&tx_desc[k].buffer, &tx_desc[k].status, tx_buf[k],
                       (uint16_t)(DMAEN | WDSIZE_32 | FLOW_LARGE | DMA_NDSIZE(7)), 0, 4, 0, 0);
    dma_desc_large_set(&tx_desc[k].status, 0, (const void *)&tx_status[k],
                       (uint16_t)(DMAEN | WNR | WDSIZE_32 | DI_EN | FLOW_STOP), 0, 4, 0, 0);
  }
  rt_dcache_invalidate(rx_buf, sizeof rx_buf);
  dma_stop(RX_CH);
  dma_clear_irq(RX_CH, DMA_DONE | DMA_ERR);
  dma_start_list(RX_CH, &rx_desc[0].buffer, rx_desc[0].buffer.config);
}

/* Link and mode from the PHY (SMSC special control/status, register 31:
 * bit 3 100 Mbit/s, bit 2 10 Mbit/s, bit 4 full duplex). */
static int phy_link(unsigned *mbps, int *full) {
  emac_mdio_read(EMAC_PHY_ADDR, 1); /* BMSR's link bit latches low */
  const uint16_t bmsr = emac_mdio_read(EMAC_PHY_ADDR, 1);
  const uint16_t sc = emac_mdio_read(EMAC_PHY_ADDR, 31);
  *mbps = sc & 0x0008 ? 100 : 10;
  *full = (sc & 0x0010) != 0;
  return (bmsr & 0x0004) != 0;
}

int org_start(const struct org_config *cfg) {
  quiet = cfg->quiet;
  /* printf must not busy-wait on the serial line (87 us a character) in
   * the middle of the organism's timing and processor usage. */
  rt_console_async(1);
  const uint16_t id1 = emac_mdio_read(EMAC_PHY_ADDR, 2), id2 = emac_mdio_read(EMAC_PHY_ADDR, 3);
  if (id1 == 0xFFFF || (id1 == 0 && id2 == 0)) {
    printf("organism: no PHY answers at MDIO address %u\n", EMAC_PHY_ADDR);
    return -1;
  }
  struct org_engine_config ec;
  memset(&ec, 0, sizeof ec);
  ec.id = cfg->id;
  ec.master = cfg->master;
  memcpy(ec.mac, cfg->mac, 6);
  memcpy(ec.role, cfg->role, sizeof ec.role);
  ec.rto_ms = cfg->rto_ms;
  ec.rx_slots = cfg->rx_slots ? cfg->rx_slots : 2;
  if (ec.rx_slots > ORG_MAX_RX_SLOTS) ec.rx_slots = ORG_MAX_RX_SLOTS;
  ec.rx_capacity = cfg->rx_capacity ? cfg->rx_capacity : 320u * 240u * 2u;
  for (unsigned k = 0; k < ec.rx_slots; ++k) {
    ec.rx_buf[k] = malloc(ec.rx_capacity);
    if (!ec.rx_buf[k]) {
      printf("organism: no memory for %u receive buffers of %lu bytes\n", ec.rx_slots,
             (unsigned long)ec.rx_capacity);
      return -1;
    }
  }

  emac_init(cfg->mac, 0);
  unsigned mbps = 0;
  int full = 0, up = 0;
  const uint64_t cycles_per_ms = rt_cclk_hz() / 1000u;
  const uint64_t give_up = rt_cycles64() + 3000u * cycles_per_ms;
  while (!(up = phy_link(&mbps, &full)) && rt_cycles64() < give_up) rt_delay_us(1000);
  if (up) {
    printf("organism: link up %u Mbit/s %s duplex\n", mbps, full ? "full" : "half");
    orgsim_marker("link_up", mbps);
  } else {
    full = 1; /* the partner is not known yet: what the PHY advertises best */
    printf("organism: no link yet\n");
    orgsim_marker("link_down", 0);
  }
  uint32_t op = mmr_read32(EMAC_OPMODE) & ~EMAC_OPMODE_FDMODE;
  mmr_write32(EMAC_OPMODE, op | (full ? EMAC_OPMODE_FDMODE : 0));

  /* Nothing of ours can interrupt yet: the handlers are attached last
   * (rt_irq_* unmask their level themselves, so they stay outside any
   * rt_irq_save section). The first tick sends the first breath. */
  now_ms = (uint32_t)(rt_cycles64() / cycles_per_ms);
  const struct org_io io = {0, io_tx_begin, io_tx_end, io_tx_free, io_event};
  org_engine_init(&engine, &ec, &io, tx_peers, rx_peers, now_ms);
  ring_setup();
  emac_start();
  for (unsigned irq = IRQ_MAC_RX; irq <= IRQ_MAC_TX; ++irq) rt_irq_set_ivg(irq, ORG_IVG);
  rt_irq_set_ivg(IRQ_TIMER0 + ORG_TIMER, ORG_IVG);
  const uint32_t period = rt_sclk_hz() / ORG_TICK_HZ;
  gptimer_pwm(ORG_TIMER, period, period / 2, TIMER_IRQ_ENA | TIMER_OUT_DIS);
  rt_irq_attach(IRQ_MAC_RX, on_rx_done, 0);
  rt_irq_attach(IRQ_MAC_TX, on_tx_done, 0);
  rt_irq_attach(IRQ_TIMER0 + ORG_TIMER, on_tick, 0);
  gptimer_enable(1u << ORG_TIMER);
  orgsim_marker("org_start", cfg->id);
  printf("organism: id=%u role=%s mac=%02x:%02x:%02x:%02x:%02x:%02x master=%u\n", cfg->id,
         cfg->role, cfg->mac[0], cfg->mac[1], cfg->mac[2], cfg->mac[3], cfg->mac[4], cfg->mac[5],
         cfg->master);
  return 0;
}

/* ---- the app's side --------------------------------------------------------- */

uint32_t org_now_ms(void) { return now_ms; }

void org_marker(const char *name, uint32_t value) { orgsim_marker(name, value); }

void org_print_time(uint32_t ms) {
  printf("t=%lu.%03lu", (unsigned long)(ms / 1000u), (unsigned long)(ms % 1000u));
}

static void print_snapshot(void) {
  static struct org_neighbour nb[ORG_MAX_NEIGHBOURS];
  uint32_t imask = rt_irq_save();
  const uint32_t at = snapshot.at_ms;
  const unsigned count = snapshot.count;
  const uint8_t master_id = snapshot.master_id;
  memcpy(nb, snapshot.nb, count * sizeof nb[0]);
  snapshot_pending = 0;
  rt_irq_restore(imask);
  if (quiet) return;
  unsigned active = 0;
  for (unsigned k = 0; k < count; ++k) active += nb[k].active;
  org_print_time(at);
  printf(" table id=%u role=%s neighbours=%u active=%u master=%u\n", engine.cfg.id, engine.cfg.role,
         count, active, master_id);
  for (unsigned k = 0; k < count; ++k) {
    const struct org_neighbour *n = &nb[k];
    org_print_time(at);
    printf(" nb id=%u mac=%02x:%02x:%02x:%02x:%02x:%02x role=%s active=%u master=%u last=", n->id,
           n->mac[0], n->mac[1], n->mac[2], n->mac[3], n->mac[4], n->mac[5], n->role, n->active,
           n->master);
    printf("%lu.%03lu\n", (unsigned long)(n->last_heard_ms / 1000u),
           (unsigned long)(n->last_heard_ms % 1000u));
  }
}

/* Sleeps until ready(arg) or the deadline, printing the table when one is
 * due. IDLE with interrupts masked still wakes on any SIC_IWR interrupt
 * (all of them after reset), and the check before it cannot miss one. */
static int wait_for(int (*ready)(void *), void *arg, uint32_t until_ms) {
  for (;;) {
    if (snapshot_pending) print_snapshot();
    const uint32_t imask = rt_irq_save();
    if (ready && ready(arg)) {
      rt_irq_restore(imask);
      return 0;
    }
    if (until_ms != UINT32_MAX && (int32_t)(now_ms - until_ms) >= 0) {
      rt_irq_restore(imask);
      return -1;
    }
    if (!snapshot_pending) __asm__ volatile("idle;");
    rt_irq_restore(imask);
  }
}

void org_sleep_until(uint32_t ms) { wait_for(0, 0, ms); }

static int is_active(void *arg) {
  const struct org_neighbour *n = org_engine_find(&engine, (uint8_t)(uintptr_t)arg);
  return n && n->active;
}

int org_wait_active(uint8_t id, uint32_t until_ms) {
  return wait_for(is_active, (void *)(uintptr_t)id, until_ms);
}

int org_send(uint8_t dst, uint16_t type, const void *data, uint32_t len) {
  const uint32_t imask = rt_irq_save();
  const int h = org_engine_send(&engine, dst, type, data, len, now_ms);
  rt_irq_restore(imask);
  return h;
}

struct send_wait {
  int handle;
  int state;
  uint32_t retransmits;
};

static int send_finished(void *arg) {
  struct send_wait *w = arg;
  const struct org_tx_msg *m =
      &engine.tx[w->handle / (int)ORG_TX_QUEUE].queue[w->handle % (int)ORG_TX_QUEUE];
  if (m->state != ORG_SEND_DONE && m->state != ORG_SEND_FAILED) return 0;
  w->state = org_engine_send_poll(&engine, w->handle, &w->retransmits);
  return 1;
}

int org_send_wait(int handle, uint32_t *retransmits) {
  if (handle < 0) return ORG_SEND_FAILED;
  struct send_wait w = {handle, ORG_SEND_FAILED, 0};
  wait_for(send_finished, &w, UINT32_MAX);
  if (retransmits) *retransmits = w.retransmits;
  return w.state;
}

static int message_ready(void *arg) {
  int *slot = arg;
  *slot = org_engine_received(&engine);
  return *slot >= 0;
}

int org_receive(struct org_message *m, uint32_t until_ms) {
  int slot = -1;
  if (wait_for(message_ready, &slot, until_ms)) return -1;
  const struct org_rx_slot *s = &engine.slot[slot];
  m->slot = slot;
  m->src = s->src;
  m->type = s->type;
  m->data = s->buf;
  m->len = s->len;
  m->at_ms = s->done_ms;
  return 0;
}

void org_release(struct org_message *m) {
  const uint32_t imask = rt_irq_save();
  org_engine_release(&engine, m->slot);
  rt_irq_restore(imask);
  m->slot = -1;
}

int org_neighbour(uint8_t id, struct org_neighbour *out) {
  const uint32_t imask = rt_irq_save();
  const struct org_neighbour *n = org_engine_find(&engine, id);
  if (n) *out = *n;
  rt_irq_restore(imask);
  return n ? 0 : -1;
}

struct org_stats org_get_stats(void) {
  const uint32_t imask = rt_irq_save();
  struct org_stats s = engine.stats;
  rt_irq_restore(imask);
  return s;
}
