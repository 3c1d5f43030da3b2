/* Blackfin 16x16->32 integer multiply builtins selecting halves (ll/lh/hl/hh). */
#include <stdio.h>

typedef short v2hi __attribute__((vector_size(4)));

static volatile short v[] = {0, 1, -1, 2, 0x7fff, -0x8000, 1234, -4321, 0x5555, -0x2aaa};

int main(void) {
  int n = sizeof v / sizeof v[0];
  long long total = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      v2hi a = __builtin_bfin_compose_2x16(v[i], v[j]);
      v2hi b = __builtin_bfin_compose_2x16(v[j], v[(i + 3) % n]);
      int ll = __builtin_bfin_mulhisill(a, b), lh = __builtin_bfin_mulhisilh(a, b);
      int hl = __builtin_bfin_mulhisihl(a, b), hh = __builtin_bfin_mulhisihh(a, b);
      printf("%d %d %d %d\n", ll, lh, hl, hh);
      total += (long long)ll + lh + hl + hh;
    }
  printf("total=%lld\n", total);
  return 0;
}
