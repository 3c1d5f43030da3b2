/* Calling convention coverage: many arguments (stack-passed), 64-bit and double
   arguments mixed with ints, struct arguments and returns of several sizes,
   char/short arguments and return-value extension, recursion through pointers. */
#include <stdio.h>

struct s1 { char c; };
struct s3 { char c[3]; };
struct s8 { int a, b; };
struct s12 { int a, b, c; };

static long long __attribute__((noinline)) many(int a, long long b, int c, double d, int e, short f,
                                                char g, long long h, int i, int j, double k, int l) {
  return a + b * 2 + c * 3 + (long long)(d * 4) + e * 5 + f * 6 + g * 7 + h * 8 + i * 9 + j * 10 +
         (long long)(k * 11) + l * 12;
}
static struct s1 __attribute__((noinline)) r1(int x) { struct s1 s = {(char)x}; return s; }
static struct s3 __attribute__((noinline)) r3(int x) { struct s3 s = {{(char)x, (char)(x + 1), (char)(x + 2)}}; return s; }
static struct s8 __attribute__((noinline)) r8(struct s8 in) { in.a += in.b; in.b *= 3; return in; }
static struct s12 __attribute__((noinline)) r12(struct s12 in, int k) { in.a *= k; in.b -= k; in.c ^= k; return in; }
static signed char __attribute__((noinline)) sc(int x) { return (signed char)x; }
static unsigned short __attribute__((noinline)) us(int x) { return (unsigned short)x; }
static short __attribute__((noinline)) ss(short a, short b) { return (short)(a * b); }
static double __attribute__((noinline)) dmix(float a, double b, int c, float d) { return a * b + c - d; }

int main(void) {
  printf("many=%lld\n", many(1, 10000000000LL, 3, 4.5, -5, -6, 'z', -7LL, 9, 10, 0.25, 12));
  struct s1 a = r1(65);
  struct s3 b = r3(66);
  struct s8 c = r8((struct s8){5, 7});
  struct s12 d = r12((struct s12){1, 2, 3}, 10);
  printf("%c %c%c%c %d %d %d %d %d\n", a.c, b.c[0], b.c[1], b.c[2], c.a, c.b, d.a, d.b, d.c);
  int acc = 0;
  for (int x = 120; x < 140; x++) acc += sc(x) + us(-x) + ss((short)x, (short)(x * 300));
  printf("acc=%d\n", acc);
  printf("dmix=%.10f\n", dmix(1.5f, 2.25, -3, 0.125f));
  return 0;
}
