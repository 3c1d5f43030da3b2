/* qsort on ints, strings and structs; bsearch hits and misses. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct rec {
  int key;
  char name[8];
};

static int cmp_int(const void *a, const void *b) {
  int x = *(const int *)a, y = *(const int *)b;
  return (x > y) - (x < y);
}
static int cmp_str(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}
static int cmp_rec(const void *a, const void *b) {
  const struct rec *x = a, *y = b;
  if (x->key != y->key) return x->key - y->key;
  return strcmp(x->name, y->name);
}

int main(void) {
  int v[200];
  unsigned s = 12345;
  for (int i = 0; i < 200; i++) {
    s = s * 1103515245 + 12345;
    v[i] = (int)(s >> 8) % 1000 - 500;
  }
  qsort(v, 200, sizeof v[0], cmp_int);
  for (int i = 0; i < 200; i += 10) printf("%d ", v[i]);
  printf("\n");
  int hits = 0;
  for (int k = -500; k < 500; k += 7) hits += bsearch(&k, v, 200, sizeof v[0], cmp_int) != NULL;
  printf("hits=%d\n", hits);
  const char *words[] = {"pear", "apple", "fig", "banana", "kiwi", "cherry", "date", "grape"};
  qsort(words, 8, sizeof words[0], cmp_str);
  for (int i = 0; i < 8; i++) printf("%s ", words[i]);
  printf("\n");
  const char *key = "fig";
  const char **f = bsearch(&key, words, 8, sizeof words[0], cmp_str);
  printf("fig at %d\n", f ? (int)(f - words) : -1);
  struct rec r[6] = {{3, "c"}, {1, "z"}, {3, "a"}, {2, "m"}, {1, "b"}, {0, "q"}};
  qsort(r, 6, sizeof r[0], cmp_rec);
  for (int i = 0; i < 6; i++) printf("%d%s ", r[i].key, r[i].name);
  printf("\n");
  return 0;
}
