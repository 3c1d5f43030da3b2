/* popcount/clz/ctz/ffs/parity builtins vs portable loops, 32 and 64 bit. */
#include <stdint.h>
#include <stdio.h>

static int pop_loop(uint32_t x) { int n = 0; while (x) x &= x - 1, n++; return n; }
static int clz_loop(uint32_t x) { int n = 0; while (n < 32 && !(x & 0x80000000u)) x <<= 1, n++; return n; }

int main(void) {
  uint32_t x = 0x12345678;
  int bad = 0;
  for (int i = 0; i < 200; i++) {
    x ^= x << 13; x ^= x >> 17; x ^= x << 5;
    uint32_t v = x >> (i % 32);
    int p = __builtin_popcount(v), c = v ? __builtin_clz(v) : 32, t = v ? __builtin_ctz(v) : 32;
    if (p != pop_loop(v) || c != clz_loop(v)) bad++;
    if (i < 40) printf("%08x pop=%d clz=%d ctz=%d ffs=%d par=%d clrsb=%d\n", v, p, c, t,
                       __builtin_ffs((int)v), __builtin_parity(v), __builtin_clrsb((int)v));
  }
  uint64_t y = 0x0123456789abcdefULL;
  for (int i = 0; i < 20; i++) {
    y = y * 6364136223846793005ULL + 1442695040888963407ULL;
    uint64_t v = y >> (i * 3);
    printf("%016llx pop=%d clz=%d ctz=%d\n", (unsigned long long)v, __builtin_popcountll(v),
           v ? __builtin_clzll(v) : 64, v ? __builtin_ctzll(v) : 64);
  }
  printf("bad=%d\n", bad);
  return 0;
}
