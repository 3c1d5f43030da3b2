/* printf %f %e %g %a with widths, precisions and flags (newlib's dtoa). */
#include <math.h>
#include <stdio.h>

int main(void) {
  volatile double v[] = {0.0, -0.0, 1.0, -1.0, 0.1, 2.5, 3.5, 1e-5, 123456.789, 1e15, 1e16,
                         1.0 / 3.0, 6.02214076e23, 1.602e-19, 5e-324, 1.7976931348623157e308};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; i++) {
    double x = v[i];
    printf("[%f] [%.2f] [%10.3f] [%-12.1f|] [%+.0f]\n", x, x, x, x, x);
    printf("[%e] [%.3e] [%15.8E] [%g] [%.10g] [%#g] [%G]\n", x, x, x, x, x, x, x);
  }
  volatile double z = 0.0;
  printf("[%f] [%f] [%e] [%g]\n", 1.0 / z, -1.0 / z, 1.0 / z, z / z == z / z ? 0.0 : 1.0);
  printf("[%5.1f%%] [%08.3f] [% f]\n", 99.44, -3.14159, 2.0);
  printf("[%.30f]\n", 0.1);
  printf("[%.0e] [%.0f] [%.0f] [%.0f]\n", 15.0, 0.5, 1.5, 2.5);
  return 0;
}
