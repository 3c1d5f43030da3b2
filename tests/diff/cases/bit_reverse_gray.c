/* Bit reversal, byte swaps, rotates, Gray code encode/decode. */
#include <stdint.h>
#include <stdio.h>

static uint32_t rev32(uint32_t x) {
  x = (x >> 1 & 0x55555555u) | (x & 0x55555555u) << 1;
  x = (x >> 2 & 0x33333333u) | (x & 0x33333333u) << 2;
  x = (x >> 4 & 0x0f0f0f0fu) | (x & 0x0f0f0f0fu) << 4;
  x = (x >> 8 & 0x00ff00ffu) | (x & 0x00ff00ffu) << 8;
  return x >> 16 | x << 16;
}
static uint32_t rotl(uint32_t x, unsigned r) { return (x << (r & 31)) | (x >> ((32 - r) & 31)); }
static uint32_t gray(uint32_t x) { return x ^ (x >> 1); }
static uint32_t ungray(uint32_t g) {
  for (uint32_t s = 1; s < 32; s <<= 1) g ^= g >> s;
  return g;
}

int main(void) {
  volatile uint32_t v[] = {0, 1, 0x80000000u, 0x12345678u, 0xf0f0f0f0u, 0xdeadbeefu, 0xffffffffu};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; i++) {
    uint32_t x = v[i];
    printf("%08x rev=%08x bswap=%08x bswap16=%04x rotl7=%08x rotr3=%08x\n", x, rev32(x),
           __builtin_bswap32(x), __builtin_bswap16((uint16_t)x), rotl(x, 7), rotl(x, 29));
    printf("   %016llx\n", (unsigned long long)__builtin_bswap64(((uint64_t)x << 32) | ~x));
  }
  int ok = 1;
  for (uint32_t i = 0; i < 64; i++) {
    uint32_t g = gray(i);
    if (ungray(g) != i || __builtin_popcount(g ^ gray(i + 1)) != 1) ok = 0;
    printf("%u", g & 1);
  }
  printf("\ngray ok=%d g(1000)=%u\n", ok, gray(1000));
  return 0;
}
