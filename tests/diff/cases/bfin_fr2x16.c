/* Blackfin fract2x16 vector builtins: compose/extract, min/max, add/sub (sat),
   add-sub cross ops, mult/multr, negate/abs, sum/diff, vector shifts. */
#include <stdio.h>

typedef short fract2x16 __attribute__((vector_size(4)));

static volatile short v[] = {0, 1, -1, 0x4000, -0x4000, 0x7fff, -0x8000, 0x2345, -0x1357};
static volatile int sh[] = {-15, -4, -1, 0, 1, 3, 15};

#define HI(x) __builtin_bfin_extract_hi(x)
#define LO(x) __builtin_bfin_extract_lo(x)

static void show(const char *tag, fract2x16 x) { printf(" %s=%d,%d", tag, HI(x), LO(x)); }

int main(void) {
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j += 2) {
      fract2x16 a = __builtin_bfin_compose_2x16(v[i], v[j]);
      fract2x16 b = __builtin_bfin_compose_2x16(v[(i + j + 1) % n], v[(i * 3 + j) % n]);
      printf("a=%d,%d b=%d,%d", HI(a), LO(a), HI(b), LO(b));
      show("min", __builtin_bfin_min_fr2x16(a, b));
      show("max", __builtin_bfin_max_fr2x16(a, b));
      show("add", __builtin_bfin_add_fr2x16(a, b));
      show("sub", __builtin_bfin_sub_fr2x16(a, b));
      show("as", __builtin_bfin_dspaddsubsat(a, b));
      show("sa", __builtin_bfin_dspsubaddsat(a, b));
      show("mul", __builtin_bfin_mult_fr2x16(a, b));
      show("mulr", __builtin_bfin_multr_fr2x16(a, b));
      show("neg", __builtin_bfin_negate_fr2x16(a));
      show("abs", __builtin_bfin_abs_fr2x16(a));
      printf(" sum=%d dhl=%d dlh=%d\n", __builtin_bfin_sum_fr2x16(a),
             __builtin_bfin_diff_hl_fr2x16(a), __builtin_bfin_diff_lh_fr2x16(a));
    }
  for (int i = 0; i < n; i++)
    for (unsigned k = 0; k < sizeof sh / sizeof sh[0]; k++) {
      fract2x16 a = __builtin_bfin_compose_2x16(v[i], v[(i + 4) % n]);
      printf("shift %d,%d by %d:", HI(a), LO(a), sh[k]);
      show("shl", __builtin_bfin_shl_fr2x16(a, sh[k]));
      show("lshl", __builtin_bfin_lshl_fr2x16(a, sh[k]));
      printf("\n");
    }
  return 0;
}
