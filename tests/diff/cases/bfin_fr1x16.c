/* Blackfin fract16 builtins: saturating add/sub, mult (truncating and rounding),
   negate/abs, min/max, norm, arithmetic and logical shifts. */
#include <stdio.h>

typedef short fract16;

static volatile fract16 v[] = {0, 1, -1, 0x4000, -0x4000, 0x7fff, -0x8000, 0x1234, -0x5678,
                               0x0100, 0x7ffe, -0x7fff};
static volatile int sh[] = {-15, -8, -3, -1, 0, 1, 2, 5, 12, 15};

int main(void) {
  int n = sizeof v / sizeof v[0];
  unsigned h = 0;
  for (int i = 0; i < n; i++) {
    fract16 a = v[i];
    printf("%6d neg=%6d abs=%6d norm=%2d\n", a, __builtin_bfin_negate_fr1x16(a),
           __builtin_bfin_abs_fr1x16(a), __builtin_bfin_norm_fr1x16(a));
    for (int j = 0; j < n; j++) {
      fract16 b = v[j];
      fract16 r[6] = {__builtin_bfin_add_fr1x16(a, b), __builtin_bfin_sub_fr1x16(a, b),
                      __builtin_bfin_mult_fr1x16(a, b), __builtin_bfin_multr_fr1x16(a, b),
                      __builtin_bfin_min_fr1x16(a, b), __builtin_bfin_max_fr1x16(a, b)};
      printf("  %6d %6d: %6d %6d %6d %6d %6d %6d\n", a, b, r[0], r[1], r[2], r[3], r[4], r[5]);
      for (int k = 0; k < 6; k++) h = h * 31 + (unsigned short)r[k];
    }
    for (unsigned k = 0; k < sizeof sh / sizeof sh[0]; k++) {
      int s = sh[k];
      printf("  shl %d by %3d: %6d lshl %6d\n", a, s, __builtin_bfin_shl_fr1x16(a, s),
             __builtin_bfin_lshl_fr1x16(a, s));
    }
  }
  printf("h=%08x\n", h);
  return 0;
}
