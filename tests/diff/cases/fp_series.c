/* Numeric series in double: pi via Leibniz/Machin, e, harmonic numbers, Newton sqrt. */
#include <stdio.h>

static double newton_sqrt(double a) {
  double x = a > 1 ? a : 1;
  for (int i = 0; i < 60; i++) x = 0.5 * (x + a / x);
  return x;
}

static double arctan_inv(int n) {
  double x = 1.0 / n, x2 = x * x, term = x, sum = 0;
  for (int k = 0; k < 40; k++) {
    sum += (k & 1 ? -term : term) / (2 * k + 1);
    term *= x2;
  }
  return sum;
}

int main(void) {
  double pi = 0;
  for (int k = 0; k < 2000; k++) pi += (k & 1 ? -4.0 : 4.0) / (2 * k + 1);
  printf("leibniz %.15f\n", pi);
  printf("machin  %.15f\n", 4 * (4 * arctan_inv(5) - arctan_inv(239)));
  double e = 1, t = 1;
  for (int k = 1; k < 25; k++) e += (t /= k);
  printf("e %.16f\n", e);
  double h = 0;
  for (int k = 1; k <= 1000; k++) h += 1.0 / k;
  printf("H1000 %.15f\n", h);
  for (int a = 1; a < 10; a++) printf("sqrt(%d)=%.17g\n", a, newton_sqrt(a));
  float fs = 0;
  for (int k = 1; k <= 1000; k++) fs += 1.0f / ((float)k * k);
  printf("zeta2f %.8f\n", (double)fs);
  return 0;
}
