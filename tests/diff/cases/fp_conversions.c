/* int<->float<->double conversions, truncation toward zero, rounding. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>

int main(void) {
  volatile double d[] = {0.0, 0.5, -0.5, 1.999999, -1.999999, 2147483647.0, -2147483648.0,
                         4294967295.0, 1e10, -1e10, 123456789.987, 9007199254740993.0,
                         1.5e18, -9.2e18};
  for (unsigned i = 0; i < sizeof d / sizeof d[0]; i++) {
    double x = d[i];
    long long ll = (x > -9.3e18 && x < 9.3e18) ? (long long)x : 0;
    int in = (x > -2147483649.0 && x < 2147483648.0) ? (int)x : 0;
    unsigned un = (x >= 0 && x < 4294967296.0) ? (unsigned)x : 0;
    float f = (float)x;
    printf("%.17g -> %d %u %lld %.9g %.17g\n", x, in, un, ll, f, (double)f);
  }
  volatile int iv[] = {0, 1, -1, 16777217, -16777217, INT_MAX, INT_MIN, 123456789};
  for (unsigned i = 0; i < sizeof iv / sizeof iv[0]; i++) {
    int x = iv[i];
    printf("%d -> %.9g %.17g %.9g\n", x, (float)x, (double)x, (float)(unsigned)x);
  }
  volatile long long lv[] = {0, 1LL << 53, (1LL << 53) + 1, -(1LL << 62) - 1, LLONG_MAX, LLONG_MIN};
  for (unsigned i = 0; i < sizeof lv / sizeof lv[0]; i++) {
    long long x = lv[i];
    printf("%lld -> %.17g %.9g %.17g\n", x, (double)x, (float)x, (double)(unsigned long long)x);
  }
  return 0;
}
