/* Ethernet MAC (ADSP-BF537 Hardware Reference, "Ethernet MAC") with its
 * PHY over MDIO; frames move by DMA1 (receive) and DMA2 (transmit), each
 * frame as two large descriptors: the buffer, then the 32-bit status word
 * the EMAC writes back. A transmit buffer starts with a 16-bit byte count;
 * a receive buffer gets the frame length halfword (RXDWA) in front of the
 * frame. */
#ifndef ORGSIM_RT_EMAC_H
#define ORGSIM_RT_EMAC_H

#include <stdint.h>

#define EMAC_MAX_FRAME 1556u /* 1518 + VLAN tags, rounded to words */
#define EMAC_PHY_ADDR 1u

/* MDIO (SCLK / 2(MDCDIV + 1) = about 2.5 MHz). */
uint16_t emac_mdio_read(unsigned phy, unsigned reg);
void emac_mdio_write(unsigned phy, unsigned reg, uint16_t value);

/* Resets the MAC, sets the station address, MDC, RXDWA and OPMODE
 * (full duplex; `loopback`: internal loopback, LB). Leaves RX/TX off. */
void emac_init(const uint8_t mac[6], int loopback);
/* Turns receive and transmit on (RE, TE). */
void emac_start(void);
void emac_stop(void);

/* Queues one receive buffer (arms DMA1): up to EMAC_MAX_FRAME bytes. */
void emac_rx_arm(void);
/* Transmits a frame of len bytes (destination address first, no FCS) and
 * waits for its status: returns the TX status word (EMAC_TX_OK when
 * sent) or 0 on a timeout. */
uint32_t emac_tx(const void *frame, unsigned len);
/* Waits for the armed receive buffer; copies the frame (no FCS) to buf and
 * returns its length, or -1 on a timeout or a bad status. `status` (may be
 * NULL) gets the RX status word. */
int emac_rx(void *buf, unsigned max, uint32_t *status);

#endif /* ORGSIM_RT_EMAC_H */
