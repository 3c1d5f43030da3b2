/* The organism protocol engine (proto.h): frame codec, neighbour table,
 * message layer. Byte layouts are in docs/firmware.md "Organism protocol";
 * every multi-byte field is big-endian (network order). */
#include <orgsim/organism/proto.h>
#include <string.h>

/* ---- CRC-32 --------------------------------------------------------------- */

static uint32_t crc_table[256];
static int crc_table_ready;

static void crc_table_init(void) {
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
    crc_table[n] = c;
  }
  crc_table_ready = 1;
}

uint32_t org_crc32_update(uint32_t crc, const void *data, size_t n) {
  if (!crc_table_ready) crc_table_init();
  const uint8_t *p = data;
  uint32_t c = ~crc;
  while (n--) c = crc_table[(c ^ *p++) & 0xFFu] ^ (c >> 8);
  return ~c;
}

uint32_t org_crc32(const void *data, size_t n) { return org_crc32_update(0, data, n); }

/* ---- byte order ----------------------------------------------------------- */

static void put16(uint8_t *p, uint32_t v) {
  p[0] = (uint8_t)(v >> 8);
  p[1] = (uint8_t)v;
}
static void put32(uint8_t *p, uint32_t v) {
  p[0] = (uint8_t)(v >> 24);
  p[1] = (uint8_t)(v >> 16);
  p[2] = (uint8_t)(v >> 8);
  p[3] = (uint8_t)v;
}
static uint16_t get16(const uint8_t *p) { return (uint16_t)(p[0] << 8 | p[1]); }
static uint32_t get32(const uint8_t *p) {
  return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static const uint8_t broadcast_mac[6] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

/* ---- frames --------------------------------------------------------------- */

static void frame_header(uint8_t *f, const uint8_t dst[6], const uint8_t src[6], unsigned id,
                         unsigned len) {
  memcpy(f, dst, 6);
  memcpy(f + 6, src, 6);
  put16(f + 12, id);
  memset(f + ORG_HEADER_BYTES, 0, len - ORG_HEADER_BYTES);
}

void org_frame_seal(uint8_t *frame, unsigned len) {
  put32(frame + len - ORG_CHECKSUM_BYTES, org_crc32(frame + 12, len - 12 - ORG_CHECKSUM_BYTES));
}

unsigned org_frame_id(const uint8_t *frame) { return get16(frame + 12); }

int org_frame_check(const uint8_t *frame, unsigned len) {
  if (len < ORG_MIN_FRAME || len > ORG_MAX_FRAME) return -1;
  const unsigned id = org_frame_id(frame);
  if (id != ORG_ID_BREATH && id != ORG_ID_BREATH_ACK && id != ORG_ID_DATA && id != ORG_ID_DATA_ACK)
    return -1;
  const uint32_t want = org_crc32(frame + 12, len - 12 - ORG_CHECKSUM_BYTES);
  return get32(frame + len - ORG_CHECKSUM_BYTES) == want ? 0 : -1;
}

unsigned org_encode_breath(uint8_t *f, const uint8_t dst[6], const struct org_breath *b) {
  frame_header(f, dst, b->mac, ORG_ID_BREATH, ORG_BREATH_BYTES);
  memcpy(f + 14, b->mac, 6);
  f[20] = b->id;
  f[21] = b->master ? 1 : 0;
  put32(f + 24, b->seq);
  put32(f + 28, b->uptime_ms);
  for (unsigned k = 0; k < ORG_ROLE_MAX && b->role[k]; ++k) f[32 + k] = (uint8_t)b->role[k];
  org_frame_seal(f, ORG_BREATH_BYTES);
  return ORG_BREATH_BYTES;
}

int org_decode_breath(const uint8_t *f, unsigned len, struct org_breath *b) {
  if (len != ORG_BREATH_BYTES || org_frame_id(f) != ORG_ID_BREATH) return -1;
  memcpy(b->mac, f + 14, 6);
  b->id = f[20];
  b->master = f[21] & 1;
  b->seq = get32(f + 24);
  b->uptime_ms = get32(f + 28);
  memcpy(b->role, f + 32, ORG_ROLE_MAX);
  b->role[ORG_ROLE_MAX] = 0;
  /* The breathing frame names its sender twice (Fig. 7.8 header and the
   * thesis' "frame ID + sender MAC" payload): they must agree. */
  if (memcmp(b->mac, f + 6, 6) != 0 || b->id == 0) return -1;
  return 0;
}

unsigned org_encode_breath_ack(uint8_t *f, const uint8_t dst[6], const uint8_t src[6],
                               const struct org_breath_ack *a) {
  frame_header(f, dst, src, ORG_ID_BREATH_ACK, ORG_ACK_BYTES);
  memcpy(f + 14, a->master_mac, 6);
  f[20] = a->master_id;
  f[21] = a->acked_id;
  put32(f + 22, a->acked_seq);
  org_frame_seal(f, ORG_ACK_BYTES);
  return ORG_ACK_BYTES;
}

int org_decode_breath_ack(const uint8_t *f, unsigned len, struct org_breath_ack *a) {
  if (len != ORG_ACK_BYTES || org_frame_id(f) != ORG_ID_BREATH_ACK) return -1;
  memcpy(a->master_mac, f + 14, 6);
  a->master_id = f[20];
  a->acked_id = f[21];
  a->acked_seq = get32(f + 22);
  return a->master_id ? 0 : -1;
}

static unsigned fragment_frame_len(unsigned data_len) {
  unsigned len = ORG_FRAG_DATA_OFFSET + data_len + ORG_CHECKSUM_BYTES;
  return len < ORG_MIN_FRAME ? ORG_MIN_FRAME : len;
}

unsigned org_encode_fragment(uint8_t *f, const uint8_t dst[6], const uint8_t src[6],
                             const struct org_fragment *fr) {
  const unsigned len = fragment_frame_len(fr->data_len);
  frame_header(f, dst, src, ORG_ID_DATA, ORG_FRAG_DATA_OFFSET);
  f[14] = fr->src;
  f[15] = fr->dst;
  put16(f + 16, fr->msg_id);
  put16(f + 18, fr->msg_type);
  put32(f + 20, fr->seq);
  put16(f + 24, fr->index);
  put16(f + 26, fr->count);
  put32(f + 28, fr->msg_len);
  put32(f + 32, fr->offset);
  put16(f + 36, fr->data_len);
  put16(f + 38, 0);
  memcpy(f + ORG_FRAG_DATA_OFFSET, fr->data, fr->data_len);
  memset(f + ORG_FRAG_DATA_OFFSET + fr->data_len, 0,
         len - ORG_CHECKSUM_BYTES - ORG_FRAG_DATA_OFFSET - fr->data_len);
  org_frame_seal(f, len);
  return len;
}

static uint32_t fragments_for(uint32_t len) {
  return (len + ORG_FRAG_DATA_MAX - 1) / ORG_FRAG_DATA_MAX;
}

int org_decode_fragment(const uint8_t *f, unsigned len, struct org_fragment *fr) {
  if (len < ORG_MIN_FRAME || org_frame_id(f) != ORG_ID_DATA) return -1;
  fr->src = f[14];
  fr->dst = f[15];
  fr->msg_id = get16(f + 16);
  fr->msg_type = get16(f + 18);
  fr->seq = get32(f + 20);
  fr->index = get16(f + 24);
  fr->count = get16(f + 26);
  fr->msg_len = get32(f + 28);
  fr->offset = get32(f + 32);
  fr->data_len = get16(f + 36);
  fr->data = f + ORG_FRAG_DATA_OFFSET;
  /* Every fragment describes its message whole; the fields must agree
   * with each other and with the frame length. */
  if (fr->src == 0 || fr->dst == 0) return -1;
  if (fr->count == 0 || fr->count > ORG_MAX_FRAGMENTS || fr->index >= fr->count) return -1;
  if (fragments_for(fr->msg_len) != fr->count) return -1;
  if (fr->offset != (uint32_t)fr->index * ORG_FRAG_DATA_MAX) return -1;
  const uint32_t want = fr->index + 1u < fr->count ? ORG_FRAG_DATA_MAX : fr->msg_len - fr->offset;
  if (fr->data_len != want) return -1;
  if (fragment_frame_len(fr->data_len) != len) return -1;
  return 0;
}

unsigned org_encode_data_ack(uint8_t *f, const uint8_t dst[6], const uint8_t src[6],
                             const struct org_data_ack *a) {
  frame_header(f, dst, src, ORG_ID_DATA_ACK, ORG_ACK_BYTES);
  f[14] = a->src;
  f[15] = a->dst;
  put16(f + 16, a->msg_id);
  put32(f + 18, a->seq);
  put32(f + 22, a->expected);
  org_frame_seal(f, ORG_ACK_BYTES);
  return ORG_ACK_BYTES;
}

int org_decode_data_ack(const uint8_t *f, unsigned len, struct org_data_ack *a) {
  if (len != ORG_ACK_BYTES || org_frame_id(f) != ORG_ID_DATA_ACK) return -1;
  a->src = f[14];
  a->dst = f[15];
  a->msg_id = get16(f + 16);
  a->seq = get32(f + 18);
  a->expected = get32(f + 22);
  return a->src && a->dst ? 0 : -1;
}

/* ---- engine helpers ------------------------------------------------------- */

static void event(struct org_engine *e, const char *name, uint32_t value) {
  if (e->io.event) e->io.event(e->io.ctx, name, value);
}

static int bit_get(const uint8_t *map, unsigned i) { return map[i >> 3] >> (i & 7) & 1; }
static void bit_set(uint8_t *map, unsigned i) { map[i >> 3] |= (uint8_t)(1u << (i & 7)); }

static int peer_find(const struct org_engine *e, uint8_t id) {
  return id ? (int)e->peer_slot[id] - 1 : -1;
}

static int peer_get(struct org_engine *e, uint8_t id) {
  int slot = peer_find(e, id);
  if (slot >= 0 || id == 0 || id == e->cfg.id) return slot;
  if (e->peers >= ORG_MAX_NEIGHBOURS) return -1;
  slot = e->peers++;
  e->peer_slot[id] = (uint8_t)(slot + 1);
  memset(&e->nb[slot], 0, sizeof e->nb[slot]);
  e->nb[slot].id = id;
  memset(&e->tx[slot], 0, sizeof e->tx[slot]);
  e->tx[slot].current = -1;
  memset(&e->rx[slot], 0, sizeof e->rx[slot]);
  e->rx[slot].slot = -1;
  return slot;
}

/* A transmit buffer for any frame; control frames (acknowledgements,
 * breathing) may take the ORG_TX_RESERVE ones data fragments leave. NULL
 * when none is free: the frame is not sent, and the protocol recovers (a
 * lost acknowledgement means a retransmission, a breath is sent later). */
static uint8_t *tx_buffer(struct org_engine *e) { return e->io.tx_begin(e->io.ctx); }

static void rx_abandon(struct org_engine *e, struct org_rx_peer *rx) {
  if (rx->slot >= 0) {
    e->slot[rx->slot].state = 0;
    event(e, "msg_dropped", rx->msg_id);
    rx->slot = -1;
  }
}

static void tx_finish(struct org_engine *e, struct org_tx_peer *tx, int ok) {
  struct org_tx_msg *m = &tx->queue[tx->current];
  m->state = ok ? ORG_SEND_DONE : ORG_SEND_FAILED;
  if (ok) {
    ++e->stats.msgs_sent;
    event(e, "msg_sent", m->len);
  } else {
    ++e->stats.msgs_failed;
    event(e, "msg_failed", m->msg_id);
  }
  tx->current = -1;
}

/* The destination went silent: what was going to it fails. */
static void tx_fail_all(struct org_engine *e, int slot) {
  struct org_tx_peer *tx = &e->tx[slot];
  if (tx->current >= 0) tx_finish(e, tx, 0);
  for (unsigned q = 0; q < ORG_TX_QUEUE; ++q) {
    if (tx->queue[q].state == ORG_SEND_QUEUED) {
      tx->current = (int8_t)q;
      tx_finish(e, tx, 0);
    }
  }
}

/* ---- breathing and the neighbour table ------------------------------------ */

static void send_breath(struct org_engine *e, uint32_t now) {
  uint8_t *f = tx_buffer(e);
  if (!f) return;
  struct org_breath b;
  memset(&b, 0, sizeof b);
  memcpy(b.mac, e->cfg.mac, 6);
  b.id = e->cfg.id;
  b.master = e->cfg.master;
  b.seq = e->breath_seq++;
  b.uptime_ms = now;
  memcpy(b.role, e->cfg.role, sizeof b.role);
  e->io.tx_end(e->io.ctx, org_encode_breath(f, broadcast_mac, &b));
  ++e->stats.breaths_tx;
  e->next_breath_ms += ORG_BREATH_PERIOD_MS;
  /* Fell behind (no transmit buffer for a while): breathe from now on. */
  if ((int32_t)(now - e->next_breath_ms) >= 0) e->next_breath_ms = now + ORG_BREATH_PERIOD_MS;
}

static void on_breath(struct org_engine *e, const uint8_t *f, unsigned len, uint32_t now) {
  struct org_breath b;
  if (org_decode_breath(f, len, &b) || b.id == e->cfg.id) {
    ++e->stats.frames_bad;
    event(e, "frame_bad", ORG_ID_BREATH);
    return;
  }
  const int slot = peer_get(e, b.id);
  if (slot < 0) return;
  struct org_neighbour *n = &e->nb[slot];
  ++e->stats.breaths_rx;
  /* A breathing sequence that goes back, or another MAC under the same
   * id: the module restarted; what was half sent to or from it is void. */
  const int restarted =
      n->used && (!org_seq_before(n->breath_seq, b.seq) || memcmp(n->mac, b.mac, 6) != 0);
  if (restarted) {
    struct org_tx_peer *tx = &e->tx[slot];
    if (tx->current >= 0) {
      tx->base = tx->sent = 0;
      memset(tx->acked, 0, sizeof tx->acked);
    }
    rx_abandon(e, &e->rx[slot]);
    e->rx[slot].synced = 0;
    event(e, "nb_restart", b.id);
  }
  memcpy(n->mac, b.mac, 6);
  n->master = b.master;
  memcpy(n->role, b.role, sizeof n->role);
  n->last_heard_ms = now;
  n->breath_seq = b.seq;
  ++n->breaths;
  n->used = 1;
  if (!n->active) {
    n->active = 1;
    event(e, "nb_active", b.id);
  }
  if (e->cfg.master) {
    uint8_t *a = tx_buffer(e);
    if (a) {
      struct org_breath_ack ack;
      memcpy(ack.master_mac, e->cfg.mac, 6);
      ack.master_id = e->cfg.id;
      ack.acked_id = b.id;
      ack.acked_seq = b.seq;
      e->io.tx_end(e->io.ctx, org_encode_breath_ack(a, b.mac, e->cfg.mac, &ack));
      ++e->stats.breath_acks_tx;
    }
  }
}

static void on_breath_ack(struct org_engine *e, const uint8_t *f, unsigned len, uint32_t now) {
  struct org_breath_ack a;
  if (org_decode_breath_ack(f, len, &a)) {
    ++e->stats.frames_bad;
    event(e, "frame_bad", ORG_ID_BREATH_ACK);
    return;
  }
  if (a.acked_id != e->cfg.id) return;
  ++e->stats.breath_acks_rx;
  if (!e->master_known || e->master_id != a.master_id) event(e, "master_ack", a.master_id);
  e->master_known = 1;
  e->master_id = a.master_id;
  memcpy(e->master_mac, a.master_mac, 6);
  e->master_heard_ms = now;
}

/* ---- messages: receiving -------------------------------------------------- */

static void send_data_ack(struct org_engine *e, const uint8_t *to_mac, uint8_t to_id,
                          uint16_t msg_id, uint32_t seq, uint32_t expected) {
  uint8_t *f = tx_buffer(e);
  if (!f) return;
  struct org_data_ack a = {e->cfg.id, to_id, msg_id, seq, expected};
  e->io.tx_end(e->io.ctx, org_encode_data_ack(f, to_mac, e->cfg.mac, &a));
  ++e->stats.acks_tx;
}

static int rx_slot_for(struct org_engine *e, uint32_t len) {
  for (unsigned k = 0; k < e->cfg.rx_slots; ++k) {
    if (e->slot[k].state == 0 && e->slot[k].capacity >= len) return (int)k;
  }
  return -1;
}

static void on_fragment(struct org_engine *e, const uint8_t *f, unsigned len, uint32_t now) {
  struct org_fragment fr;
  if (org_decode_fragment(f, len, &fr)) {
    ++e->stats.frames_bad;
    event(e, "frame_bad", ORG_ID_DATA);
    return;
  }
  if (fr.dst != e->cfg.id) {
    ++e->stats.frames_foreign;
    return;
  }
  const int peer = peer_get(e, fr.src);
  if (peer < 0) return;
  struct org_rx_peer *rx = &e->rx[peer];
  const uint8_t *src_mac = f + 6;
  const uint32_t base = fr.seq - fr.index;
  if (!(rx->slot >= 0 && rx->msg_id == fr.msg_id && rx->base_seq == base)) {
    if (rx->synced && org_seq_before(base, rx->expected)) {
      /* A message that is complete here already: the sender missed an
       * acknowledgement. */
      ++e->stats.duplicates;
      event(e, "duplicate", fr.seq);
      send_data_ack(e, src_mac, fr.src, fr.msg_id, fr.seq, rx->expected);
      return;
    }
    /* A new message: the sender moved on (it gave up the partial one). */
    rx_abandon(e, rx);
    const int s = rx_slot_for(e, fr.msg_len);
    if (s < 0) {
      /* No buffer (the app holds them all): no acknowledgement, so the
       * sender tries again later. */
      ++e->stats.rx_no_slot;
      event(e, "rx_no_slot", fr.src);
      return;
    }
    rx->slot = (int8_t)s;
    rx->msg_id = fr.msg_id;
    rx->base_seq = base;
    rx->expected = base;
    rx->frag_count = fr.count;
    rx->received = 0;
    rx->synced = 1;
    memset(rx->got, 0, (fr.count + 7u) / 8u);
    struct org_rx_slot *sl = &e->slot[s];
    sl->state = 1;
    sl->src = fr.src;
    sl->type = fr.msg_type;
    sl->msg_id = fr.msg_id;
    sl->len = fr.msg_len;
  }
  if (bit_get(rx->got, fr.index)) {
    ++e->stats.duplicates;
    event(e, "duplicate", fr.seq);
  } else {
    memcpy(e->slot[rx->slot].buf + fr.offset, fr.data, fr.data_len);
    bit_set(rx->got, fr.index);
    ++rx->received;
    ++e->stats.fragments_rx;
    while (rx->expected - base < rx->frag_count && bit_get(rx->got, rx->expected - base))
      ++rx->expected;
  }
  send_data_ack(e, src_mac, fr.src, fr.msg_id, fr.seq, rx->expected);
  if (rx->received == rx->frag_count) {
    struct org_rx_slot *sl = &e->slot[rx->slot];
    sl->state = 2;
    sl->done_ms = now;
    sl->order = e->completions++;
    ++e->stats.msgs_received;
    event(e, "msg_received", sl->len);
    rx->slot = -1;
  }
}

/* ---- messages: sending ---------------------------------------------------- */

static void send_fragment(struct org_engine *e, int peer, unsigned index) {
  struct org_tx_peer *tx = &e->tx[peer];
  const struct org_tx_msg *m = &tx->queue[tx->current];
  uint8_t *f = tx_buffer(e);
  if (!f) return;
  struct org_fragment fr;
  fr.src = e->cfg.id;
  fr.dst = m->dst;
  fr.msg_id = m->msg_id;
  fr.msg_type = m->type;
  fr.seq = tx->base_seq + index;
  fr.index = (uint16_t)index;
  fr.count = tx->frag_count;
  fr.msg_len = m->len;
  fr.offset = index * ORG_FRAG_DATA_MAX;
  fr.data_len = (uint16_t)(index + 1u < tx->frag_count ? ORG_FRAG_DATA_MAX : m->len - fr.offset);
  fr.data = m->data + fr.offset;
  e->io.tx_end(e->io.ctx, org_encode_fragment(f, e->nb[peer].mac, e->cfg.mac, &fr));
  ++e->stats.fragments_tx;
}

static void tx_start_next(struct org_engine *e, int peer) {
  struct org_tx_peer *tx = &e->tx[peer];
  int best = -1;
  for (unsigned q = 0; q < ORG_TX_QUEUE; ++q) {
    if (tx->queue[q].state == ORG_SEND_QUEUED &&
        (best < 0 || org_seq_before(tx->queue[q].order, tx->queue[best].order)))
      best = (int)q;
  }
  if (best < 0) return;
  struct org_tx_msg *m = &tx->queue[best];
  m->state = ORG_SEND_ACTIVE;
  tx->current = (int8_t)best;
  tx->frag_count = (uint16_t)fragments_for(m->len);
  tx->base_seq = tx->next_seq;
  tx->next_seq += tx->frag_count;
  tx->base = tx->sent = 0;
  memset(tx->acked, 0, sizeof tx->acked);
  event(e, "msg_start", m->len);
}

void org_engine_pump(struct org_engine *e, uint32_t now) {
  for (unsigned p = 0; p < e->peers; ++p) {
    struct org_tx_peer *tx = &e->tx[p];
    if (tx->current < 0) tx_start_next(e, (int)p);
    if (tx->current < 0) continue;
    while (tx->sent < tx->frag_count && (unsigned)(tx->sent - tx->base) < ORG_WINDOW &&
           e->io.tx_free(e->io.ctx) > ORG_TX_RESERVE) {
      send_fragment(e, (int)p, tx->sent);
      tx->sent_ms[tx->sent % ORG_WINDOW] = now;
      ++tx->sent;
    }
  }
}

static void on_data_ack(struct org_engine *e, const uint8_t *f, unsigned len, uint32_t now) {
  struct org_data_ack a;
  if (org_decode_data_ack(f, len, &a)) {
    ++e->stats.frames_bad;
    event(e, "frame_bad", ORG_ID_DATA_ACK);
    return;
  }
  if (a.dst != e->cfg.id) return;
  const int peer = peer_find(e, a.src);
  if (peer < 0) return;
  struct org_tx_peer *tx = &e->tx[peer];
  ++e->stats.acks_rx;
  if (tx->current < 0 || tx->queue[tx->current].msg_id != a.msg_id) return; /* stale */
  const uint32_t index = a.seq - tx->base_seq;
  if (index < tx->sent) bit_set(tx->acked, index);
  uint32_t upto = org_seq_before(a.expected, tx->base_seq) ? 0 : a.expected - tx->base_seq;
  if (upto > tx->sent) upto = tx->sent; /* never beyond what went out */
  for (uint32_t k = tx->base; k < upto; ++k) bit_set(tx->acked, k);
  while (tx->base < tx->sent && bit_get(tx->acked, tx->base)) ++tx->base;
  if (tx->base == tx->frag_count) tx_finish(e, tx, 1);
  org_engine_pump(e, now);
}

/* ---- the engine ----------------------------------------------------------- */

void org_engine_init(struct org_engine *e, const struct org_engine_config *cfg,
                     const struct org_io *io, struct org_tx_peer *tx, struct org_rx_peer *rx,
                     uint32_t now_ms) {
  memset(e, 0, sizeof *e);
  e->cfg = *cfg;
  if (!e->cfg.rto_ms) e->cfg.rto_ms = ORG_RTO_MS;
  if (e->cfg.rx_slots > ORG_MAX_RX_SLOTS) e->cfg.rx_slots = ORG_MAX_RX_SLOTS;
  e->io = *io;
  e->tx = tx;
  e->rx = rx;
  for (unsigned k = 0; k < e->cfg.rx_slots; ++k) {
    e->slot[k].buf = e->cfg.rx_buf[k];
    e->slot[k].capacity = e->cfg.rx_buf[k] ? e->cfg.rx_capacity : 0;
  }
  if (!crc_table_ready) crc_table_init();
  e->next_breath_ms = now_ms; /* the first breath at once */
}

void org_engine_receive(struct org_engine *e, const uint8_t *f, unsigned len, uint32_t now) {
  ++e->stats.frames_rx;
  if (len >= ORG_HEADER_BYTES) {
    const unsigned id = org_frame_id(f);
    if (id != ORG_ID_BREATH && id != ORG_ID_BREATH_ACK && id != ORG_ID_DATA &&
        id != ORG_ID_DATA_ACK) {
      ++e->stats.frames_foreign; /* another protocol on the same network */
      return;
    }
  }
  if (org_frame_check(f, len)) {
    /* Not ours, or damaged on the way: dropped (the sender retransmits
     * what matters). */
    ++e->stats.frames_bad;
    event(e, "frame_bad", len >= ORG_HEADER_BYTES ? org_frame_id(f) : 0);
    return;
  }
  if (memcmp(f + 6, e->cfg.mac, 6) == 0) return; /* our own, reflected */
  if (memcmp(f, e->cfg.mac, 6) != 0 && memcmp(f, broadcast_mac, 6) != 0) {
    ++e->stats.frames_foreign;
    return;
  }
  switch (org_frame_id(f)) {
    case ORG_ID_BREATH: on_breath(e, f, len, now); break;
    case ORG_ID_BREATH_ACK: on_breath_ack(e, f, len, now); break;
    case ORG_ID_DATA: on_fragment(e, f, len, now); break;
    case ORG_ID_DATA_ACK: on_data_ack(e, f, len, now); break;
  }
}

void org_engine_tick(struct org_engine *e, uint32_t now) {
  if ((int32_t)(now - e->next_breath_ms) >= 0) send_breath(e, now);
  for (unsigned p = 0; p < e->peers; ++p) {
    struct org_neighbour *n = &e->nb[p];
    if (n->active && now - n->last_heard_ms >= ORG_BREATH_PERIOD_MS + ORG_SILENCE_MS) {
      n->active = 0;
      event(e, "nb_inactive", n->id);
      tx_fail_all(e, (int)p);
      rx_abandon(e, &e->rx[p]);
    }
  }
  if (e->master_known && now - e->master_heard_ms >= ORG_BREATH_PERIOD_MS + ORG_SILENCE_MS) {
    e->master_known = 0;
    event(e, "master_lost", e->master_id);
  }
  for (unsigned p = 0; p < e->peers; ++p) {
    struct org_tx_peer *tx = &e->tx[p];
    if (tx->current < 0) continue;
    for (unsigned k = tx->base; k < tx->sent; ++k) {
      if (bit_get(tx->acked, k) || now - tx->sent_ms[k % ORG_WINDOW] < e->cfg.rto_ms) continue;
      if (e->io.tx_free(e->io.ctx) <= ORG_TX_RESERVE) break;
      send_fragment(e, (int)p, k);
      tx->sent_ms[k % ORG_WINDOW] = now;
      ++tx->queue[tx->current].retransmits;
      ++e->stats.retransmits;
      event(e, "retransmit", tx->base_seq + k);
    }
  }
  org_engine_pump(e, now);
}

int org_engine_send(struct org_engine *e, uint8_t dst, uint16_t type, const void *data,
                    uint32_t len, uint32_t now) {
  if (len == 0 || len > ORG_MAX_FRAGMENTS * ORG_FRAG_DATA_MAX || !data) return -3;
  const int peer = peer_find(e, dst);
  if (peer < 0 || !e->nb[peer].active) return -1;
  struct org_tx_peer *tx = &e->tx[peer];
  for (unsigned q = 0; q < ORG_TX_QUEUE; ++q) {
    struct org_tx_msg *m = &tx->queue[q];
    if (m->state != ORG_SEND_FREE) continue;
    m->state = ORG_SEND_QUEUED;
    m->dst = dst;
    m->msg_id = tx->next_msg_id++;
    m->type = type;
    m->data = data;
    m->len = len;
    m->retransmits = 0;
    m->order = tx->next_order++;
    org_engine_pump(e, now);
    return peer * (int)ORG_TX_QUEUE + (int)q;
  }
  return -2;
}

int org_engine_send_poll(struct org_engine *e, int handle, uint32_t *retransmits) {
  if (handle < 0 || handle >= (int)(e->peers * ORG_TX_QUEUE)) return ORG_SEND_FREE;
  struct org_tx_msg *m = &e->tx[handle / (int)ORG_TX_QUEUE].queue[handle % (int)ORG_TX_QUEUE];
  const int state = m->state;
  if (retransmits) *retransmits = m->retransmits;
  if (state == ORG_SEND_DONE || state == ORG_SEND_FAILED) m->state = ORG_SEND_FREE;
  return state;
}

int org_engine_received(const struct org_engine *e) {
  int best = -1;
  for (unsigned k = 0; k < e->cfg.rx_slots; ++k) {
    if (e->slot[k].state == 2 &&
        (best < 0 || org_seq_before(e->slot[k].order, e->slot[best].order)))
      best = (int)k;
  }
  return best;
}

void org_engine_release(struct org_engine *e, int slot) {
  if (slot >= 0 && slot < (int)e->cfg.rx_slots && e->slot[slot].state == 2) e->slot[slot].state = 0;
}

const struct org_neighbour *org_engine_find(const struct org_engine *e, uint8_t id) {
  const int slot = peer_find(e, id);
  return slot >= 0 && e->nb[slot].used ? &e->nb[slot] : 0;
}
