/* 32-bit multiply, divide and modulo over signed and unsigned edge values. */
#include <limits.h>
#include <stdio.h>

static volatile int sv[] = {0, 1, -1, 2, -2, 7, -7, 100, -100, 12345, -12345,
                            INT_MAX, INT_MIN, INT_MAX - 1, INT_MIN + 1, 65536, -65536};
static volatile unsigned uv[] = {0u, 1u, 2u, 3u, 10u, 0x7fffffffu, 0x80000000u,
                                 0xffffffffu, 0xfffffffeu, 65535u, 65536u, 0xdeadbeefu};

int main(void) {
  unsigned sum = 0;
  int ns = sizeof sv / sizeof sv[0], nu = sizeof uv / sizeof uv[0];
  for (int i = 0; i < ns; i++)
    for (int j = 0; j < ns; j++) {
      int a = sv[i], b = sv[j];
      unsigned p = (unsigned)a * (unsigned)b;
      if (b == 0 || (a == INT_MIN && b == -1)) {
        printf("s %d*%d=%d\n", a, b, (int)p);
        continue;
      }
      printf("s %d*%d=%d /=%d %%=%d\n", a, b, (int)p, a / b, a % b);
      sum = sum * 31 + (unsigned)(a / b) + (unsigned)(a % b);
    }
  for (int i = 0; i < nu; i++)
    for (int j = 0; j < nu; j++) {
      unsigned a = uv[i], b = uv[j];
      if (b == 0) continue;
      printf("u %u/%u=%u %%=%u *=%u\n", a, b, a / b, a % b, a * b);
      sum = sum * 31 + a / b + a % b;
    }
  printf("sum=%08x\n", sum);
  return 0;
}
