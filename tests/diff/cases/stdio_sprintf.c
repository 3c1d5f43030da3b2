/* sprintf/snprintf integer formatting: widths, flags, lengths, truncation. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  char buf[256];
  volatile int v[] = {0, 1, -1, 42, -42, 2147483647, -2147483647 - 1, 0xbeef};
  for (unsigned i = 0; i < sizeof v / sizeof v[0]; i++) {
    int x = v[i];
    int n = sprintf(buf, "[%d|%5d|%-5d|%05d|%+d|% d|%x|%X|%#x|%o|%#o|%u|%c]", x, x, x, x, x, x,
                    x, x, x, x, x, (unsigned)x, 'A' + (x & 15));
    printf("%2d %s\n", n, buf);
  }
  printf("[%hd|%hhd|%hu|%hhx]\n", (short)70000, (signed char)300, (unsigned short)-1,
         (unsigned char)0x1ff);
  printf("[%lld|%llx|%20llu]\n", -1234567890123456789LL, 0xfedcba9876543210ULL,
         18446744073709551615ULL);
  printf("[%s|%10s|%-10s|%.3s|%*d|%-*d|%.*d]\n", "str", "right", "left", "truncate", 6, 7, 4, 8,
         5, 3);
  printf("[%p]\n", (void *)0x1234);
  for (int sz = 0; sz < 12; sz += 3) {
    memset(buf, '#', 20);
    int n = snprintf(buf, sz, "%s-%d", "snprintf", 12345);
    printf("snprintf %d -> %d [%s] %c\n", sz, n, sz ? buf : "", buf[sz + 1]);
  }
  printf("%%literal|\n");
  return 0;
}
