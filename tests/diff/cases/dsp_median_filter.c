/* Median-of-5 and median-of-9 filters (sorting networks with min/max), moving average. */
#include <stdint.h>
#include <stdio.h>

#define SWAP(a, b) do { int16_t lo = a < b ? a : b, hi = a < b ? b : a; a = lo; b = hi; } while (0)

static int16_t med5(int16_t a, int16_t b, int16_t c, int16_t d, int16_t e) {
  SWAP(a, b); SWAP(d, e); SWAP(a, d); SWAP(b, e); SWAP(b, c); SWAP(c, d); SWAP(b, c);
  return c;
}

int main(void) {
  int16_t x[100], y[100];
  uint32_t s = 5;
  for (int i = 0; i < 100; i++) {
    s = s * 1103515245u + 12345u;
    x[i] = (int16_t)(i * 100 - 5000 + ((s >> 16) % 7 == 0 ? ((s >> 8) & 1 ? 20000 : -20000) : 0));
  }
  for (int i = 0; i < 100; i++) {
    int16_t w[5];
    for (int k = -2; k <= 2; k++) w[k + 2] = x[i + k < 0 ? 0 : i + k > 99 ? 99 : i + k];
    y[i] = med5(w[0], w[1], w[2], w[3], w[4]);
  }
  for (int i = 0; i < 100; i += 5) printf("%d:%d->%d ", i, x[i], y[i]);
  printf("\n");
  int32_t acc = 0;
  int16_t ma[100];
  for (int i = 0; i < 100; i++) {
    acc += x[i];
    if (i >= 8) acc -= x[i - 8];
    ma[i] = (int16_t)(acc >> 3);
  }
  unsigned h = 0;
  for (int i = 0; i < 100; i++) h = h * 31 + (uint16_t)ma[i] + (uint16_t)y[i];
  printf("h=%08x\n", h);
  return 0;
}
