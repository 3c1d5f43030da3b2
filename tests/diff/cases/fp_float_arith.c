/* Single-precision soft-float arithmetic; results printed as bit patterns. */
#include <stdio.h>
#include <string.h>

static unsigned bits(float f) {
  unsigned u;
  memcpy(&u, &f, 4);
  return u;
}

static volatile float v[] = {0.0f, -0.0f, 1.0f, -1.5f, 3.14159265f, 1e-20f, 1e20f, 3.4e38f,
                             1.17549435e-38f, 1e-45f, 0.1f, 123456.789f, -2.5e-3f};

int main(void) {
  int n = sizeof v / sizeof v[0];
  unsigned h = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      float a = v[i], b = v[j];
      float s = a + b, d = a - b, m = a * b, q = a / b;
      printf("%08x %08x: %08x %08x %08x %08x %d%d%d\n", bits(a), bits(b), bits(s), bits(d),
             bits(m), bits(q), a < b, a == b, a >= b);
      h = h * 33 ^ bits(s) ^ bits(d) ^ bits(m) ^ bits(q);
    }
  printf("h=%08x\n", h);
  return 0;
}
