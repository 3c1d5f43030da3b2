/* Arbitrary-precision arithmetic on base-10^4 limbs: factorial, 2^n, fibonacci, long division. */
#include <stdio.h>
#include <string.h>

#define MAXL 700
typedef struct { int n; unsigned short d[MAXL]; } big;

static void set(big *a, unsigned v) { a->n = 0; do a->d[a->n++] = v % 10000, v /= 10000; while (v); }
static void mul_small(big *a, unsigned m) {
  unsigned c = 0;
  for (int i = 0; i < a->n; i++) { unsigned t = a->d[i] * m + c; a->d[i] = t % 10000; c = t / 10000; }
  while (c) a->d[a->n++] = c % 10000, c /= 10000;
}
static void add(big *r, const big *a, const big *b) {
  int n = a->n > b->n ? a->n : b->n, c = 0;
  for (int i = 0; i < n; i++) { int t = (i < a->n ? a->d[i] : 0) + (i < b->n ? b->d[i] : 0) + c; r->d[i] = t % 10000; c = t / 10000; }
  r->n = n;
  if (c) r->d[r->n++] = c;
}
static unsigned div_small(big *a, unsigned m) {
  unsigned r = 0;
  for (int i = a->n - 1; i >= 0; i--) { unsigned t = r * 10000 + a->d[i]; a->d[i] = t / m; r = t % m; }
  while (a->n > 1 && !a->d[a->n - 1]) a->n--;
  return r;
}
static void mul(big *r, const big *a, const big *b) {
  static unsigned t[2 * MAXL];
  memset(t, 0, sizeof t);
  for (int i = 0; i < a->n; i++) for (int j = 0; j < b->n; j++) t[i + j] += a->d[i] * b->d[j], t[i + j + 1] += t[i + j] / 10000, t[i + j] %= 10000;
  r->n = a->n + b->n;
  for (int i = 0; i < r->n; i++) { t[i + 1] += t[i] / 10000; r->d[i] = t[i] % 10000; }
  while (r->n > 1 && !r->d[r->n - 1]) r->n--;
}
static void print(const char *tag, const big *a) {
  printf("%s=%u", tag, a->d[a->n - 1]);
  for (int i = a->n - 2; i >= 0; i--) printf("%04u", a->d[i]);
  printf("\n");
}

int main(void) {
  static big a, b, c;
  set(&a, 1);
  for (unsigned i = 2; i <= 100; i++) mul_small(&a, i);
  print("100!", &a);
  unsigned s = 0;
  for (int i = 0; i < a.n; i++) s += a.d[i] % 10 + a.d[i] / 10 % 10 + a.d[i] / 100 % 10 + a.d[i] / 1000;
  printf("digit sum=%u\n", s);
  set(&a, 1);
  for (int i = 0; i < 500; i++) mul_small(&a, 2);
  print("2^500", &a);
  set(&a, 0); set(&b, 1);
  for (int i = 0; i < 300; i++) { add(&c, &a, &b); a = b; b = c; }
  print("fib300", &a);
  mul(&c, &a, &a);
  print("fib300^2", &c);
  unsigned r = div_small(&c, 9973);
  printf("mod 9973=%u\n", r);
  print("quot", &c);
  return 0;
}
