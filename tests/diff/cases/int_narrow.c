/* Sign/zero extension and truncation across char/short/int/long long. */
#include <stdint.h>
#include <stdio.h>

static volatile int32_t vals[] = {0, 127, 128, 255, 256, -1, -128, -129, 32767, 32768,
                                  65535, 65536, -32768, -32769, 0x12345678, (int32_t)0x87654321};

int main(void) {
  for (unsigned i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    int32_t x = vals[i];
    int8_t sc = (int8_t)x;
    uint8_t uc = (uint8_t)x;
    int16_t ss = (int16_t)x;
    uint16_t us = (uint16_t)x;
    int64_t sl = x;
    uint64_t ul = (uint32_t)x;
    printf("%d: %d %u %d %u %lld %llu %d\n", x, sc, uc, ss, us, (long long)sl,
           (unsigned long long)ul, (int)(signed char)(x >> 4));
  }
  /* char arithmetic promotions */
  volatile unsigned char a = 200, b = 100;
  volatile signed char c = -100, d = 100;
  printf("%d %d %d %d\n", a + b, (unsigned char)(a + b), c - d, (signed char)(c - d));
  return 0;
}
