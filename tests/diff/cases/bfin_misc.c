/* Blackfin csync/ssync, ones (popcount), loadbytes (misaligned word load). */
#include <stdio.h>

static volatile int words[] = {0, 1, -1, 0x12345678, (int)0x80000000, 0x0f0f0f0f, 0x7fffffff};
static unsigned char bytes[16] __attribute__((aligned(4))) = {1, 2, 3, 4, 5, 6, 7, 8,
                                                               9, 10, 11, 12, 13, 14, 15, 16};

int main(void) {
  for (unsigned i = 0; i < sizeof words / sizeof words[0]; i++) {
    __builtin_bfin_csync();
    printf("ones(%08x)=%d\n", (unsigned)words[i], __builtin_bfin_ones(words[i]));
    __builtin_bfin_ssync();
  }
  for (int off = 0; off < 12; off++) {
    int w = __builtin_bfin_loadbytes((int *)(bytes + off));
    printf("loadbytes +%d = %08x\n", off, (unsigned)w);
  }
  volatile int x = 0;
  for (int i = 0; i < 100; i++) {
    x += i;
    if (i % 10 == 0) __builtin_bfin_csync();
  }
  printf("x=%d\n", x);
  return 0;
}
