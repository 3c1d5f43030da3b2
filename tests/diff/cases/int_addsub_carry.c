/* Wrapping add/sub, comparisons, min/max/abs and overflow detection via builtins. */
#include <limits.h>
#include <stdio.h>

static volatile int v[] = {0, 1, -1, INT_MAX, INT_MIN, 0x40000000, -0x40000000, 12, -99999};

int main(void) {
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      int a = v[i], b = v[j], r1, r2, r3;
      int o1 = __builtin_add_overflow(a, b, &r1);
      int o2 = __builtin_sub_overflow(a, b, &r2);
      int o3 = __builtin_mul_overflow(a, b, &r3);
      unsigned ua = (unsigned)a, ub = (unsigned)b, ur;
      int c = __builtin_add_overflow(ua, ub, &ur);
      printf("%d %d: %d%d%d%d %d %d %d lt%d ult%d le%d min%d max%d\n", a, b, o1, o2, o3, c, r1,
             r2, r3, a < b, ua < ub, a <= b, a < b ? a : b, a > b ? a : b);
    }
  for (int i = 0; i < n; i++) {
    int a = v[i];
    if (a != INT_MIN) printf("abs %d = %d\n", a, a < 0 ? -a : a);
  }
  return 0;
}
