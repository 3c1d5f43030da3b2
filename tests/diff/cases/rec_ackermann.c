/* Ackermann function (deep recursion, many calls). */
#include <stdio.h>

static unsigned calls;

static unsigned ack(unsigned m, unsigned n) {
  calls++;
  if (m == 0) return n + 1;
  if (n == 0) return ack(m - 1, 1);
  return ack(m - 1, ack(m, n - 1));
}

int main(void) {
  for (unsigned m = 0; m <= 2; m++)
    for (unsigned n = 0; n <= 5; n++) {
      calls = 0;
      unsigned r = ack(m, n);
      printf("A(%u,%u)=%u calls=%u\n", m, n, r, calls);
    }
  calls = 0;
  unsigned r = ack(3, 5);
  printf("A(3,5)=%u calls=%u\n", r, calls);
  return 0;
}
