/* Fibonacci three ways: naive recursion, memoised, 64-bit iterative; mutual recursion. */
#include <stdint.h>
#include <stdio.h>

static unsigned fib_rec(unsigned n) { return n < 2 ? n : fib_rec(n - 1) + fib_rec(n - 2); }

static uint64_t memo[94];
static uint64_t fib_memo(unsigned n) {
  if (n < 2) return n;
  if (memo[n]) return memo[n];
  return memo[n] = fib_memo(n - 1) + fib_memo(n - 2);
}

static int is_odd(unsigned n);
static int is_even(unsigned n) { return n == 0 ? 1 : is_odd(n - 1); }
static int is_odd(unsigned n) { return n == 0 ? 0 : is_even(n - 1); }

int main(void) {
  for (unsigned n = 0; n <= 22; n += 2) printf("fib(%u)=%u\n", n, fib_rec(n));
  for (unsigned n = 80; n <= 93; n++) printf("fib(%u)=%llu\n", n, (unsigned long long)fib_memo(n));
  uint64_t a = 0, b = 1;
  for (int i = 0; i < 93; i++) {
    uint64_t t = a + b;
    a = b;
    b = t;
  }
  printf("iter %llu\n", (unsigned long long)a);
  printf("even(777)=%d odd(1000)=%d\n", is_even(777), is_odd(1000));
  return 0;
}
