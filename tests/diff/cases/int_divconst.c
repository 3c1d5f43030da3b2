/* Division/modulo by constants (strength-reduced at -O2) vs by variables. */
#include <stdio.h>

static volatile int seeds[] = {0, 1, -1, 9, -9, 1000, -1000, 2147483647, -2147483647, 65537};
static volatile int divs[] = {3, 5, 7, 10, 16, 100, 641, 1000};

int main(void) {
  unsigned chk = 0;
  for (unsigned i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
    int x = seeds[i];
    unsigned u = (unsigned)x;
    int r[] = {x / 3, x % 3, x / 5, x % 5, x / 7, x % 7, x / 10, x % 10, x / 16, x % 16,
               x / 100, x % 100, x / 641, x % 641, x / 1000, x % 1000};
    unsigned q[] = {u / 3, u % 3, u / 10, u % 10, u / 16, u / 1000};
    for (unsigned k = 0; k < 8; k++) {
      int d = divs[k];
      if (r[2 * k] != x / d || r[2 * k + 1] != x % d) printf("mismatch %d/%d\n", x, d);
    }
    printf("%d:", x);
    for (unsigned k = 0; k < 16; k++) printf(" %d", r[k]);
    for (unsigned k = 0; k < 6; k++) printf(" %u", q[k]);
    printf("\n");
    for (unsigned k = 0; k < 16; k++) chk = chk * 17 + (unsigned)r[k];
  }
  printf("chk=%u\n", chk);
  return 0;
}
