/* The organism library (docs/firmware.md "Organism protocol"): what every
 * module role links. It runs the protocol engine (orgsim/organism/proto.h)
 * from interrupts only — EMAC receive (DMA1 ring), EMAC transmit (DMA2),
 * and a 1 kHz tick from GP timer 7, all at IVG11 so they never preempt one
 * another — and the app's thread waits in IDLE between them. The app calls
 * org_start() once and then the org_* functions below from main(); they
 * mask interrupts only for the few instructions that touch shared state.
 *
 * Hardware it takes: the EMAC with DMA1/DMA2, GP timer 7 (output off),
 * IVG11, 16 + 16 frame buffers in SDRAM, descriptors in L1 data. */
#ifndef ORGSIM_ORGANISM_H
#define ORGSIM_ORGANISM_H

#include <orgsim/organism/proto.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ORG_TICK_HZ 1000u
#define ORG_IVG 11u
#define ORG_TIMER 7u

/* Message types the apps use (the library carries any 16-bit type). */
#define ORG_MSG_TEXT 1u
#define ORG_MSG_IMAGE_YUV422 2u /* a whole frame, YUYV, width x height x 2 bytes */
#define ORG_MSG_FEATURES 3u

struct org_config {
  uint8_t id;     /* module id, 1-255 */
  uint8_t master; /* acknowledges breathing frames */
  uint8_t mac[6];
  char role[ORG_ROLE_MAX + 1];
  uint32_t rto_ms;      /* retransmission timeout, 0: ORG_RTO_MS */
  unsigned rx_slots;    /* reassembly buffers, 0: 2 */
  uint32_t rx_capacity; /* bytes each, 0: 320 x 240 x 2 */
  uint8_t quiet;        /* no neighbour table on the console */
};

/* The organism's keys of the command line (docs/firmware.md): id=N,
 * role=NAME, mac=XX:XX:XX:XX:XX:XX, master=0|1, rto=MS, quiet=0|1. Other
 * key=value words are the app's (org_arg); words without '=' are errors.
 * Without mac=, the MAC is 3a:15:02:56:44:(0x40 + id) (the thesis' Ch. 8
 * numbering). Returns 0, or -1 with a message in err. */
int org_parse_args(int argc, char **argv, struct org_config *cfg, char *err, unsigned err_size);
/* The value of key=VALUE on the command line, or NULL. */
const char *org_arg(int argc, char **argv, const char *key);
/* org_arg as an unsigned number (decimal or 0x hex); `fallback` when the
 * key is absent; -1 into *bad when the value is not a number. */
uint32_t org_arg_uint(int argc, char **argv, const char *key, uint32_t fallback, int *bad);

/* Programs the MAC into EMAC_ADDRLO/HI, brings up the PHY (waits up to 3 s
 * for the link; without one it carries on, frames flow when it comes),
 * starts receive, transmit and the tick, and sends the first breath.
 * Returns 0, or -1 (no PHY answers, no memory for the buffers). */
int org_start(const struct org_config *cfg);

/* Milliseconds since the core's reset (CYCLES at org_start, then ticks). */
uint32_t org_now_ms(void);

/* Sleeps (IDLE) until org_now_ms() >= ms, printing the neighbour table on
 * the console when a second has passed (as every org wait does). */
void org_sleep_until(uint32_t ms);
/* Waits until module `id` is an active neighbour: 0, or -1 at `until_ms`. */
int org_wait_active(uint8_t id, uint32_t until_ms);

/* Sends `len` bytes to module `dst` as a message of `type`; `data` must
 * stay unchanged until org_send_wait returns. Returns a handle >= 0, or
 * -1: `dst` is not an active neighbour, -2: queue full, -3: bad length. */
int org_send(uint8_t dst, uint16_t type, const void *data, uint32_t len);
/* Waits for the message: ORG_SEND_DONE (every fragment acknowledged) or
 * ORG_SEND_FAILED (the destination went inactive); `retransmits` (may be
 * NULL) gets the fragments sent again. */
int org_send_wait(int handle, uint32_t *retransmits);

struct org_message {
  int slot;
  uint8_t src;
  uint16_t type;
  const uint8_t *data;
  uint32_t len;
  uint32_t at_ms; /* when its last fragment arrived */
};
/* Waits for a complete message until `until_ms` (UINT32_MAX: forever):
 * 0 with *m filled (the buffer is the app's until org_release), -1. */
int org_receive(struct org_message *m, uint32_t until_ms);
void org_release(struct org_message *m);

/* A copy of the neighbour entry of module `id`: 0, or -1 when never heard. */
int org_neighbour(uint8_t id, struct org_neighbour *out);
struct org_stats org_get_stats(void);
/* The engine's events reach the simulator as trace markers
 * (orgsim_marker); this adds the app's through the same path. */
void org_marker(const char *name, uint32_t value);

/* "t=S.mmm": seconds since reset with milliseconds, for console lines. */
void org_print_time(uint32_t ms);

#ifdef __cplusplus
}
#endif

#endif /* ORGSIM_ORGANISM_H */
