/* Radix-2 fixed-point FFT (Q15 twiddles from a quarter-wave table, per-stage scaling). */
#include <stdint.h>
#include <stdio.h>

#define N 64

static int16_t sintab[N];

static void make_sin(void) {
  /* integer sine approximation via a rotation recurrence in Q30 */
  int64_t c = 1LL << 30, s = 0;
  const int64_t cd = 1073741824LL * 0.99518472667219688, sd = 1073741824LL * 0.0980171403295606;
  for (int i = 0; i < N; i++) {
    sintab[i] = (int16_t)(s >> 15);
    int64_t nc = (c * cd - s * sd) >> 30, ns = (s * cd + c * sd) >> 30;
    c = nc, s = ns;
  }
}
static int16_t sinq(int k) { k &= N - 1; return sintab[k]; }
static int16_t cosq(int k) { return sinq(k + N / 4); }

int main(void) {
  make_sin();
  int16_t re[N], im[N];
  for (int i = 0; i < N; i++) re[i] = (int16_t)(sinq(3 * i) / 2 + sinq(10 * i) / 4), im[i] = 0;
  for (int i = 1, j = 0; i < N; i++) {
    int bit = N >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) { int16_t t = re[i]; re[i] = re[j]; re[j] = t; t = im[i]; im[i] = im[j]; im[j] = t; }
  }
  for (int len = 2; len <= N; len <<= 1) {
    int step = N / len;
    for (int i = 0; i < N; i += len)
      for (int k = 0; k < len / 2; k++) {
        int32_t wr = cosq(k * step), wi = -sinq(k * step);
        int a = i + k, b = i + k + len / 2;
        int32_t tr = (wr * re[b] - wi * im[b]) >> 15, ti = (wr * im[b] + wi * re[b]) >> 15;
        re[b] = (int16_t)((re[a] - tr) >> 1); im[b] = (int16_t)((im[a] - ti) >> 1);
        re[a] = (int16_t)((re[a] + tr) >> 1); im[a] = (int16_t)((im[a] + ti) >> 1);
      }
  }
  for (int k = 0; k < N / 2; k++) {
    int32_t mag = (int32_t)re[k] * re[k] + (int32_t)im[k] * im[k];
    printf("bin %2d: %6d %6d |%d|\n", k, re[k], im[k], mag);
  }
  return 0;
}
