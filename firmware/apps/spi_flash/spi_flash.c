/* The SPI driver with the M25P32-style serial flash on SPISSEL1
 * (docs/firmware.md "Examples"): JEDEC ID, status, a 4 KB READ at offset
 * 0x1000 (CRC-32 against the host's CRC of the same bytes of the flash
 * image), then a page program of 256 bytes into erased flash and its read
 * back. tests/firmware loads a known file as the flash image. */
#include <orgsim/rt/ov7670.h> /* rt_crc32 */
#include <orgsim/runtime.h>
#include <stdio.h>

#define FLASH_SSEL 1
#define READ_AT 0x1000u
#define READ_LEN 4096u
#define PROGRAM_AT 0x3F0000u /* last sector: erased in a short image */

static uint8_t buf[READ_LEN];
static uint8_t page[256], back[256];

int main(void) {
  spi_init(4, 1); /* SCK = SCLK / 8 = 12.5 MHz, mode 3 */
  printf("spi: flash id %06lx status %02x\n", (unsigned long)spi_flash_read_id(FLASH_SSEL),
         spi_flash_status(FLASH_SSEL));
  spi_flash_read(FLASH_SSEL, READ_AT, buf, READ_LEN);
  printf("spi: read %u bytes at 0x%lx crc32 %08lx\n", READ_LEN, (unsigned long)READ_AT,
         (unsigned long)rt_crc32(buf, READ_LEN));
  for (unsigned k = 0; k < sizeof page; ++k) page[k] = (uint8_t)(k * 13 + 7);
  const uint8_t status = spi_flash_program_page(FLASH_SSEL, PROGRAM_AT, page, sizeof page);
  spi_flash_read(FLASH_SSEL, PROGRAM_AT, back, sizeof back);
  unsigned diff = 0;
  for (unsigned k = 0; k < sizeof page; ++k) diff += back[k] != page[k];
  printf("spi: page program status %02x, %u bytes differ\n", status, diff);
  spi_disable();
  return diff ? 1 : 0;
}
