/* Float comparisons, fmin/fmax, copysign, signbit, classification, nextafter. */
#include <float.h>
#include <math.h>
#include <stdio.h>

int main(void) {
  volatile float z = 0.0f;
  float vals[] = {0.0f, -0.0f, 1.0f, -1.0f, FLT_MIN, FLT_MAX, FLT_EPSILON, 1.0f / z, -1.0f / z,
                  z / z, 1e-40f};
  const int n = sizeof vals / sizeof vals[0];
  for (int i = 0; i < n; i++) {
    float a = vals[i];
    printf("%d: cls=%d sb=%d fin=%d inf=%d nan=%d norm=%d\n", i, fpclassify(a), !!signbit(a),
           !!isfinite(a), !!isinf(a), !!isnan(a), !!isnormal(a));
    for (int j = 0; j < n; j++) {
      float b = vals[j];
      printf("%d%d%d%d%d%d", a < b, a <= b, a == b, a != b, a > b, a >= b);
    }
    printf("\n");
  }
  printf("%g %g %g %g\n", (double)fminf(1.0f, 2.0f), (double)fmaxf(-1.0f, -2.0f),
         (double)copysignf(3.0f, -0.0f), (double)nextafterf(1.0f, 2.0f));
  printf("%.17g %.17g\n", nextafter(1.0, 0.0), nextafter(0.0, 1.0));
  return 0;
}
