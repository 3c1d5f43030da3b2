/* Direct-form-I biquad cascade in Q14 fixed point and in float; step/impulse response. */
#include <stdint.h>
#include <stdio.h>

struct bq { int16_t b0, b1, b2, a1, a2; int16_t x1, x2, y1, y2; };

static int16_t bq_run(struct bq *f, int16_t x) {
  int64_t acc = (int64_t)f->b0 * x + (int32_t)f->b1 * f->x1 + (int32_t)f->b2 * f->x2 -
                (int32_t)f->a1 * f->y1 - (int32_t)f->a2 * f->y2;
  acc >>= 14;
  int16_t y = acc > 32767 ? 32767 : acc < -32768 ? -32768 : (int16_t)acc;
  f->x2 = f->x1; f->x1 = x; f->y2 = f->y1; f->y1 = y;
  return y;
}

int main(void) {
  struct bq st[2] = {{1024, 2048, 1024, -24000, 9800, 0, 0, 0, 0},
                     {2000, -4000, 2000, -30000, 14000, 0, 0, 0, 0}};
  uint32_t h = 0;
  for (int n = 0; n < 100; n++) {
    int16_t x = n < 50 ? 8000 : (n == 60 ? 30000 : 0);
    int16_t y = bq_run(&st[1], bq_run(&st[0], x));
    h = h * 33 + (uint16_t)y;
    if (n % 5 == 0) printf("n=%d y=%d\n", n, y);
  }
  printf("h=%08x\n", h);
  float b0 = 0.0675f, b1 = 0.135f, b2 = 0.0675f, a1 = -1.143f, a2 = 0.4128f;
  float x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  for (int n = 0; n < 30; n++) {
    float x = n == 0 ? 1.0f : 0.0f;
    float y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1; x1 = x; y2 = y1; y1 = y;
    printf("%.6f ", (double)y);
  }
  printf("\n");
  return 0;
}
