/* Sieve of Eratosthenes (byte and bit versions), prime gaps, twin primes, goldbach. */
#include <stdio.h>
#include <string.h>

#define LIM 60000
static unsigned char comp[LIM];
static unsigned bits[LIM / 32 + 1];

int main(void) {
  memset(comp, 0, sizeof comp);
  comp[0] = comp[1] = 1;
  for (int i = 2; i * i < LIM; i++)
    if (!comp[i]) for (int j = i * i; j < LIM; j += i) comp[j] = 1;
  int count = 0, twins = 0, maxgap = 0, last = 2;
  for (int i = 2; i < LIM; i++)
    if (!comp[i]) {
      count++;
      if (i - last > maxgap) maxgap = i - last, printf("gap %d after %d\n", maxgap, last);
      if (i - last == 2) twins++;
      last = i;
    }
  printf("primes=%d twins=%d largest=%d\n", count, twins, last);
  for (int i = 2; i * i < LIM; i++)
    if (!(bits[i >> 5] >> (i & 31) & 1))
      for (int j = i * i; j < LIM; j += i) bits[j >> 5] |= 1u << (j & 31);
  int c2 = 0;
  for (int i = 2; i < LIM; i++) c2 += !(bits[i >> 5] >> (i & 31) & 1);
  printf("bit sieve primes=%d\n", c2);
  for (int n = 100; n <= 100000 && n < LIM; n *= 10) {
    int ways = 0;
    for (int p = 2; p <= n / 2; p++) ways += !comp[p] && !comp[n - p];
    printf("goldbach(%d)=%d\n", n, ways);
  }
  return 0;
}
