/* Blackfin complex fract16 builtins: add/sub/mul/mac/msu (and _s40 forms), csqu.
   GCC 12 ICEs on the mac/msu builtins at -O0 (operand left in memory), so those
   are only exercised when optimising. */
#include <stdio.h>

typedef short c16 __attribute__((vector_size(4)));

#define HI(x) __builtin_bfin_extract_hi(x)
#define LO(x) __builtin_bfin_extract_lo(x)

static volatile short v[] = {0, 1, -1, 0x4000, -0x4000, 0x7fff, -0x8000, 0x1000, -0x2000, 0x3333};

int main(void) {
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j += 3) {
      c16 a = __builtin_bfin_compose_2x16(v[i], v[j]);
      c16 b = __builtin_bfin_compose_2x16(v[(i + 2) % n], v[(j + 5) % n]);
      c16 c = __builtin_bfin_compose_2x16(v[(i + j) % n], v[(i * 7) % n]);
#ifdef __OPTIMIZE__
#define MAC(f, c, a, b) f(c, a, b)
#else
#define MAC(f, c, a, b) c
#endif
      c16 r[9] = {__builtin_bfin_cmplx_add(a, b),
                  __builtin_bfin_cmplx_sub(a, b),
                  __builtin_bfin_cmplx_mul(a, b),
                  MAC(__builtin_bfin_cmplx_mac, c, a, b),
                  MAC(__builtin_bfin_cmplx_msu, c, a, b),
                  __builtin_bfin_cmplx_mul_s40(a, b),
                  MAC(__builtin_bfin_cmplx_mac_s40, c, a, b),
                  MAC(__builtin_bfin_cmplx_msu_s40, c, a, b),
                  __builtin_bfin_csqu_fr16(a)};
      printf("(%d,%d)(%d,%d)(%d,%d):", HI(a), LO(a), HI(b), LO(b), HI(c), LO(c));
      for (int k = 0; k < 9; k++) printf(" %d,%d", HI(r[k]), LO(r[k]));
      printf("\n");
    }
  return 0;
}
