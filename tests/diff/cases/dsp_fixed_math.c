/* Fixed-point math kernels: CORDIC atan/sin/cos in Q16, reciprocal by Newton in Q16. */
#include <stdint.h>
#include <stdio.h>

static const int32_t atan_tab[16] = {51472, 30386, 16055, 8150, 4091, 2047, 1024, 512,
                                     256, 128, 64, 32, 16, 8, 4, 2};

static void cordic(int32_t ang, int32_t *c, int32_t *s) {
  int32_t x = 39797, y = 0, z = ang;
  for (int i = 0; i < 16; i++) {
    int32_t dx = x >> i, dy = y >> i;
    if (z >= 0) x -= dy, y += dx, z -= atan_tab[i];
    else x += dy, y -= dx, z += atan_tab[i];
  }
  *c = x, *s = y;
}

static int32_t recip_q16(int32_t d) {
  int32_t x = 65536 * 2 / 3;
  for (int i = 0; i < 6; i++) x = (int32_t)(((int64_t)x * (2 * 65536 - (((int64_t)d * x) >> 16))) >> 16);
  return x;
}

int main(void) {
  for (int deg = -90; deg <= 90; deg += 15) {
    int32_t ang = (int32_t)((int64_t)deg * 205887 / 180);  /* pi in Q16 = 205887 */
    int32_t c, s;
    cordic(ang, &c, &s);
    printf("%4d deg: cos=%6d sin=%6d\n", deg, c, s);
  }
  for (int32_t d = 65536 / 2; d < 65536 * 2; d += 65536 / 8) printf("1/%d=%d ", d, recip_q16(d));
  printf("\n");
  return 0;
}
