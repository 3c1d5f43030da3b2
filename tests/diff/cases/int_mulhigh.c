/* High-half multiplies via 64-bit products, 16x16 multiplies of all sign combinations,
   unsigned short promotion, multiply-accumulate chains. */
#include <stdint.h>
#include <stdio.h>

static uint32_t umulhi(uint32_t a, uint32_t b) { return (uint32_t)(((uint64_t)a * b) >> 32); }
static int32_t smulhi(int32_t a, int32_t b) { return (int32_t)(((int64_t)a * b) >> 32); }

int main(void) {
  volatile uint32_t u[] = {0, 1, 0xffffffffu, 0x80000000u, 0x12345678u, 0xdeadbeefu, 65536u, 0x7fffffffu};
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++)
      printf("%08x %08x uh=%08x sh=%08x lo=%08x\n", u[i], u[j], umulhi(u[i], u[j]),
             (uint32_t)smulhi((int32_t)u[i], (int32_t)u[j]), u[i] * u[j]);
  volatile int16_t s[] = {0, 1, -1, 32767, -32768, 1234, -5678};
  volatile uint16_t us[] = {0, 1, 65535, 32768, 40000};
  for (int i = 0; i < 7; i++)
    for (int j = 0; j < 5; j++) {
      int32_t ss = (int32_t)s[i] * s[(i + j) % 7];
      int32_t su = (int32_t)s[i] * us[j];
      uint32_t uu = (uint32_t)us[j] * us[(j + i) % 5];
      int promo = us[j] * (us[j] >> 1);
      printf("%d %d %u %d\n", ss, su, uu, promo);
    }
  int64_t acc = 0;
  for (int i = 0; i < 100; i++) acc += (int64_t)(i * 12345 - 600000) * (i - 50);
  printf("mac=%lld\n", (long long)acc);
  return 0;
}
