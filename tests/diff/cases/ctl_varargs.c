/* Variadic functions: va_list of ints/doubles/long long/pointers, va_copy, vsnprintf. */
#include <stdarg.h>
#include <stdio.h>

static long long sum(int n, ...) {
  va_list ap;
  va_start(ap, n);
  long long s = 0;
  for (int i = 0; i < n; i++) s += va_arg(ap, int);
  va_end(ap);
  return s;
}

static double mix(const char *fmt, ...) {
  va_list ap, cp;
  va_start(ap, fmt);
  va_copy(cp, ap);
  double t = 0;
  for (const char *p = fmt; *p; p++) {
    switch (*p) {
      case 'i': t += va_arg(ap, int); break;
      case 'd': t += va_arg(ap, double); break;
      case 'l': t += (double)va_arg(ap, long long); break;
      case 's': t += (double)*va_arg(ap, const char *); break;
    }
  }
  int first = *fmt == 'i' ? va_arg(cp, int) : -1;
  va_end(cp);
  va_end(ap);
  printf("mix first=%d ", first);
  return t;
}

static int my_printf(char *out, int size, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(out, size, fmt, ap);
  va_end(ap);
  return n;
}

int main(void) {
  printf("%lld %lld %lld\n", sum(0), sum(3, 1, 2, 3), sum(10, 1, -2, 3, -4, 5, -6, 7, -8, 9, 1000000));
  printf("%g\n", mix("idls", 5, 2.5, 10000000000LL, "A"));
  printf("%g\n", mix("ddddi", 0.5, 0.25, 0.125, 0.0625, 99));
  char buf[64];
  int n = my_printf(buf, sizeof buf, "%s|%5.2f|%lld|%c", "va", 3.14159, -77LL, 'z');
  printf("%d [%s]\n", n, buf);
  n = my_printf(buf, 8, "%d-%d-%d", 1111, 2222, 3333);
  printf("%d [%s]\n", n, buf);
  return 0;
}
