/* strtol/strtoul/strtoll/strtod/atoi with bases, endptr and errno on overflow. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  const char *in[] = {"0", "42", "-42", "  +17xyz", "0x7fffffff", "0x80000000", "-2147483649",
                      "zz", "0777", "1010", "2147483647", "99999999999999999999", ""};
  int bases[] = {10, 0, 16, 8, 2, 36};
  for (unsigned i = 0; i < sizeof in / sizeof in[0]; i++)
    for (unsigned b = 0; b < sizeof bases / sizeof bases[0]; b++) {
      char *end;
      errno = 0;
      long v = strtol(in[i], &end, bases[b]);
      int e1 = errno;
      errno = 0;
      unsigned long u = strtoul(in[i], NULL, bases[b]);
      int e2 = errno;
      printf("'%s' b%d: %ld e%d end+%d | %lu e%d\n", in[i], bases[b], v, e1 == ERANGE,
             (int)(end - in[i]), u, e2 == ERANGE);
    }
  errno = 0;
  long long ll = strtoll("-9223372036854775808", NULL, 10);
  printf("ll %lld %d\n", ll, errno);
  unsigned long long ull = strtoull("ffffffffffffffff", NULL, 16);
  printf("ull %llu\n", ull);
  const char *ds[] = {"3.14159", "-1e-3", "1e400", "0x1p4", "inf", "  12.5kg", "nan"};
  for (unsigned i = 0; i < sizeof ds / sizeof ds[0]; i++) {
    char *end;
    errno = 0;
    double d = strtod(ds[i], &end);
    printf("strtod '%s' = %.10g end+%d erange=%d\n", ds[i], d, (int)(end - ds[i]),
           errno == ERANGE);
  }
  printf("atoi %d %d atol %ld\n", atoi("  -123abc"), atoi("x"), atol("1000000"));
  return 0;
}
