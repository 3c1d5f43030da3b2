/* Dynamic programming: LCS, edit distance, 0/1 knapsack, coin change, LIS, matrix chain. */
#include <stdio.h>
#include <string.h>

static int lcs(const char *a, const char *b) {
  static int t[64][64];
  int n = strlen(a), m = strlen(b);
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= m; j++)
      t[i][j] = !i || !j ? 0 : a[i - 1] == b[j - 1] ? t[i - 1][j - 1] + 1 : t[i - 1][j] > t[i][j - 1] ? t[i - 1][j] : t[i][j - 1];
  return t[n][m];
}
static int edit(const char *a, const char *b) {
  int n = strlen(a), m = strlen(b), prev[64], cur[64];
  for (int j = 0; j <= m; j++) prev[j] = j;
  for (int i = 1; i <= n; i++) {
    cur[0] = i;
    for (int j = 1; j <= m; j++) {
      int c = prev[j - 1] + (a[i - 1] != b[j - 1]);
      if (prev[j] + 1 < c) c = prev[j] + 1;
      if (cur[j - 1] + 1 < c) c = cur[j - 1] + 1;
      cur[j] = c;
    }
    memcpy(prev, cur, sizeof cur);
  }
  return prev[m];
}

int main(void) {
  printf("lcs=%d %d\n", lcs("AGGTABQWERTY", "GXTXAYBWRT"), lcs("blackfinprocessor", "analogdevices"));
  printf("edit=%d %d %d\n", edit("kitten", "sitting"), edit("", "abc"), edit("intention", "execution"));
  int w[] = {12, 7, 11, 8, 9, 5, 3, 14}, v[] = {24, 13, 23, 15, 16, 9, 4, 30};
  int best[51] = {0};
  for (int i = 0; i < 8; i++) for (int c = 50; c >= w[i]; c--) if (best[c - w[i]] + v[i] > best[c]) best[c] = best[c - w[i]] + v[i];
  printf("knapsack=%d\n", best[50]);
  long long ways[501] = {1};
  int coins[] = {1, 2, 5, 10, 20, 50, 100, 200};
  for (int k = 0; k < 8; k++) for (int s = coins[k]; s <= 500; s++) ways[s] += ways[s - coins[k]];
  printf("coin ways(200)=%lld (500)=%lld\n", ways[200], ways[500]);
  int seq[40], lis[40], bestl = 0;
  unsigned r = 5;
  for (int i = 0; i < 40; i++) r = r * 69069 + 1, seq[i] = (int)(r >> 24);
  for (int i = 0; i < 40; i++) { lis[i] = 1; for (int j = 0; j < i; j++) if (seq[j] < seq[i] && lis[j] + 1 > lis[i]) lis[i] = lis[j] + 1; if (lis[i] > bestl) bestl = lis[i]; }
  printf("lis=%d\n", bestl);
  int dims[] = {30, 35, 15, 5, 10, 20, 25};
  long long m[7][7] = {{0}};
  for (int len = 2; len < 7; len++)
    for (int i = 1; i + len - 1 < 7; i++) {
      int j = i + len - 1;
      m[i][j] = -1;
      for (int k = i; k < j; k++) { long long c = m[i][k] + m[k + 1][j] + dims[i - 1] * dims[k] * dims[j]; if (m[i][j] < 0 || c < m[i][j]) m[i][j] = c; }
    }
  printf("matrix chain=%lld\n", m[1][6]);
  return 0;
}
