/* 64-bit comparisons (signed/unsigned, all relations), variable shifts, negation, abs,
   min/max, and conversions to/from 32-bit halves. */
#include <stdint.h>
#include <stdio.h>

int main(void) {
  volatile int64_t v[] = {0, 1, -1, 0x7fffffffLL, 0x80000000LL, -0x80000000LL, 0x100000000LL,
                          INT64_MAX, INT64_MIN, 0x00000001ffffffffLL, -0x00000001ffffffffLL};
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++) {
    int64_t a = v[i];
    for (int j = 0; j < n; j++) {
      int64_t b = v[j];
      uint64_t ua = (uint64_t)a, ub = (uint64_t)b;
      printf("%d%d%d%d%d%d%d%d ", a < b, a <= b, a == b, a > b, ua < ub, ua <= ub, ua > ub, ua >= ub);
    }
    printf("\n");
    printf("  neg=%llx abs=%llx hi=%08x lo=%08x\n", (unsigned long long)(0 - (uint64_t)a),
           (unsigned long long)(a < 0 ? 0 - (uint64_t)a : (uint64_t)a), (uint32_t)((uint64_t)a >> 32), (uint32_t)a);
  }
  volatile uint64_t x = 0x8123456789abcdefULL;
  volatile int64_t y = (int64_t)0x8123456789abcdefULL;
  for (volatile unsigned s = 0; s < 64; s += 7)
    printf("s=%u shl=%016llx shr=%016llx sar=%016llx\n", s, (unsigned long long)(x << s),
           (unsigned long long)(x >> s), (unsigned long long)(y >> s));
  return 0;
}
