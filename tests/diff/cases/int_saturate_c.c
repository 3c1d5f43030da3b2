/* Portable saturating/clamping arithmetic idioms the compiler may map to DSP
   instructions: clamp to 8/16 bits, saturating add via overflow checks, abs/min/max. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>

static inline int32_t sadd32(int32_t a, int32_t b) { int32_t r; return __builtin_add_overflow(a, b, &r) ? (a < 0 ? INT32_MIN : INT32_MAX) : r; }
static inline int32_t ssub32(int32_t a, int32_t b) { int32_t r; return __builtin_sub_overflow(a, b, &r) ? (a < 0 ? INT32_MIN : INT32_MAX) : r; }
static inline uint8_t clamp8(int x) { return (uint8_t)(x < 0 ? 0 : x > 255 ? 255 : x); }
static inline int16_t clamp16(int x) { return (int16_t)(x < -32768 ? -32768 : x > 32767 ? 32767 : x); }

int main(void) {
  volatile int32_t v[] = {0, 1, -1, 1000, -1000, INT32_MAX, INT32_MIN, 0x40000000, -0x40000001, 300, -300, 70000};
  int n = sizeof v / sizeof v[0];
  unsigned h = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      int32_t a = v[i], b = v[j];
      int32_t r1 = sadd32(a, b), r2 = ssub32(a, b);
      h = h * 31 + (uint32_t)r1 + (uint32_t)r2 * 7;
      printf("%d %d %d %d\n", r1, r2, clamp8(a >> 2), clamp16(a / 3 + b / 5));
    }
  int mn = INT_MAX, mx = INT_MIN;
  for (int i = 0; i < n; i++) { mn = v[i] < mn ? v[i] : mn; mx = v[i] > mx ? v[i] : mx; }
  printf("min=%d max=%d h=%08x\n", mn, mx, h);
  return 0;
}
