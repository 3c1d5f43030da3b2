/* malloc/free in LIFO, FIFO and interleaved orders; contents verified. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define N 64

int main(void) {
  unsigned char *p[N];
  unsigned bad = 0;
  for (int round = 0; round < 4; round++) {
    for (int i = 0; i < N; i++) {
      size_t sz = (size_t)((i * 37 + round * 11) % 300 + 1);
      p[i] = malloc(sz);
      if (!p[i]) {
        printf("malloc failed\n");
        return 1;
      }
      if (((unsigned long)p[i] & 7) != 0) bad++;
      memset(p[i], i + round, sz);
    }
    for (int i = 0; i < N; i++) {
      size_t sz = (size_t)((i * 37 + round * 11) % 300 + 1);
      for (size_t k = 0; k < sz; k++)
        if (p[i][k] != (unsigned char)(i + round)) bad++;
    }
    if (round & 1)
      for (int i = 0; i < N; i++) free(p[i]);
    else
      for (int i = N - 1; i >= 0; i--) free(p[(i * 5) % N]);
    printf("round %d bad=%u\n", round, bad);
  }
  void *q = calloc(100, 4);
  unsigned nz = 0;
  for (int i = 0; i < 400; i++) nz += ((unsigned char *)q)[i] != 0;
  printf("calloc nonzero=%u\n", nz);
  free(q);
  free(NULL);
  void *big = malloc(1 << 20);
  printf("big %s\n", big ? "ok" : "null");
  free(big);
  return 0;
}
