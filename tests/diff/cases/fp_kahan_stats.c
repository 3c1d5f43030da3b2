/* Floating-point accumulation: naive vs Kahan sums, mean/variance (Welford), float vs
   double drift, polynomial evaluation by Horner. */
#include <math.h>
#include <stdio.h>

int main(void) {
  float naive = 0, kahan = 0, comp = 0;
  for (int i = 1; i <= 10000; i++) {
    float x = 1.0f / (float)i;
    naive += x;
    float y = x - comp, t = kahan + y;
    comp = (t - kahan) - y;
    kahan = t;
  }
  printf("naive=%.9g kahan=%.9g\n", (double)naive, (double)kahan);
  double mean = 0, m2 = 0;
  for (int i = 1; i <= 500; i++) {
    double x = sin(i * 0.1) * 10 + i * 0.01;
    double d = x - mean;
    mean += d / i;
    m2 += d * (x - mean);
  }
  printf("mean=%.15g var=%.15g sd=%.15g\n", mean, m2 / 499, sqrt(m2 / 499));
  const double c[] = {1, -0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-05};
  for (double x = 0; x <= 1.6; x += 0.4) {
    double x2 = x * x, p = c[4];
    for (int k = 3; k >= 0; k--) p = p * x2 + c[k];
    printf("cos~(%.1f)=%.15f err=%.3e\n", x, p, p - cos(x));
  }
  return 0;
}
