/* SPI master driver (all SPI registers 16-bit), core-driven: a TDBR write
 * starts a transfer (TIMOD 01), RXS says the received byte is in RDBR.
 * Slave selects by software (CPHA 1 leaves SPISSELn to SPI_FLG). */
#include <orgsim/bf537.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/spi.h>

void spi_init(uint16_t baud_div, int mode3) {
  if (baud_div < 2) baud_div = 2;
  mmr_write16(SPI_CTL, 0);
  mmr_write16(SPI_BAUD, baud_div);
  mmr_write16(SPI_FLG, 0xFF00); /* every select high, none driven */
  mmr_write16(SPI_STAT, SPI_STAT_MODF | SPI_STAT_TXE | SPI_STAT_TXCOL); /* W1C errors */
  mmr_write16(SPI_CTL,
              (uint16_t)(SPI_SPE | SPI_MSTR | SPI_TIMOD_TX | SPI_CPHA | (mode3 ? SPI_CPOL : 0)));
  rt_ssync();
  (void)mmr_read16(SPI_SHADOW);
  if (mmr_read16(SPI_STAT) & SPI_STAT_RXS) (void)mmr_read16(SPI_RDBR);
}

void spi_select(unsigned ssel) {
  const uint16_t f = mmr_read16(SPI_FLG);
  mmr_write16(SPI_FLG, (uint16_t)((f | SPI_FLG_FLS(ssel)) & ~SPI_FLG_FLG(ssel)));
  rt_ssync();
}

void spi_deselect(unsigned ssel) {
  const uint16_t f = mmr_read16(SPI_FLG);
  mmr_write16(SPI_FLG, (uint16_t)(f | SPI_FLG_FLG(ssel)));
  rt_ssync();
}

uint8_t spi_xfer(uint8_t out) {
  while (mmr_read16(SPI_STAT) & SPI_STAT_TXS) {
  }
  mmr_write16(SPI_TDBR, out);
  rt_ssync();
  while (!(mmr_read16(SPI_STAT) & SPI_STAT_RXS)) {
  }
  return (uint8_t)mmr_read16(SPI_RDBR);
}

void spi_disable(void) {
  mmr_write16(SPI_CTL, 0);
  rt_ssync();
}

uint32_t spi_flash_read_id(unsigned ssel) {
  spi_select(ssel);
  spi_xfer(0x9F);
  uint32_t id = (uint32_t)spi_xfer(0) << 16;
  id |= (uint32_t)spi_xfer(0) << 8;
  id |= spi_xfer(0);
  spi_deselect(ssel);
  return id;
}

uint8_t spi_flash_status(unsigned ssel) {
  spi_select(ssel);
  spi_xfer(0x05);
  const uint8_t s = spi_xfer(0);
  spi_deselect(ssel);
  return s;
}

void spi_flash_read(unsigned ssel, uint32_t addr, void *buf, uint32_t len) {
  uint8_t *out = (uint8_t *)buf;
  spi_select(ssel);
  spi_xfer(0x03);
  spi_xfer((uint8_t)(addr >> 16));
  spi_xfer((uint8_t)(addr >> 8));
  spi_xfer((uint8_t)addr);
  for (uint32_t k = 0; k < len; ++k) out[k] = spi_xfer(0);
  spi_deselect(ssel);
}

uint8_t spi_flash_program_page(unsigned ssel, uint32_t addr, const void *data, uint32_t len) {
  const uint8_t *in = (const uint8_t *)data;
  spi_select(ssel);
  spi_xfer(0x06); /* WREN */
  spi_deselect(ssel);
  spi_select(ssel);
  spi_xfer(0x02); /* PP */
  spi_xfer((uint8_t)(addr >> 16));
  spi_xfer((uint8_t)(addr >> 8));
  spi_xfer((uint8_t)addr);
  for (uint32_t k = 0; k < len && k < 256; ++k) spi_xfer(in[k]);
  spi_deselect(ssel); /* programming starts at the rising select */
  uint8_t s;
  while ((s = spi_flash_status(ssel)) & 0x01) {
  }
  return s;
}
