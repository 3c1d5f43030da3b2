/* Bit-manipulation idioms: isolate lowest bit, next power of two, bit interleave, sign. */
#include <stdint.h>
#include <stdio.h>

static uint32_t next_pow2(uint32_t x) {
  x--;
  x |= x >> 1; x |= x >> 2; x |= x >> 4; x |= x >> 8; x |= x >> 16;
  return x + 1;
}
static uint32_t morton(uint16_t x, uint16_t y) {
  uint32_t r = 0;
  for (int i = 0; i < 16; i++) r |= ((uint32_t)(x >> i & 1) << (2 * i)) | ((uint32_t)(y >> i & 1) << (2 * i + 1));
  return r;
}
static int sign(int x) { return (x > 0) - (x < 0); }
static uint32_t ins_bits(uint32_t w, uint32_t v, int pos, int len) {
  uint32_t m = ((len == 32) ? 0xffffffffu : ((1u << len) - 1)) << pos;
  return (w & ~m) | ((v << pos) & m);
}

int main(void) {
  volatile int vals[] = {0, 1, 2, 3, 5, 100, 1023, 1024, 65537, -7, 0x40000001};
  for (unsigned i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    int x = vals[i];
    uint32_t u = (uint32_t)x;
    printf("%d: low=%x clrlow=%x np2=%x pow2=%d sign=%d abs=%d sx12=%d\n", x, u & -u, u & (u - 1),
           next_pow2(u), u && !(u & (u - 1)), sign(x), (x ^ (x >> 31)) - (x >> 31),
           (int)((u << 20)) >> 20);
  }
  printf("morton %08x %08x\n", morton(0xffff, 0), morton(0x1234, 0xabcd));
  uint32_t w = 0xaaaaaaaau;
  for (int p = 0; p < 32; p += 5) w = ins_bits(w, (uint32_t)p, p, 4), printf("%08x ", w);
  printf("\n");
  return 0;
}
