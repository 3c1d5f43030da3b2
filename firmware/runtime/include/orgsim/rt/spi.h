/* SPI master (ADSP-BF537 Hardware Reference, "SPI Compatible Port
 * Controllers"), core-driven transfers (TIMOD 01: a TDBR write starts one),
 * and an M25P-style serial flash on a slave select. */
#ifndef ORGSIM_RT_SPI_H
#define ORGSIM_RT_SPI_H

#include <stdint.h>

/* Master, 8-bit, mode 0 or 3 (CPOL = CPHA = `mode3`), SCK = SCLK / (2 *
 * baud_div), baud_div >= 2. */
void spi_init(uint16_t baud_div, int mode3);
void spi_select(unsigned ssel); /* drives SPISSELn low (1-7) */
void spi_deselect(unsigned ssel);
uint8_t spi_xfer(uint8_t out);
void spi_disable(void);

/* M25P-style flash on slave select `ssel`: JEDEC ID (RDID 0x9F, 3 bytes),
 * READ (0x03) of `len` bytes from a 24-bit address. */
uint32_t spi_flash_read_id(unsigned ssel);
void spi_flash_read(unsigned ssel, uint32_t addr, void *buf, uint32_t len);
uint8_t spi_flash_status(unsigned ssel);
/* WREN, PP (up to 256 bytes within one page) and a wait until WIP clears;
 * returns the final status register. */
uint8_t spi_flash_program_page(unsigned ssel, uint32_t addr, const void *data, uint32_t len);

#endif /* ORGSIM_RT_SPI_H */
