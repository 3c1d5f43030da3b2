/* Two-wire interface master (ADSP-BF537 Hardware Reference, "Two-Wire
 * Interface"), with the SCCB mode the OmniVision sensors need. Addresses
 * are 7-bit (OV7670: 0x21, i.e. 0x42 write / 0x43 read). */
#ifndef ORGSIM_RT_TWI_H
#define ORGSIM_RT_TWI_H

#include <stdint.h>

#define TWI_OK 0
#define TWI_ERR_ADDR_NAK (-1)
#define TWI_ERR_DATA_NAK (-2)
#define TWI_ERR_LOST_ARB (-3)
#define TWI_ERR_TIMEOUT (-4)

/* Enables the TWI at `khz` SCL (prescaler for a 10 MHz internal clock from
 * SCLK; 50 % duty). sccb: SCCB mode (no ACK checking of data bytes by
 * the slave). */
void twi_init(uint32_t khz, int sccb);
/* Master transmit of len (1-254) bytes to `addr`. */
int twi_write(uint8_t addr, const uint8_t *data, unsigned len);
/* Master receive of len (1-254) bytes from `addr`. */
int twi_read(uint8_t addr, uint8_t *data, unsigned len);

/* SCCB register access: write = [reg, value]; read = write [reg], stop,
 * then read one byte (SCCB has no repeated start). */
int sccb_write(uint8_t addr, uint8_t reg, uint8_t value);
int sccb_read(uint8_t addr, uint8_t reg, uint8_t *value);

#endif /* ORGSIM_RT_TWI_H */
