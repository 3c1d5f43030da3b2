/* Example (b), docs/firmware.md: 100 Ethernet frames of varying size
 * (60 to 1514 bytes without FCS) through the EMAC's internal loopback
 * (OPMODE.LB), each sent by DMA2 and received by DMA1 with the status-word
 * descriptors. The program compares every frame it gets back, prints the
 * count and a CRC-32 over all received frames; tests/firmware computes the
 * CRC of the same frames on the host. */
#include <orgsim/runtime.h>
#include <stdio.h>
#include <string.h>

#define FRAMES 100
#define MIN_LEN 60
#define MAX_LEN 1514

static const uint8_t mac[6] = {0x02, 0x00, 0x5E, 0x10, 0x00, 0x01};
static uint8_t tx[MAX_LEN], rx[MAX_LEN + 4];

static uint32_t crc32_update(uint32_t c, const uint8_t *p, size_t n) {
  while (n--) {
    c ^= *p++;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1)));
  }
  return c;
}

static unsigned frame_len(unsigned k) { return MIN_LEN + (k * 137u) % (MAX_LEN - MIN_LEN + 1); }

static void make_frame(unsigned k, unsigned len) {
  memcpy(tx, mac, 6); /* to ourselves: passes the address filter */
  memcpy(tx + 6, mac, 6);
  tx[12] = 0x88; /* EtherType 0x88B5: local experimental */
  tx[13] = 0xB5;
  for (unsigned i = 14; i < len; ++i) tx[i] = (uint8_t)(k + i * 7);
}

int main(void) {
  emac_init(mac, 1);
  const uint16_t bmsr = emac_mdio_read(EMAC_PHY_ADDR, 1);
  printf("emac: phy link %s\n", (bmsr & 0x0004) ? "up" : "down");
  emac_start();
  unsigned ok = 0, bytes = 0;
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned k = 0; k < FRAMES; ++k) {
    const unsigned len = frame_len(k);
    make_frame(k, len);
    emac_rx_arm();
    const uint32_t txs = emac_tx(tx, len);
    uint32_t rxs = 0;
    const int got = emac_rx(rx, sizeof rx, &rxs);
    if (!(txs & EMAC_TX_OK) || got != (int)len || memcmp(rx, tx, len) != 0) {
      printf("emac: frame %u (%u bytes): tx status 0x%08lx rx %d status 0x%08lx\n", k, len,
             (unsigned long)txs, got, (unsigned long)rxs);
      continue;
    }
    ++ok;
    bytes += len;
    crc = crc32_update(crc, rx, len);
  }
  emac_stop();
  printf("emac: %u frames, %u ok, %u bytes, crc32 %08lx\n", FRAMES, ok, bytes, (unsigned long)~crc);
  return ok == FRAMES ? 0 : 1;
}
