/* Mixed float/double/int expressions, float comparisons in loops, float to short/char,
   fabs/negation of signed zero, float division by powers of two, fma-like chains. */
#include <math.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  float f = 0.0f;
  double d = 0.0;
  int steps = 0;
  while (f < 1.0f) f += 0.1f, steps++;
  while (d < 1.0) d += 0.1, steps++;
  printf("steps=%d f=%.9g d=%.17g\n", steps, (double)f, d);
  volatile float vals[] = {-3.7f, -0.5f, 0.49999997f, 1e5f, 40000.0f, -40000.0f, 255.9f};
  for (int i = 0; i < 7; i++) {
    float x = vals[i];
    short sh = (x > -32769.0f && x < 32768.0f) ? (short)x : 0;
    signed char c = (x > -129.0f && x < 128.0f) ? (signed char)x : 0;
    printf("%g -> %d %d %ld %g %g\n", (double)x, sh, c, lrintf(x), (double)(x / 8.0f), (double)(x * 0.125f));
  }
  float nz = -0.0f, pz = 0.0f;
  unsigned u1, u2, u3;
  float n1 = -nz, a1 = fabsf(nz), s1 = nz + pz;
  memcpy(&u1, &n1, 4); memcpy(&u2, &a1, 4); memcpy(&u3, &s1, 4);
  printf("zeros %08x %08x %08x\n", u1, u2, u3);
  double acc = 1.0;
  for (int i = 1; i <= 20; i++) acc = acc * 1.0001 + 1e-9 * i;
  printf("chain %.17g\n", acc);
  int iv = 7;
  float fv = 2.5f;
  double dv = 1.25;
  printf("mixed %.17g %.9g %d\n", iv / 2 + fv * dv - iv / fv, (double)(iv * fv), (int)(dv * iv));
  return 0;
}
