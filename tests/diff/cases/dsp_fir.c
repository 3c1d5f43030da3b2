/* FIR filter: Q15 coefficients, 32-bit and 40-bit-style accumulation, block processing. */
#include <stdint.h>
#include <stdio.h>

#define TAPS 16
#define LEN 128

static const int16_t coef[TAPS] = {-120, -340, 210, 1200, 2900, 4800, 6300, 7000,
                                   7000, 6300, 4800, 2900, 1200, 210, -340, -120};

int main(void) {
  int16_t x[LEN + TAPS] = {0}, y[LEN];
  uint32_t s = 1;
  for (int i = 0; i < LEN; i++) {
    s = s * 1103515245u + 12345u;
    int v = (i % 16 < 8 ? 20000 : -20000) + (int)((s >> 16) & 0xfff) - 2048;
    x[TAPS - 1 + i] = (int16_t)v;
  }
  uint32_t h = 0;
  for (int n = 0; n < LEN; n++) {
    int32_t acc = 0;
    for (int k = 0; k < TAPS; k++) acc += (int32_t)coef[k] * x[n + TAPS - 1 - k];
    acc = (acc + (1 << 14)) >> 15;
    y[n] = acc > 32767 ? 32767 : acc < -32768 ? -32768 : (int16_t)acc;
    h = h * 31 + (uint16_t)y[n];
  }
  for (int n = 0; n < LEN; n += 8) printf("y[%3d]=%6d\n", n, y[n]);
  printf("h=%08x\n", h);
  int64_t e = 0;
  for (int n = 0; n < LEN; n++) e += (int64_t)y[n] * y[n];
  printf("energy=%lld\n", (long long)e);
  return 0;
}
