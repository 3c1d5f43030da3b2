/* libm: sqrt, floor, ceil, fabs, fmod, round, trunc, modf, frexp, ldexp. */
#include <math.h>
#include <stdio.h>

int main(void) {
  volatile double v[] = {0.0, 0.25, 1.0, 2.0, 2.5, -2.5, 3.7, -3.7, 10.0, 1e10, 123.456, 1e-7};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; i++) {
    double x = v[i], ip;
    int e;
    double fr = modf(x, &ip);
    double m = frexp(x, &e);
    printf("%g: sqrt=%.15g floor=%g ceil=%g fabs=%g round=%g trunc=%g\n", x, sqrt(fabs(x)),
           floor(x), ceil(x), fabs(x), round(x), trunc(x));
    printf("   fmod3=%.15g modf=%.15g,%g frexp=%.15g,%d ldexp=%.15g rint=%g\n", fmod(x, 3.0), fr,
           ip, m, e, ldexp(x, 5), rint(x));
  }
  printf("hypot %.15g %.15g\n", hypot(3.0, 4.0), hypot(1e200, 1e200));
  printf("sqrtf %.8g %.8g\n", (double)sqrtf(2.0f), (double)sqrtf(1e-30f));
  printf("floorf %g ceilf %g\n", (double)floorf(-0.5f), (double)ceilf(-0.5f));
  return 0;
}
