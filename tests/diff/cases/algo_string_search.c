/* String searching: naive, KMP, Boyer-Moore-Horspool, Rabin-Karp; counts must agree. */
#include <stdio.h>
#include <string.h>

static char text[4000];

static int naive(const char *t, int n, const char *p, int m) { int c = 0; for (int i = 0; i + m <= n; i++) if (!memcmp(t + i, p, m)) c++; return c; }
static int kmp(const char *t, int n, const char *p, int m) {
  int f[64] = {0}, c = 0;
  for (int i = 1, k = 0; i < m; i++) { while (k && p[i] != p[k]) k = f[k - 1]; if (p[i] == p[k]) k++; f[i] = k; }
  for (int i = 0, k = 0; i < n; i++) { while (k && t[i] != p[k]) k = f[k - 1]; if (t[i] == p[k]) k++; if (k == m) c++, k = f[k - 1]; }
  return c;
}
static int bmh(const char *t, int n, const char *p, int m) {
  int skip[256], c = 0;
  for (int i = 0; i < 256; i++) skip[i] = m;
  for (int i = 0; i < m - 1; i++) skip[(unsigned char)p[i]] = m - 1 - i;
  for (int i = 0; i + m <= n; i += skip[(unsigned char)t[i + m - 1]]) if (!memcmp(t + i, p, m)) c++;
  return c;
}
static int rk(const char *t, int n, const char *p, int m) {
  const unsigned B = 257;
  unsigned hp = 0, ht = 0, pw = 1;
  int c = 0;
  if (m > n) return 0;
  for (int i = 0; i < m; i++) hp = hp * B + (unsigned char)p[i], ht = ht * B + (unsigned char)t[i], pw = i ? pw * B : 1;
  for (int i = 0;; i++) {
    if (hp == ht && !memcmp(t + i, p, m)) c++;
    if (i + m >= n) break;
    ht = (ht - (unsigned char)t[i] * pw) * B + (unsigned char)t[i + m];
  }
  return c;
}

int main(void) {
  unsigned s = 3;
  for (int i = 0; i < 3999; i++) s = s * 1103515245u + 12345u, text[i] = "abcab"[(s >> 16) % 5];
  const char *pats[] = {"a", "ab", "abc", "abca", "bcabca", "aaaa", "cabcab", "bbbbbb", "abcabcabca"};
  for (int k = 0; k < 9; k++) {
    int m = strlen(pats[k]);
    printf("%-12s naive=%d kmp=%d bmh=%d rk=%d\n", pats[k], naive(text, 3999, pats[k], m), kmp(text, 3999, pats[k], m), bmh(text, 3999, pats[k], m), rk(text, 3999, pats[k], m));
  }
  return 0;
}
