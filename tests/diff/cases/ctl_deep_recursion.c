/* Deep recursion (thousands of frames with locals), stack arrays, alloca and VLAs. */
#include <alloca.h>
#include <stdio.h>
#include <string.h>

static unsigned deep(int n, unsigned acc) {
  volatile char pad[24];
  pad[n % 24] = (char)n;
  if (n == 0) return acc;
  return deep(n - 1, acc * 3 + (unsigned char)pad[n % 24]) + 1;
}

static int vla_sum(int n) {
  int a[n];
  for (int i = 0; i < n; i++) a[i] = i * i;
  int s = 0;
  for (int i = n - 1; i >= 0; i--) s += a[i];
  return s;
}

static unsigned alloca_work(int n) {
  unsigned char *p = alloca(n);
  memset(p, 0, n);
  for (int i = 0; i < n; i++) p[i] = (unsigned char)(i * 31);
  unsigned h = 0;
  for (int i = 0; i < n; i++) h = h * 33 + p[i];
  return h;
}

int main(void) {
  printf("deep(3000)=%u\n", deep(3000, 1));
  for (int n = 1; n <= 1000; n *= 10) printf("vla(%d)=%d alloca=%08x\n", n, vla_sum(n), alloca_work(n));
  return 0;
}
