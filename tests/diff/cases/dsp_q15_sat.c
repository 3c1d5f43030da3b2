/* Q15 arithmetic in portable C: saturating add/sub/mul/round, over edge values. */
#include <stdint.h>
#include <stdio.h>

static int16_t sat16(int32_t x) { return x > 32767 ? 32767 : x < -32768 ? -32768 : (int16_t)x; }
static int16_t qadd(int16_t a, int16_t b) { return sat16((int32_t)a + b); }
static int16_t qsub(int16_t a, int16_t b) { return sat16((int32_t)a - b); }
static int16_t qmul(int16_t a, int16_t b) { return sat16(((int32_t)a * b) >> 15); }
static int16_t qmulr(int16_t a, int16_t b) { return sat16(((int32_t)a * b + 0x4000) >> 15); }

int main(void) {
  volatile int16_t v[] = {0, 1, -1, 16384, -16384, 32767, -32768, 12345, -23456, 100};
  int n = sizeof v / sizeof v[0];
  uint32_t h = 0;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      int16_t a = v[i], b = v[j];
      int16_t r[4] = {qadd(a, b), qsub(a, b), qmul(a, b), qmulr(a, b)};
      printf("%6d %6d: %6d %6d %6d %6d\n", a, b, r[0], r[1], r[2], r[3]);
      for (int k = 0; k < 4; k++) h = h * 65599 + (uint16_t)r[k];
    }
  }
  printf("h=%08x\n", h);
  return 0;
}
