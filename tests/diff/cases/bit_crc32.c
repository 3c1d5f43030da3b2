/* CRC-32 (table and bitwise), CRC-16-CCITT, Adler-32 over generated data. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint32_t table[256];

static void mktable(void) {
  for (uint32_t i = 0; i < 256; i++) {
    uint32_t c = i;
    for (int k = 0; k < 8; k++) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
}
static uint32_t crc32_tab(const uint8_t *p, size_t n) {
  uint32_t c = 0xffffffffu;
  while (n--) c = table[(c ^ *p++) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}
static uint32_t crc32_bit(const uint8_t *p, size_t n) {
  uint32_t c = 0xffffffffu;
  while (n--) {
    c ^= *p++;
    for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xedb88320u & -(c & 1));
  }
  return ~c;
}
static uint16_t crc16(const uint8_t *p, size_t n) {
  uint16_t c = 0xffff;
  while (n--) {
    c ^= (uint16_t)(*p++ << 8);
    for (int k = 0; k < 8; k++) c = c & 0x8000 ? (uint16_t)((c << 1) ^ 0x1021) : (uint16_t)(c << 1);
  }
  return c;
}
static uint32_t adler32(const uint8_t *p, size_t n) {
  uint32_t a = 1, b = 0;
  while (n--) a = (a + *p++) % 65521, b = (b + a) % 65521;
  return b << 16 | a;
}

int main(void) {
  mktable();
  const char *s = "123456789";
  printf("crc32(\"%s\")=%08x %08x crc16=%04x adler=%08x\n", s, crc32_tab((const uint8_t *)s, 9),
         crc32_bit((const uint8_t *)s, 9), crc16((const uint8_t *)s, 9),
         adler32((const uint8_t *)s, 9));
  static uint8_t buf[4096];
  uint32_t x = 1;
  for (int i = 0; i < 4096; i++) x = x * 1103515245u + 12345u, buf[i] = (uint8_t)(x >> 16);
  for (size_t n = 1; n <= 4096; n *= 4)
    printf("n=%u %08x %08x %04x %08x\n", (unsigned)n, crc32_tab(buf, n), crc32_bit(buf, n),
           crc16(buf, n), adler32(buf, n));
  return 0;
}
