/* Sorting algorithms: insertion, shell, heap, merge, quick, counting, radix; all checked. */
#include <stdio.h>
#include <string.h>

#define N 300
static int src[N], a[N], tmp[N];

static void gen(unsigned seed) { for (int i = 0; i < N; i++) seed = seed * 1103515245u + 12345u, src[i] = (int)((seed >> 9) % 2000) - 1000; }
static int sorted(void) { for (int i = 1; i < N; i++) if (a[i - 1] > a[i]) return 0; return 1; }
static unsigned digest(void) { unsigned h = 0; for (int i = 0; i < N; i++) h = h * 31 + (unsigned)a[i]; return h; }

static void insertion(int *v, int n) { for (int i = 1; i < n; i++) { int x = v[i], j = i; while (j > 0 && v[j - 1] > x) v[j] = v[j - 1], j--; v[j] = x; } }
static void shell(int *v, int n) { for (int g = n / 2; g; g /= 2) for (int i = g; i < n; i++) { int x = v[i], j = i; while (j >= g && v[j - g] > x) v[j] = v[j - g], j -= g; v[j] = x; } }
static void sift(int *v, int i, int n) { for (;;) { int l = 2 * i + 1, m = i; if (l < n && v[l] > v[m]) m = l; if (l + 1 < n && v[l + 1] > v[m]) m = l + 1; if (m == i) return; int t = v[i]; v[i] = v[m]; v[m] = t; i = m; } }
static void heap(int *v, int n) { for (int i = n / 2 - 1; i >= 0; i--) sift(v, i, n); for (int e = n - 1; e > 0; e--) { int t = v[0]; v[0] = v[e]; v[e] = t; sift(v, 0, e); } }
static void merge(int *v, int n) { if (n < 2) return; int h = n / 2; merge(v, h); merge(v + h, n - h); int i = 0, j = h, k = 0; while (i < h && j < n) tmp[k++] = v[i] <= v[j] ? v[i++] : v[j++]; while (i < h) tmp[k++] = v[i++]; while (j < n) tmp[k++] = v[j++]; memcpy(v, tmp, n * sizeof *v); }
static void quick(int *v, int lo, int hi) { while (lo < hi) { int p = v[(lo + hi) / 2], i = lo, j = hi; while (i <= j) { while (v[i] < p) i++; while (v[j] > p) j--; if (i <= j) { int t = v[i]; v[i] = v[j]; v[j] = t; i++; j--; } } if (j - lo < hi - i) { quick(v, lo, j); lo = i; } else { quick(v, i, hi); hi = j; } } }
static void counting(int *v, int n) { static int cnt[2000]; memset(cnt, 0, sizeof cnt); for (int i = 0; i < n; i++) cnt[v[i] + 1000]++; int k = 0; for (int i = 0; i < 2000; i++) while (cnt[i]--) v[k++] = i - 1000; }
static void radix(int *v, int n) { for (int sh = 0; sh < 32; sh += 8) { int cnt[257] = {0}; for (int i = 0; i < n; i++) cnt[((((unsigned)v[i]) ^ 0x80000000u) >> sh & 255) + 1]++; for (int i = 0; i < 256; i++) cnt[i + 1] += cnt[i]; for (int i = 0; i < n; i++) tmp[cnt[(((unsigned)v[i]) ^ 0x80000000u) >> sh & 255]++] = v[i]; memcpy(v, tmp, n * sizeof *v); } }

int main(void) {
  for (unsigned seed = 1; seed <= 3; seed++) {
    gen(seed);
    const char *names[] = {"insertion", "shell", "heap", "merge", "quick", "counting", "radix"};
    for (int alg = 0; alg < 7; alg++) {
      memcpy(a, src, sizeof a);
      switch (alg) {
        case 0: insertion(a, N); break;
        case 1: shell(a, N); break;
        case 2: heap(a, N); break;
        case 3: merge(a, N); break;
        case 4: quick(a, 0, N - 1); break;
        case 5: counting(a, N); break;
        case 6: radix(a, N); break;
      }
      printf("seed %u %-9s sorted=%d digest=%08x min=%d max=%d\n", seed, names[alg], sorted(), digest(), a[0], a[N - 1]);
    }
  }
  return 0;
}
