/* Multiplication by many constants (shift/add sequences at -O2/-Os) and by variables. */
#include <stdio.h>

#define M(k) x * (k)
static volatile int vals[] = {0, 1, -1, 7, -123, 65535, 1000003, -2147483647, 0x7ffffff};

int main(void) {
  unsigned h = 0;
  for (unsigned i = 0; i < sizeof vals / sizeof vals[0]; i++) {
    unsigned x = (unsigned)vals[i];
    unsigned r[] = {M(2), M(3), M(5), M(6), M(7), M(9), M(10), M(15), M(17), M(31), M(33), M(100),
                    M(255), M(257), M(1000), M(1023), M(4097), M(65537), M(0x80000001u), M(-3), M(-31),
                    M(0x12345), M(0xfffffff0u)};
    printf("%d:", vals[i]);
    for (unsigned k = 0; k < sizeof r / sizeof r[0]; k++) {
      printf(" %x", r[k]);
      h = h * 17 + r[k];
    }
    printf("\n");
  }
  for (volatile int k = -5; k <= 5; k++) {
    volatile int y = 123456789;
    printf("%d*%d=%d\n", y, k, y * k);
  }
  printf("h=%08x\n", h);
  return 0;
}
