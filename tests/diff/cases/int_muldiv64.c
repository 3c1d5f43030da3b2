/* 64-bit multiply/divide/modulo (libgcc __divdi3 and friends). */
#include <stdint.h>
#include <stdio.h>

static volatile int64_t sv[] = {0, 1, -1, 3, -3, 1000000007LL, -1000000007LL,
                                INT64_MAX, INT64_MIN, INT64_MIN + 1, 0x100000000LL,
                                -0x100000000LL, 0x123456789abcdefLL, 4294967295LL};
static volatile uint64_t uv[] = {0, 1, 2, 0xffffffffULL, 0x100000000ULL,
                                 0xffffffffffffffffULL, 0x8000000000000000ULL,
                                 0xfedcba9876543210ULL, 10, 1000000000000ULL};

int main(void) {
  uint64_t h = 1469598103934665603ULL;
  int ns = sizeof sv / sizeof sv[0], nu = sizeof uv / sizeof uv[0];
  for (int i = 0; i < ns; i++)
    for (int j = 0; j < ns; j++) {
      int64_t a = sv[i], b = sv[j];
      uint64_t p = (uint64_t)a * (uint64_t)b;
      if (b == 0 || (a == INT64_MIN && b == -1)) {
        printf("s %lld*%lld=%lld\n", (long long)a, (long long)b, (long long)p);
        continue;
      }
      long long q = a / b, r = a % b;
      printf("s %lld/%lld=%lld r%lld\n", (long long)a, (long long)b, q, r);
      h = (h ^ (uint64_t)q ^ ((uint64_t)r << 7)) * 1099511628211ULL;
    }
  for (int i = 0; i < nu; i++)
    for (int j = 0; j < nu; j++) {
      uint64_t a = uv[i], b = uv[j];
      if (b == 0) continue;
      printf("u %llx/%llx=%llx r%llx *%llx\n", (unsigned long long)a, (unsigned long long)b,
             (unsigned long long)(a / b), (unsigned long long)(a % b),
             (unsigned long long)(a * b));
      h = (h ^ (a / b) ^ (a % b)) * 1099511628211ULL;
    }
  printf("hash=%016llx\n", (unsigned long long)h);
  return 0;
}
