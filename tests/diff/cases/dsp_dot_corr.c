/* Dot products (16x16->32/64), cross-correlation peak search, RMS via integer sqrt. */
#include <stdint.h>
#include <stdio.h>

static uint32_t isqrt(uint64_t x) {
  uint64_t r = 0, bit = 1ULL << 62;
  while (bit > x) bit >>= 2;
  while (bit) {
    if (x >= r + bit) x -= r + bit, r = (r >> 1) + bit;
    else r >>= 1;
    bit >>= 2;
  }
  return (uint32_t)r;
}

int main(void) {
  int16_t a[256], b[256];
  for (int i = 0; i < 256; i++) {
    a[i] = (int16_t)(((i * 37) % 128 - 64) * 400);
    b[i] = (int16_t)(((i * 37 + 90) % 128 - 64) * 400);
  }
  int32_t d32 = 0;
  int64_t d64 = 0;
  for (int i = 0; i < 256; i++) d32 += (a[i] * b[i]) >> 8, d64 += (int32_t)a[i] * b[i];
  printf("dot32=%d dot64=%lld\n", d32, (long long)d64);
  int best = 0;
  int64_t bestv = INT64_MIN;
  for (int lag = -20; lag <= 20; lag++) {
    int64_t s = 0;
    for (int i = 0; i < 256; i++) {
      int j = i + lag;
      if (j >= 0 && j < 256) s += (int32_t)a[i] * b[j];
    }
    if (s > bestv) bestv = s, best = lag;
  }
  printf("peak lag=%d val=%lld\n", best, (long long)bestv);
  uint64_t ss = 0;
  for (int i = 0; i < 256; i++) ss += (uint64_t)((int32_t)a[i] * a[i]);
  printf("rms=%u isqrt(2^40)=%u isqrt(99)=%u\n", isqrt(ss / 256), isqrt(1ULL << 40), isqrt(99));
  return 0;
}
