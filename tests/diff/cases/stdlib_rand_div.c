/* newlib rand/srand sequences, div/ldiv/lldiv, abs/labs/llabs. */
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  srand(1);
  for (int i = 0; i < 8; i++) printf("%d ", rand());
  printf("\n");
  srand(12345);
  unsigned h = 0;
  for (int i = 0; i < 1000; i++) h = h * 31 + (unsigned)rand();
  printf("h=%08x RAND_MAX=%d\n", h, RAND_MAX);
  int nums[] = {7, -7, 100, -100, 2147483647};
  int dens[] = {2, -2, 3, -3};
  for (int i = 0; i < 5; i++)
    for (int j = 0; j < 4; j++) {
      div_t d = div(nums[i], dens[j]);
      ldiv_t l = ldiv(nums[i] * 3L, dens[j]);
      lldiv_t ll = lldiv(nums[i] * 1000000007LL, dens[j]);
      printf("%d/%d: %d r%d | %ld r%ld | %lld r%lld\n", nums[i], dens[j], d.quot, d.rem, l.quot, l.rem, ll.quot, ll.rem);
    }
  printf("abs %d %ld %lld\n", abs(-5), labs(-123456L), llabs(-9876543210LL));
  return 0;
}
