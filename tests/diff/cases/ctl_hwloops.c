/* Counted loops the compiler turns into zero-overhead hardware loops (LSETUP):
   nested, with calls inside, tiny bodies, loop counts from variables. */
#include <stdio.h>

static int __attribute__((noinline)) f(int x) { return x * 3 + 1; }

int main(int argc, char **argv) {
  (void)argv;
  volatile int nv = 37 + argc - 1;
  int n = nv;
  int a[64];
  for (int i = 0; i < 64; i++) a[i] = i * 7 % 13;
  int s1 = 0;
  for (int i = 0; i < n; i++) s1 += a[i];
  int s2 = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < 16; j++) s2 += a[(i + j) & 63] * j;
  int s3 = 0;
  for (int i = 0; i < n; i++) s3 += f(i);
  int s4 = 0;
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++)
      for (int k = 0; k < 8; k++) s4 += (i * j) ^ k;
  unsigned s5 = 1;
  for (int i = 0; i < 1; i++) s5 += 2;
  for (int i = 0; i < 100000; i++) s5 = s5 * 1664525u + 1013904223u;
  printf("%d %d %d %d %u\n", s1, s2, s3, s4, s5);
  return 0;
}
