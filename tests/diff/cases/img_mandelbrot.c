/* Mandelbrot set in Q12 fixed point (ASCII art) and in double (iteration counts). */
#include <stdio.h>

int main(void) {
  const int W = 60, H = 24, MAXIT = 60;
  unsigned total = 0;
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      int cr = -2 * 4096 + x * (3 * 4096) / W, ci = -4096 * 5 / 4 + y * (5 * 4096 / 2) / H;
      int zr = 0, zi = 0, it = 0;
      while (it < MAXIT) {
        int zr2 = (zr * zr) >> 12, zi2 = (zi * zi) >> 12;
        if (zr2 + zi2 > 4 * 4096) break;
        zi = ((2 * zr * zi) >> 12) + ci;
        zr = zr2 - zi2 + cr;
        it++;
      }
      total += it;
      putchar(" .,:;ox%#@"[it * 9 / MAXIT]);
    }
    putchar('\n');
  }
  printf("fixed total=%u\n", total);
  total = 0;
  for (int y = 0; y < 16; y++)
    for (int x = 0; x < 16; x++) {
      double cr = -0.75 + x * 0.01, ci = 0.1 + y * 0.01, zr = 0, zi = 0;
      int it = 0;
      while (it < 200 && zr * zr + zi * zi <= 4.0) {
        double t = zr * zr - zi * zi + cr;
        zi = 2 * zr * zi + ci;
        zr = t;
        it++;
      }
      total += it;
    }
  printf("double total=%u\n", total);
  return 0;
}
