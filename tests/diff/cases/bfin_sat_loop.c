/* Saturating accumulation loops using fract builtins at scale (these compile to
   parallel-issue DSP code at -O2): energy, peak, clipping counts, norm scaling. */
#include <stdio.h>

typedef short fract16;
typedef int fract32;
typedef short fract2x16 __attribute__((vector_size(4)));

int main(void) {
  static fract16 x[512];
  unsigned s = 42;
  for (int i = 0; i < 512; i++) s = s * 1664525u + 1013904223u, x[i] = (fract16)(s >> 16);
  fract32 energy = 0, sum = 0;
  fract16 peak = 0, m = 0x7fff;
  int clips = 0;
  for (int i = 0; i < 512; i++) {
    energy = __builtin_bfin_add_fr1x32(energy, __builtin_bfin_mult_fr1x32(x[i], x[i]));
    sum = __builtin_bfin_add_fr1x32(sum, x[i] << 8);
    fract16 a = __builtin_bfin_abs_fr1x16(x[i]);
    peak = __builtin_bfin_max_fr1x16(peak, a);
    m = __builtin_bfin_min_fr1x16(m, x[i]);
    fract16 g = __builtin_bfin_shl_fr1x16(x[i], 2);
    clips += g == 0x7fff || g == -0x8000;
  }
  printf("energy=%08x sum=%08x peak=%d min=%d clips=%d norm=%d\n", (unsigned)energy,
         (unsigned)sum, peak, m, clips, __builtin_bfin_norm_fr1x32(sum));
  fract2x16 acc = __builtin_bfin_compose_2x16(0, 0);
  for (int i = 0; i < 512; i += 2) {
    fract2x16 v = __builtin_bfin_compose_2x16(x[i], x[i + 1]);
    acc = __builtin_bfin_add_fr2x16(acc, __builtin_bfin_shl_fr2x16(v, -4));
  }
  printf("vec acc %d %d\n", __builtin_bfin_extract_hi(acc), __builtin_bfin_extract_lo(acc));
  fract32 r = 0;
  for (int i = 0; i < 64; i++) r = __builtin_bfin_mult_fr1x32x32(__builtin_bfin_add_fr1x32(r, 0x10000000), 0x7ff00000);
  printf("iter mult %08x\n", (unsigned)r);
  return 0;
}
