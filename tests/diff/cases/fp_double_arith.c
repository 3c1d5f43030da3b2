/* Double-precision soft-float arithmetic incl. denormals, inf, nan. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint64_t bits(double d) {
  uint64_t u;
  memcpy(&u, &d, 8);
  return u;
}

int main(void) {
  volatile double v[] = {0.0, -0.0, 1.0, -2.0, 0.1, 1.0 / 3.0, 1e300, -1e-300, 4.9e-324,
                         2.2250738585072014e-308, 1.7976931348623157e308, 6.02214076e23,
                         INFINITY, -INFINITY};
  int n = sizeof v / sizeof v[0];
  uint64_t h = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double a = v[i], b = v[j];
      double s = a + b, d = a - b, m = a * b, q = a / b;
      printf("%016llx %016llx %016llx %016llx %d%d%d%d\n", (unsigned long long)bits(s),
             (unsigned long long)bits(d), (unsigned long long)bits(m),
             (unsigned long long)(isnan(q) ? 0x7ff8000000000000ULL : bits(q)), a < b, a == b,
             a > b, isunordered(a, q));
      h = (h ^ bits(s) ^ bits(m)) * 0x100000001b3ULL;
    }
  volatile double z = 0.0;
  double nan1 = z / z;
  printf("nan: %d %d %d %d\n", isnan(nan1), nan1 == nan1, nan1 < 1.0, nan1 != nan1);
  printf("h=%016llx\n", (unsigned long long)h);
  return 0;
}
