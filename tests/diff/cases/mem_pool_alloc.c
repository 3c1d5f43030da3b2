/* A custom fixed-block pool allocator and a bump arena over a static buffer, with
   pointer arithmetic, free lists and alignment rounding. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static unsigned char arena[8192] __attribute__((aligned(8)));
static size_t arena_top;
static void *bump(size_t n, size_t align) {
  size_t p = (arena_top + align - 1) & ~(align - 1);
  if (p + n > sizeof arena) return NULL;
  arena_top = p + n;
  return arena + p;
}

#define BLK 24
#define NBLK 64
static unsigned char pool[BLK * NBLK] __attribute__((aligned(4)));
static void *freelist;
static void pool_init(void) { freelist = NULL; for (int i = NBLK - 1; i >= 0; i--) { void **b = (void **)(pool + i * BLK); *b = freelist; freelist = b; } }
static void *pool_get(void) { void **b = freelist; if (b) freelist = *b; return b; }
static void pool_put(void *p) { *(void **)p = freelist; freelist = p; }

int main(void) {
  size_t sizes[] = {1, 3, 8, 13, 64, 100, 7, 2};
  size_t aligns[] = {1, 2, 4, 8};
  for (int i = 0; i < 16; i++) {
    void *p = bump(sizes[i % 8], aligns[i % 4]);
    printf("bump %u/%u -> off %d\n", (unsigned)sizes[i % 8], (unsigned)aligns[i % 4], (int)((unsigned char *)p - arena));
    memset(p, i, sizes[i % 8]);
  }
  pool_init();
  void *held[NBLK];
  int nh = 0, gets = 0, puts_ = 0;
  unsigned s = 1;
  for (int step = 0; step < 500; step++) {
    s = s * 1103515245u + 12345u;
    if (((s >> 16) & 3) != 0 && nh < NBLK) {
      void *p = pool_get();
      if (!p) break;
      memset(p, step & 255, BLK);
      held[nh++] = p, gets++;
    } else if (nh) {
      int k = (int)((s >> 8) % (unsigned)nh);
      pool_put(held[k]);
      held[k] = held[--nh];
      puts_++;
    }
  }
  int idx_sum = 0;
  for (int i = 0; i < nh; i++) idx_sum += (int)(((unsigned char *)held[i] - pool) / BLK);
  printf("gets=%d puts=%d held=%d idxsum=%d\n", gets, puts_, nh, idx_sum);
  return 0;
}
