/* Blackfin fract32 builtins: add/sub/negate/abs/min/max saturating, norm, round,
   16x16->32 fractional multiply, 32x32 fractional multiply (sat and NS), shifts. */
#include <stdio.h>

typedef int fract32;
typedef short fract16;

static volatile fract32 v[] = {0, 1, -1, 0x40000000, -0x40000000, 0x7fffffff, (int)0x80000000,
                               0x12345678, -0x23456789, 0x00008000, 0x7fff8000, 0x0000ffff};
static volatile fract16 hv[] = {0, 1, -1, 0x4000, 0x7fff, -0x8000, 0x1234, -0x789a};
static volatile int sh[] = {-31, -16, -5, -1, 0, 1, 4, 16, 30, 31};

int main(void) {
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++) {
    fract32 a = v[i];
    printf("%08x neg=%08x abs=%08x norm=%d round=%d\n", (unsigned)a,
           (unsigned)__builtin_bfin_negate_fr1x32(a), (unsigned)__builtin_bfin_abs_fr1x32(a),
           __builtin_bfin_norm_fr1x32(a), __builtin_bfin_round_fr1x32(a));
    for (int j = 0; j < n; j++) {
      fract32 b = v[j];
      printf("  %08x %08x %08x %08x | %08x %08x\n", (unsigned)__builtin_bfin_add_fr1x32(a, b),
             (unsigned)__builtin_bfin_sub_fr1x32(a, b), (unsigned)__builtin_bfin_min_fr1x32(a, b),
             (unsigned)__builtin_bfin_max_fr1x32(a, b),
             (unsigned)__builtin_bfin_mult_fr1x32x32(a, b),
             (unsigned)__builtin_bfin_mult_fr1x32x32NS(a, b));
    }
    for (unsigned k = 0; k < sizeof sh / sizeof sh[0]; k++)
      printf("  shl %3d: %08x\n", sh[k], (unsigned)__builtin_bfin_shl_fr1x32(a, sh[k]));
  }
  int m = sizeof hv / sizeof hv[0];
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      printf("mult_fr1x32 %d %d = %08x\n", hv[i], hv[j],
             (unsigned)__builtin_bfin_mult_fr1x32(hv[i], hv[j]));
  return 0;
}
