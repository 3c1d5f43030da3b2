/* Logical/arithmetic shifts of 8/16/32/64-bit values by every legal amount. */
#include <stdint.h>
#include <stdio.h>

static volatile int32_t s32 = -0x12345679;
static volatile uint32_t u32 = 0x89abcdefu;
static volatile int64_t s64 = -0x123456789abcdefLL;
static volatile uint64_t u64 = 0xf0e1d2c3b4a59687ULL;
static volatile int16_t s16 = -12345;
static volatile uint8_t u8 = 0xa5;

int main(void) {
  uint32_t acc = 0;
  for (volatile int n = 0; n < 32; n++) {
    int32_t a = s32 >> n;
    uint32_t b = u32 >> n, c = u32 << n;
    printf("%2d %08x %08x %08x\n", n, (unsigned)a, b, c);
    acc ^= a + b + c;
  }
  for (volatile int n = 0; n < 64; n++) {
    int64_t a = s64 >> n;
    uint64_t b = u64 >> n, c = u64 << n;
    printf("%2d %016llx %016llx %016llx\n", n, (unsigned long long)a, (unsigned long long)b,
           (unsigned long long)c);
    acc ^= (uint32_t)(a ^ (a >> 32)) + (uint32_t)b + (uint32_t)(c >> 32);
  }
  for (volatile int n = 0; n < 16; n++) {
    int16_t a = (int16_t)(s16 >> n);
    uint8_t b = (uint8_t)(u8 << (n & 7));
    printf("%2d %d %u\n", n, a, b);
  }
  printf("acc=%08x\n", acc);
  return 0;
}
