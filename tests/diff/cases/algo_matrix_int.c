/* Integer matrices: multiplication, fast exponentiation (Fibonacci mod p), transpose,
   determinant by Bareiss, rotation of a square image in place. */
#include <stdint.h>
#include <stdio.h>

typedef uint64_t m2[2][2];
static void mm(m2 r, m2 a, m2 b, uint64_t p) {
  m2 t;
  for (int i = 0; i < 2; i++) for (int j = 0; j < 2; j++) t[i][j] = (a[i][0] * b[0][j] + a[i][1] * b[1][j]) % p;
  for (int i = 0; i < 2; i++) for (int j = 0; j < 2; j++) r[i][j] = t[i][j];
}

int main(void) {
  const uint64_t P = 1000000007ULL;
  unsigned long long ns[] = {10, 100, 1000, 1000000, 1000000000000ULL};
  for (int k = 0; k < 5; k++) {
    m2 r = {{1, 0}, {0, 1}}, b = {{1, 1}, {1, 0}};
    for (unsigned long long n = ns[k]; n; n >>= 1) { if (n & 1) mm(r, r, b, P); mm(b, b, b, P); }
    printf("fib(%llu) mod p = %llu\n", ns[k], (unsigned long long)r[0][1]);
  }
  long long a[5][5];
  for (int i = 0; i < 5; i++) for (int j = 0; j < 5; j++) a[i][j] = (i * 3 + j * j * 2 + 1) % 11 - 5 + (i == j) * 7;
  long long prev = 1;
  int sign = 1;
  for (int k = 0; k < 4; k++) {
    if (a[k][k] == 0) { int s = k + 1; while (s < 5 && !a[s][k]) s++; if (s == 5) { prev = 0; break; } for (int j = 0; j < 5; j++) { long long t = a[k][j]; a[k][j] = a[s][j]; a[s][j] = t; } sign = -sign; }
    for (int i = k + 1; i < 5; i++) for (int j = k + 1; j < 5; j++) a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev;
    prev = a[k][k];
  }
  printf("det=%lld\n", sign * a[4][4]);
  int img[6][6];
  for (int i = 0; i < 6; i++) for (int j = 0; j < 6; j++) img[i][j] = i * 6 + j;
  for (int l = 0; l < 3; l++)
    for (int i = l; i < 5 - l; i++) {
      int t = img[l][i];
      img[l][i] = img[5 - i][l]; img[5 - i][l] = img[5 - l][5 - i]; img[5 - l][5 - i] = img[i][5 - l]; img[i][5 - l] = t;
    }
  for (int i = 0; i < 6; i++) { for (int j = 0; j < 6; j++) printf("%3d", img[i][j]); printf("\n"); }
  return 0;
}
