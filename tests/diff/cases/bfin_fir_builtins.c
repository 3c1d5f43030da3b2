/* A Q15 FIR and a vector dot product written with Blackfin builtins (the way DSP
   code on this part is usually written), cross-checked against portable C. */
#include <stdio.h>

typedef short fract16;
typedef int fract32;
typedef short fract2x16 __attribute__((vector_size(4)));

#define TAPS 12
#define LEN 64

static int sat32(long long x) { return x > 0x7fffffffLL ? 0x7fffffff : x < -0x80000000LL ? (int)0x80000000 : (int)x; }

int main(void) {
  static fract16 h[TAPS], x[LEN + TAPS];
  for (int k = 0; k < TAPS; k++) h[k] = (fract16)(3000 - 500 * (k - TAPS / 2) * (k - TAPS / 2) / 4);
  unsigned s = 77;
  for (int i = 0; i < LEN + TAPS; i++) s = s * 1103515245u + 12345u, x[i] = (fract16)(s >> 16);
  int mism = 0;
  unsigned dig = 0;
  for (int n = 0; n < LEN; n++) {
    fract32 acc = 0;
    long long ref = 0;
    for (int k = 0; k < TAPS; k++) {
      acc = __builtin_bfin_add_fr1x32(acc, __builtin_bfin_mult_fr1x32(h[k], x[n + k]));
      long long p = (long long)h[k] * x[n + k] * 2;
      if (h[k] == -32768 && x[n + k] == -32768) p = 0x7fffffff;
      ref = sat32(ref + p);
    }
    if (acc != (int)ref) mism++;
    fract16 y = __builtin_bfin_round_fr1x32(acc);
    dig = dig * 131 + (unsigned short)y;
    if (n % 8 == 0) printf("y[%d]=%d acc=%08x\n", n, y, (unsigned)acc);
  }
  printf("fir digest %08x mismatches %d\n", dig, mism);
  fract2x16 vacc = __builtin_bfin_compose_2x16(0, 0);
  for (int i = 0; i + 1 < LEN; i += 2) {
    fract2x16 a = __builtin_bfin_compose_2x16(x[i], x[i + 1]);
    fract2x16 b = __builtin_bfin_compose_2x16(x[i + 2], x[i + 3]);
    vacc = __builtin_bfin_add_fr2x16(vacc, __builtin_bfin_multr_fr2x16(a, b));
  }
  printf("vacc %d %d sum %d\n", __builtin_bfin_extract_hi(vacc), __builtin_bfin_extract_lo(vacc),
         __builtin_bfin_sum_fr2x16(vacc));
  return 0;
}
