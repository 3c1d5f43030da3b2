/* Unaligned data via memcpy and packed structs, aligned attributes, byte/half/word
   accesses at every offset, endianness checks. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

struct __attribute__((packed)) hdr { uint8_t tag; uint32_t len; uint16_t crc; uint64_t stamp; };

static uint8_t buf[64] __attribute__((aligned(32)));

int main(void) {
  for (int i = 0; i < 64; i++) buf[i] = (uint8_t)(i * 17 + 1);
  printf("aligned32=%d\n", ((uintptr_t)buf & 31) == 0);
  for (int off = 0; off < 8; off++) {
    uint16_t h; uint32_t w; uint64_t d;
    memcpy(&h, buf + off, 2); memcpy(&w, buf + off, 4); memcpy(&d, buf + off, 8);
    printf("off %d: %04x %08x %016llx\n", off, h, w, (unsigned long long)d);
  }
  struct hdr hs[3];
  for (int i = 0; i < 3; i++) { hs[i].tag = (uint8_t)i; hs[i].len = 0x01020304u * (i + 1); hs[i].crc = (uint16_t)(0xabcd + i); hs[i].stamp = 0x1122334455667788ULL + i; }
  for (int i = 0; i < 3; i++) { hs[i].len += 5; hs[i].stamp <<= 4; }
  for (int i = 0; i < 3; i++) printf("hdr %u %08x %04x %016llx\n", hs[i].tag, hs[i].len, hs[i].crc, (unsigned long long)hs[i].stamp);
  printf("sizeof hdr=%u\n", (unsigned)sizeof(struct hdr));
  uint32_t one = 1;
  printf("little endian=%d\n", *(uint8_t *)&one == 1);
  uint32_t words[4] = {0x11223344u, 0x55667788u, 0x99aabbccu, 0xddeeff00u};
  uint8_t *bp = (uint8_t *)words;
  uint16_t *hp = (uint16_t *)words;
  for (int i = 0; i < 16; i++) printf("%02x", bp[i]);
  printf(" |");
  for (int i = 0; i < 8; i++) printf(" %04x", hp[i]);
  printf("\n");
  int8_t sb = (int8_t)bp[7];
  int16_t sh = (int16_t)hp[5];
  printf("sign-extended loads %d %d\n", sb, sh);
  return 0;
}
