/* Single-precision libm (sinf, expf, logf, powf, atan2f) and float printf. */
#include <math.h>
#include <stdio.h>

int main(void) {
  float acc = 0.0f;
  for (int i = 0; i < 40; i++) {
    float x = (float)i * 0.25f - 3.0f;
    float s = sinf(x), c = cosf(x), e = expf(x), l = logf(fabsf(x) + 0.5f);
    float p = powf(fabsf(x) + 1.0f, 0.75f), a = atan2f(x, 2.0f);
    acc += s * c + e * 0.001f + l + p + a;
    printf("%6.2f %.7e %.7e %.7e %.7e %.7e %.7e\n", (double)x, (double)s, (double)c, (double)e,
           (double)l, (double)p, (double)a);
  }
  printf("acc=%.7e\n", (double)acc);
  return 0;
}
