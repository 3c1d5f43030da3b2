/* 3x3 convolutions (blur, sobel, sharpen) on a generated 8-bit image, with clamping. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define W 40
#define H 30

static uint8_t img[H][W], out[H][W];

static void conv(const int k[9], int div, int bias) {
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      int s = 0;
      for (int j = -1; j <= 1; j++)
        for (int i = -1; i <= 1; i++) {
          int yy = y + j < 0 ? 0 : y + j >= H ? H - 1 : y + j;
          int xx = x + i < 0 ? 0 : x + i >= W ? W - 1 : x + i;
          s += k[(j + 1) * 3 + i + 1] * img[yy][xx];
        }
      s = s / div + bias;
      out[y][x] = (uint8_t)(s < 0 ? 0 : s > 255 ? 255 : s);
    }
}

static uint32_t digest(void) {
  uint32_t h = 2166136261u;
  for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) h = (h ^ out[y][x]) * 16777619u;
  return h;
}

int main(void) {
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) img[y][x] = (uint8_t)((x * 6 + y * 3) ^ ((x / 8 + y / 6) & 1 ? 0x80 : 0));
  static const int blur[9] = {1, 2, 1, 2, 4, 2, 1, 2, 1}, sobx[9] = {-1, 0, 1, -2, 0, 2, -1, 0, 1},
                   sharp[9] = {0, -1, 0, -1, 5, -1, 0, -1, 0};
  conv(blur, 16, 0);
  printf("blur %08x %d %d\n", digest(), out[10][10], out[29][39]);
  conv(sobx, 1, 128);
  printf("sobel %08x %d %d\n", digest(), out[5][8], out[15][16]);
  conv(sharp, 1, 0);
  printf("sharp %08x\n", digest());
  for (int y = 0; y < H; y += 3) {
    for (int x = 0; x < W; x++) putchar(" .:-=+*#%@"[out[y][x] / 26]);
    putchar('\n');
  }
  return 0;
}
