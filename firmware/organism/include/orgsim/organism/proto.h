/* The organism protocol engine (docs/firmware.md "Organism protocol"): the
 * frames of the thesis' Fig. 7.8 on raw Ethernet, breathing and the
 * neighbour table, and the message layer (fragmentation, reassembly,
 * acknowledgement, retransmission with a sliding window). Pure C99 without
 * hardware access: the firmware (firmware/organism/src/node.c) drives it
 * from the EMAC and timer interrupts, host tests (tests/firmware) drive it
 * directly. Time is in milliseconds from the caller; frames go out through
 * the caller's transmit slots (struct org_io). Not reentrant: every call on
 * one engine must come from one context at a time. */
#ifndef ORGSIM_ORGANISM_PROTO_H
#define ORGSIM_ORGANISM_PROTO_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- frame layout (Fig. 7.8) ---------------------------------------------
 * destination MAC (6) | source MAC (6) | frame ID (2, big-endian) | user
 * data | checksum (4). The frame ID is the EtherType field: values >= 0x0600
 * (ASCII mnemonics "OB", "OA", "OD", "OK"; not IEEE-registered, the
 * organism's network is closed). The checksum is CRC-32 (IEEE 802.3
 * polynomial, reflected 0xEDB88320, initial and final inversion, as zlib's
 * crc32) over the frame ID and the user data (bytes 12 .. length - 5),
 * stored big-endian in the last four bytes. Every frame is at least
 * ORG_MIN_FRAME bytes (user data zero-padded), so the EMAC never pads it and
 * the received length (without the FCS) locates the checksum. */
#define ORG_ID_BREATH 0x4F42u     /* "OB": breathing frame, broadcast */
#define ORG_ID_BREATH_ACK 0x4F41u /* "OA": the master's acknowledgement */
#define ORG_ID_DATA 0x4F44u       /* "OD": one fragment of a message */
#define ORG_ID_DATA_ACK 0x4F4Bu   /* "OK": acknowledgement of a fragment */

#define ORG_HEADER_BYTES 14u
#define ORG_CHECKSUM_BYTES 4u
#define ORG_MIN_FRAME 60u /* without FCS: the Ethernet minimum */
#define ORG_MAX_FRAME 1514u
#define ORG_BREATH_BYTES 100u /* header + user data + checksum */
#define ORG_ACK_BYTES 60u
#define ORG_FRAG_HEADER 26u /* user-data header of a fragment */
#define ORG_FRAG_DATA_OFFSET (ORG_HEADER_BYTES + ORG_FRAG_HEADER) /* 40 */
#define ORG_FRAG_DATA_MAX 1464u                                   /* 40 + 1464 + 4 = 1508 <= 1514 */
#define ORG_ROLE_MAX 16u /* role name bytes in a breathing frame */

/* ---- timing and sizes ---------------------------------------------------- */
#define ORG_BREATH_PERIOD_MS 100u /* 10 Hz (thesis 7.2.1) */
/* Silent for 2 s (thesis 7.2.1): the silence starts when the next breath
 * was due, so a neighbour is inactive ORG_BREATH_PERIOD_MS +
 * ORG_SILENCE_MS after the last frame heard from it. */
#define ORG_SILENCE_MS 2000u
#define ORG_WINDOW 8u  /* fragments outstanding per destination */
#define ORG_RTO_MS 30u /* retransmission timeout (default) */
#define ORG_MAX_NEIGHBOURS 32u
#define ORG_MAX_FRAGMENTS 1024u /* per message: 1024 x 1464 B = 1.4 MiB */
#define ORG_TX_QUEUE 4u         /* messages queued per destination */
#define ORG_MAX_RX_SLOTS 4u
#define ORG_TX_RESERVE 3u /* transmit slots kept for control frames */

/* ---- checksum and frame codec --------------------------------------------- */
uint32_t org_crc32(const void *data, size_t n);
uint32_t org_crc32_update(uint32_t crc, const void *data, size_t n); /* crc: 0 to start */

/* Fills the checksum of a frame of `len` bytes (header and user data
 * written, the last four bytes are the checksum's place). */
void org_frame_seal(uint8_t *frame, unsigned len);
/* 0 when `len` bytes are a well-formed organism frame (length, frame ID,
 * checksum); -1 otherwise. */
int org_frame_check(const uint8_t *frame, unsigned len);
unsigned org_frame_id(const uint8_t *frame);

struct org_breath {
  uint8_t mac[6];
  uint8_t id;
  uint8_t master;
  uint32_t seq;
  uint32_t uptime_ms;
  char role[ORG_ROLE_MAX + 1];
};
struct org_breath_ack {
  uint8_t master_mac[6];
  uint8_t master_id;
  uint8_t acked_id;
  uint32_t acked_seq;
};
struct org_fragment {
  uint8_t src, dst;
  uint16_t msg_id, msg_type;
  uint32_t seq;
  uint16_t index, count;
  uint32_t msg_len, offset;
  uint16_t data_len;
  const uint8_t *data;
};
struct org_data_ack {
  uint8_t src, dst; /* src: the receiver that acknowledges */
  uint16_t msg_id;
  uint32_t seq;      /* the fragment acknowledged */
  uint32_t expected; /* cumulative: every seq before it has arrived */
};

/* Encoders write a whole sealed frame into `frame` (ORG_MAX_FRAME bytes)
 * and return its length. */
unsigned org_encode_breath(uint8_t *frame, const uint8_t dst[6], const struct org_breath *b);
unsigned org_encode_breath_ack(uint8_t *frame, const uint8_t dst[6], const uint8_t src[6],
                               const struct org_breath_ack *a);
unsigned org_encode_fragment(uint8_t *frame, const uint8_t dst[6], const uint8_t src[6],
                             const struct org_fragment *f);
unsigned org_encode_data_ack(uint8_t *frame, const uint8_t dst[6], const uint8_t src[6],
                             const struct org_data_ack *a);
/* Decoders: 0 on success, -1 when the frame (already checked) has another
 * frame ID or inconsistent fields. */
int org_decode_breath(const uint8_t *frame, unsigned len, struct org_breath *b);
int org_decode_breath_ack(const uint8_t *frame, unsigned len, struct org_breath_ack *a);
int org_decode_fragment(const uint8_t *frame, unsigned len, struct org_fragment *f);
int org_decode_data_ack(const uint8_t *frame, unsigned len, struct org_data_ack *a);

/* Serial-number order of 32-bit sequence numbers (RFC 1982 style). */
static inline int org_seq_before(uint32_t a, uint32_t b) { return (int32_t)(a - b) < 0; }

/* ---- the engine ----------------------------------------------------------- */
struct org_io {
  void *ctx;
  /* A free transmit buffer of ORG_MAX_FRAME bytes, or NULL when none. */
  uint8_t *(*tx_begin)(void *ctx);
  /* Queues the frame written into the buffer tx_begin returned. */
  void (*tx_end)(void *ctx, unsigned len);
  /* Free transmit buffers. */
  unsigned (*tx_free)(void *ctx);
  /* A trace point (the firmware's marker): name is a string literal. */
  void (*event)(void *ctx, const char *name, uint32_t value);
};

struct org_neighbour {
  uint8_t mac[6];
  uint8_t id;
  uint8_t master;
  uint8_t active;
  uint8_t used;
  char role[ORG_ROLE_MAX + 1];
  uint32_t last_heard_ms;
  uint32_t breath_seq;
  uint32_t breaths; /* breathing frames heard */
};

enum org_send_state {
  ORG_SEND_FREE = 0,
  ORG_SEND_QUEUED,
  ORG_SEND_ACTIVE,
  ORG_SEND_DONE,
  ORG_SEND_FAILED
};

struct org_tx_msg {
  uint8_t state; /* enum org_send_state */
  uint8_t dst;
  uint16_t msg_id, type;
  const uint8_t *data;
  uint32_t len;
  uint32_t retransmits;
  uint32_t order; /* queued messages go out in this order */
};

/* Sending side towards one destination. */
struct org_tx_peer {
  uint32_t next_seq; /* seq of the next message's first fragment */
  uint16_t next_msg_id;
  struct org_tx_msg queue[ORG_TX_QUEUE];
  uint32_t next_order;
  int8_t current; /* queue index of the message going out, -1: none */
  /* The current message: fragments [0, sent) went out at least once;
   * base is the lowest unacknowledged one. */
  uint32_t base_seq;
  uint16_t frag_count, base, sent;
  uint32_t sent_ms[ORG_WINDOW]; /* by index % ORG_WINDOW */
  uint8_t acked[ORG_MAX_FRAGMENTS / 8];
};

/* Receiving side from one source. */
struct org_rx_peer {
  uint8_t synced, busy;
  int8_t slot; /* reassembly slot of the current message, -1: none */
  uint16_t msg_id;
  uint32_t expected; /* next seq in order */
  uint32_t base_seq;
  uint16_t frag_count, received;
  uint8_t got[ORG_MAX_FRAGMENTS / 8];
};

struct org_rx_slot {
  uint8_t *buf;
  uint32_t capacity;
  uint8_t state; /* 0 free, 1 reassembling, 2 complete (the app's) */
  uint8_t src;
  uint16_t type, msg_id;
  uint32_t len;
  uint32_t done_ms;
  uint32_t order; /* completion order */
};

struct org_stats {
  uint32_t frames_rx, frames_tx, frames_bad, frames_foreign;
  uint32_t breaths_tx, breaths_rx, breath_acks_tx, breath_acks_rx;
  uint32_t fragments_tx, fragments_rx, retransmits, duplicates, acks_tx, acks_rx;
  uint32_t msgs_sent, msgs_failed, msgs_received, rx_no_slot;
};

struct org_engine_config {
  uint8_t id;
  uint8_t master;
  uint8_t mac[6];
  char role[ORG_ROLE_MAX + 1];
  uint32_t rto_ms;   /* 0: ORG_RTO_MS */
  unsigned rx_slots; /* reassembly buffers (<= ORG_MAX_RX_SLOTS) */
  uint8_t *rx_buf[ORG_MAX_RX_SLOTS];
  uint32_t rx_capacity; /* bytes of each */
};

struct org_engine {
  struct org_engine_config cfg;
  struct org_io io;
  struct org_neighbour nb[ORG_MAX_NEIGHBOURS];
  /* By module id (1-255; index 0 unused). */
  struct org_tx_peer *tx; /* ORG_MAX_NEIGHBOURS, by slot */
  struct org_rx_peer *rx;
  uint8_t peer_slot[256]; /* module id -> peer slot + 1 (0: none) */
  uint8_t peers;
  struct org_rx_slot slot[ORG_MAX_RX_SLOTS];
  uint32_t completions;
  uint32_t breath_seq, next_breath_ms;
  uint8_t master_id, master_mac[6];
  uint32_t master_heard_ms;
  uint8_t master_known;
  struct org_stats stats;
};

/* tx and rx are ORG_MAX_NEIGHBOURS entries each (caller's memory). */
void org_engine_init(struct org_engine *e, const struct org_engine_config *cfg,
                     const struct org_io *io, struct org_tx_peer *tx, struct org_rx_peer *rx,
                     uint32_t now_ms);
/* A received frame (destination MAC .. checksum, no FCS). */
void org_engine_receive(struct org_engine *e, const uint8_t *frame, unsigned len, uint32_t now_ms);
/* Periodic work: breathing, the silence check, retransmissions. Call at
 * least every millisecond or so (the firmware: every timer tick). */
void org_engine_tick(struct org_engine *e, uint32_t now_ms);
/* Sends fragments while the window and the transmit buffers allow (the
 * firmware calls it when a transmit buffer frees up). */
void org_engine_pump(struct org_engine *e, uint32_t now_ms);

/* Queues a message of `len` bytes (the caller keeps `data` unchanged until
 * it is done or failed) to module `dst`. Returns a handle >= 0, or -1: no
 * active neighbour `dst`, -2: the queue is full, -3: too long or empty. */
int org_engine_send(struct org_engine *e, uint8_t dst, uint16_t type, const void *data,
                    uint32_t len, uint32_t now_ms);
/* enum org_send_state of a handle; a DONE or FAILED handle is freed by
 * this call. */
int org_engine_send_poll(struct org_engine *e, int handle, uint32_t *retransmits);

/* The oldest complete message: its slot index, or -1. */
int org_engine_received(const struct org_engine *e);
void org_engine_release(struct org_engine *e, int slot);

const struct org_neighbour *org_engine_find(const struct org_engine *e, uint8_t id);

#ifdef __cplusplus
}
#endif

#endif /* ORGSIM_ORGANISM_PROTO_H */
