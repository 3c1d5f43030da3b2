/* Q31 multiply with 64-bit intermediates, saturation, and Q31 accumulate. */
#include <stdint.h>
#include <stdio.h>

static int32_t sat32(int64_t x) { return x > INT32_MAX ? INT32_MAX : x < INT32_MIN ? INT32_MIN : (int32_t)x; }
static int32_t q31mul(int32_t a, int32_t b) { return sat32(((int64_t)a * b) >> 31); }
static int32_t q31add(int32_t a, int32_t b) { return sat32((int64_t)a + b); }

int main(void) {
  volatile int32_t v[] = {0, 1, -1, 0x40000000, -0x40000000, INT32_MAX, INT32_MIN, 0x12345678,
                          -0x76543210, 0x00010000};
  int n = sizeof v / sizeof v[0];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      printf("%08x*%08x=%08x +%08x\n", (unsigned)v[i], (unsigned)v[j],
             (unsigned)q31mul(v[i], v[j]), (unsigned)q31add(v[i], v[j]));
  uint64_t acc = 0;
  for (int i = 0; i < 64; i++) {
    int32_t x = (int32_t)((uint32_t)i * 0x9e3779b9u);
    acc += (uint64_t)((int64_t)x * (x >> 3));
  }
  printf("acc=%016llx\n", (unsigned long long)acc);
  return 0;
}
