/* sscanf with %d %x %o %s %c %[...] %n %f and return counts. */
#include <stdio.h>

int main(void) {
  int a = 0, b = 0, c = 0, n = 0;
  unsigned x = 0;
  char s1[32] = "", s2[32] = "", ch = 0;
  double d = 0;
  float f = 0;
  int r = sscanf("  123 -456 0x1F rest", "%d %d %x %31s", &a, &b, &x, s1);
  printf("r=%d a=%d b=%d x=%u s1=%s\n", r, a, b, x, s1);
  r = sscanf("key=value;tail", "%31[^=]=%31[^;];%n", s1, s2, &n);
  printf("r=%d [%s] [%s] n=%d\n", r, s1, s2, n);
  r = sscanf("3.25e2 -0.125 Z", "%lf %f %c", &d, &f, &ch);
  printf("r=%d d=%g f=%g ch=%c\n", r, d, (double)f, ch);
  r = sscanf("0777 12abc", "%o %d%c", &a, &b, &ch);
  printf("r=%d a=%d b=%d ch=%c\n", r, a, b, ch);
  r = sscanf("abc", "%d", &c);
  printf("r=%d c=%d\n", r, c);
  r = sscanf("", "%d", &c);
  printf("r=%d\n", r);
  long long ll = 0;
  r = sscanf("-9223372036854775807 ", "%lld", &ll);
  printf("r=%d ll=%lld\n", r, ll);
  int y, mo, dd, hh, mm;
  r = sscanf("2024-02-29T13:45", "%4d-%2d-%2dT%2d:%2d", &y, &mo, &dd, &hh, &mm);
  printf("r=%d %04d/%02d/%02d %02d.%02d\n", r, y, mo, dd, hh, mm);
  return 0;
}
