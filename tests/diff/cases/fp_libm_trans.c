/* libm transcendental: sin cos tan atan2 exp log log10 pow sinh tanh asin acos. */
#include <math.h>
#include <stdio.h>

int main(void) {
  volatile double v[] = {0.0, 0.1, 0.5, 1.0, 1.5707963267948966, 2.0, 3.141592653589793, 10.0,
                         -0.7, 100.0};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; i++) {
    double x = v[i];
    printf("x=%g sin=%.15g cos=%.15g tan=%.15g\n", x, sin(x), cos(x), tan(x));
    printf("   exp=%.15g log=%.15g log10=%.15g pow=%.15g\n", exp(x), log(fabs(x) + 1.0),
           log10(fabs(x) + 1.0), pow(fabs(x), 1.5));
    printf("   sinh=%.15g tanh=%.15g atan=%.15g atan2=%.15g\n", sinh(x / 10), tanh(x), atan(x),
           atan2(x, 1.0 - x));
    if (fabs(x) <= 1.0) printf("   asin=%.15g acos=%.15g\n", asin(x), acos(x));
  }
  printf("pow %.17g %.17g %.17g\n", pow(2.0, 0.5), pow(10.0, -3.0), pow(-2.0, 3.0));
  printf("cbrt %.17g expm1 %.17g log1p %.17g\n", cbrt(27.0), expm1(1e-10), log1p(1e-10));
  return 0;
}
