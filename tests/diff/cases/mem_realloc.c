/* realloc growth/shrink keeping contents; a growing dynamic array of strings. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void) {
  int *a = NULL;
  size_t cap = 0, n = 0;
  for (int i = 0; i < 5000; i++) {
    if (n == cap) {
      cap = cap ? cap * 2 : 4;
      a = realloc(a, cap * sizeof *a);
      if (!a) return 1;
      printf("cap %u\n", (unsigned)cap);
    }
    a[n++] = i * i;
  }
  long long s = 0;
  for (size_t i = 0; i < n; i++) s += a[i];
  printf("sum %lld\n", s);
  a = realloc(a, 10 * sizeof *a);
  printf("after shrink %d %d\n", a[0], a[9]);
  free(a);
  char *str = NULL;
  size_t len = 0;
  for (int i = 0; i < 40; i++) {
    char piece[16];
    int k = sprintf(piece, "%d,", i * 3);
    str = realloc(str, len + k + 1);
    memcpy(str + len, piece, k + 1);
    len += k;
  }
  printf("%s len=%u\n", str, (unsigned)len);
  free(str);
  char *z = realloc(NULL, 16);
  strcpy(z, "from null");
  printf("%s\n", z);
  free(z);
  return 0;
}
