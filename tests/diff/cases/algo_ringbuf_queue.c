/* Ring buffer producer/consumer simulation, a binary heap priority queue, a deque. */
#include <stdio.h>

#define RB 16
static int rb[RB];
static unsigned head, tail;
static int rb_put(int v) { if (head - tail == RB) return 0; rb[head++ % RB] = v; return 1; }
static int rb_get(int *v) { if (head == tail) return 0; *v = rb[tail++ % RB]; return 1; }

static int heap[256], hn;
static void hpush(int v) { int i = hn++; heap[i] = v; while (i && heap[(i - 1) / 2] > heap[i]) { int p = (i - 1) / 2, t = heap[p]; heap[p] = heap[i]; heap[i] = t; i = p; } }
static int hpop(void) { int r = heap[0]; heap[0] = heap[--hn]; int i = 0; for (;;) { int l = 2 * i + 1, m = i; if (l < hn && heap[l] < heap[m]) m = l; if (l + 1 < hn && heap[l + 1] < heap[m]) m = l + 1; if (m == i) break; int t = heap[m]; heap[m] = heap[i]; heap[i] = t; i = m; } return r; }

int main(void) {
  unsigned s = 77;
  int produced = 0, consumed = 0, dropped = 0;
  long sum = 0;
  for (int t = 0; t < 2000; t++) {
    s = s * 69069 + 1;
    int burst = (s >> 28) & 3;
    for (int b = 0; b < burst; b++) { if (rb_put(produced)) produced++; else dropped++; }
    int v;
    if ((s >> 20) & 1 && rb_get(&v)) consumed++, sum += v;
  }
  printf("produced=%d consumed=%d dropped=%d sum=%ld level=%u\n", produced, consumed, dropped, sum, head - tail);
  for (int i = 0; i < 200; i++) s = s * 69069 + 1, hpush((int)(s >> 20));
  int prev = -1, ok = 1;
  for (int i = 0; i < 200; i++) { int v = hpop(); if (v < prev) ok = 0; prev = v; if (i % 25 == 0) printf("%d ", v); }
  printf("\nheap ok=%d\n", ok);
  return 0;
}
