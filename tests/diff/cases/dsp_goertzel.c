/* Goertzel tone detection (DTMF) in Q15 fixed point on synthesised tones. */
#include <stdint.h>
#include <stdio.h>

#define N 205
static const int freqs[8] = {697, 770, 852, 941, 1209, 1336, 1477, 1633};
/* 2*cos(2*pi*k/N) in Q14 for k = round(N*f/8000) */
static const int16_t coef[8] = {27980, 26956, 25701, 24219, 19073, 16325, 13085, 9315};
static int16_t sine_tab[256];

static int16_t isin(uint32_t phase) { return sine_tab[(phase >> 24) & 255]; }

int main(void) {
  /* quarter-wave sine by polynomial in Q15 */
  for (int i = 0; i < 256; i++) {
    int q = i & 63, quad = i >> 6;
    int x = (quad & 1) ? 64 - q : q;
    int32_t t = x * 32768 / 64;               /* 0..1 in Q15 of a quarter turn */
    int32_t t2 = (int32_t)(((int64_t)t * t) >> 15);
    int32_t s = (int32_t)(((int64_t)t * (51472 - ((t2 * 21167) >> 15))) >> 15);  /* ~ sin(pi/2 t) */
    if (s > 32767) s = 32767;
    sine_tab[i] = (int16_t)((quad & 2) ? -s : s);
  }
  const int keys[][2] = {{0, 4}, {1, 5}, {2, 6}, {3, 7}, {2, 4}};
  for (int k = 0; k < 5; k++) {
    uint32_t p1 = 0, p2 = 0;
    uint32_t d1 = (uint32_t)((uint64_t)freqs[keys[k][0]] * 4294967296ULL / 8000);
    uint32_t d2 = (uint32_t)((uint64_t)freqs[keys[k][1]] * 4294967296ULL / 8000);
    int16_t x[N];
    for (int n = 0; n < N; n++, p1 += d1, p2 += d2) x[n] = (int16_t)((isin(p1) >> 2) + (isin(p2) >> 2));
    int best[2] = {-1, -1};
    int64_t pw[8];
    for (int f = 0; f < 8; f++) {
      int32_t s1 = 0, s2 = 0;
      for (int n = 0; n < N; n++) {
        int32_t s0 = x[n] + (int32_t)(((int64_t)coef[f] * s1) >> 14) - s2;
        s2 = s1;
        s1 = s0;
      }
      pw[f] = (int64_t)s1 * s1 + (int64_t)s2 * s2 - (((int64_t)coef[f] * s1 >> 14) * s2);
    }
    for (int g = 0; g < 2; g++) {
      int64_t m = -1;
      for (int f = g * 4; f < g * 4 + 4; f++) if (pw[f] > m) m = pw[f], best[g] = f;
    }
    printf("tone %d+%d detected %d+%d power %lld %lld\n", freqs[keys[k][0]], freqs[keys[k][1]],
           freqs[best[0]], freqs[best[1]], (long long)(pw[best[0]] >> 10), (long long)(pw[best[1]] >> 10));
  }
  return 0;
}
