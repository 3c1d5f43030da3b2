/* Permutations via recursive swapping and next_permutation; subsets via bitmask. */
#include <stdio.h>

static char s[] = "abcde";
static unsigned count, hash;

static void perm(int k, int n) {
  if (k == n) {
    count++;
    for (int i = 0; i < n; i++) hash = hash * 31 + (unsigned)s[i];
    if (count <= 6 || count % 24 == 0) printf("%s\n", s);
    return;
  }
  for (int i = k; i < n; i++) {
    char t = s[k]; s[k] = s[i]; s[i] = t;
    perm(k + 1, n);
    t = s[k]; s[k] = s[i]; s[i] = t;
  }
}

static int next_perm(int *a, int n) {
  int i = n - 2;
  while (i >= 0 && a[i] >= a[i + 1]) i--;
  if (i < 0) return 0;
  int j = n - 1;
  while (a[j] <= a[i]) j--;
  int t = a[i]; a[i] = a[j]; a[j] = t;
  for (int l = i + 1, r = n - 1; l < r; l++, r--) t = a[l], a[l] = a[r], a[r] = t;
  return 1;
}

int main(void) {
  perm(0, 5);
  printf("count=%u hash=%08x\n", count, hash);
  int a[] = {1, 1, 2, 3};
  int c = 0;
  do {
    c++;
    printf("%d%d%d%d ", a[0], a[1], a[2], a[3]);
  } while (next_perm(a, 4));
  printf("\nmultiset perms=%d\n", c);
  int w[] = {3, 5, 7, 11, 13, 17};
  int hit = 0;
  for (unsigned m = 0; m < 64; m++) {
    int sum = 0;
    for (int i = 0; i < 6; i++) if (m >> i & 1) sum += w[i];
    if (sum == 28) hit++, printf("subset %02x\n", m);
  }
  printf("subsets summing to 28: %d\n", hit);
  return 0;
}
