/* Histogram, cumulative distribution, histogram equalisation, Otsu threshold. */
#include <stdint.h>
#include <stdio.h>

#define W 64
#define H 48

int main(void) {
  static uint8_t img[H][W];
  uint32_t s = 2024;
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      s = s * 1664525u + 1013904223u;
      int base = ((x - 32) * (x - 32) + (y - 24) * (y - 24) < 300) ? 180 : 60;
      img[y][x] = (uint8_t)(base + (int)(s >> 28) * 3);
    }
  unsigned hist[256] = {0}, cdf[256];
  for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) hist[img[y][x]]++;
  unsigned c = 0;
  for (int i = 0; i < 256; i++) c += hist[i], cdf[i] = c;
  for (int i = 0; i < 256; i++) if (hist[i]) printf("%d:%u ", i, hist[i]);
  printf("\n");
  unsigned cmin = 0;
  for (int i = 0; i < 256; i++) if (cdf[i]) { cmin = cdf[i]; break; }
  uint32_t h = 0;
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      unsigned v = (cdf[img[y][x]] - cmin) * 255u / (W * H - cmin);
      h = h * 31 + v;
    }
  printf("equalised digest %08x\n", h);
  double sum = 0, sumb = 0, wb = 0, best = 0;
  int thr = 0;
  for (int i = 0; i < 256; i++) sum += (double)i * hist[i];
  for (int t = 0; t < 256; t++) {
    wb += hist[t];
    if (wb == 0) continue;
    double wf = W * H - wb;
    if (wf == 0) break;
    sumb += (double)t * hist[t];
    double mb = sumb / wb, mf = (sum - sumb) / wf;
    double between = wb * wf * (mb - mf) * (mb - mf);
    if (between > best) best = between, thr = t;
  }
  printf("otsu threshold %d\n", thr);
  return 0;
}
