/* Double matrix multiply, LU decomposition with partial pivoting, determinant. */
#include <math.h>
#include <stdio.h>

#define N 6

int main(void) {
  double a[N][N], b[N][N], c[N][N];
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      a[i][j] = 1.0 / (i + j + 1) + (i == j);
      b[i][j] = (i * 7 + j * 3) % 5 - 2.0;
    }
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      double s = 0;
      for (int k = 0; k < N; k++) s += a[i][k] * b[k][j];
      c[i][j] = s;
    }
  for (int i = 0; i < N; i++) {
    for (int j = 0; j < N; j++) printf(" %10.6f", c[i][j]);
    printf("\n");
  }
  double det = 1;
  for (int k = 0; k < N; k++) {
    int p = k;
    for (int i = k + 1; i < N; i++)
      if (fabs(a[i][k]) > fabs(a[p][k])) p = i;
    if (p != k) {
      for (int j = 0; j < N; j++) {
        double t = a[k][j];
        a[k][j] = a[p][j];
        a[p][j] = t;
      }
      det = -det;
    }
    det *= a[k][k];
    for (int i = k + 1; i < N; i++) {
      double f = a[i][k] / a[k][k];
      for (int j = k; j < N; j++) a[i][j] -= f * a[k][j];
    }
  }
  printf("det=%.15e\n", det);
  return 0;
}
