/* Collatz stopping times: tight integer loop with branches. */
#include <stdio.h>

int main(void) {
  unsigned best = 0, besti = 0, total = 0;
  for (unsigned i = 1; i < 3000; i++) {
    unsigned long long n = i;
    unsigned steps = 0;
    while (n != 1) {
      n = (n & 1) ? 3 * n + 1 : n >> 1;
      steps++;
    }
    total += steps;
    if (steps > best) {
      best = steps;
      besti = i;
      printf("new record %u: %u steps\n", i, steps);
    }
  }
  printf("best=%u at %u total=%u\n", best, besti, total);
  return 0;
}
