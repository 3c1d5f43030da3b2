/* N-queens: count all solutions by backtracking (bitmask version). */
#include <stdio.h>

static unsigned solve(unsigned n, unsigned cols, unsigned d1, unsigned d2) {
  unsigned all = (1u << n) - 1;
  if (cols == all) return 1;
  unsigned cnt = 0, free = all & ~(cols | d1 | d2);
  while (free) {
    unsigned bit = free & -free;
    free ^= bit;
    cnt += solve(n, cols | bit, ((d1 | bit) << 1) & all, (d2 | bit) >> 1);
  }
  return cnt;
}

static int board[10];
static int safe(int r, int c) {
  for (int i = 0; i < r; i++)
    if (board[i] == c || board[i] - c == i - r || board[i] - c == r - i) return 0;
  return 1;
}
static int first(int r, int n) {
  if (r == n) return 1;
  for (int c = 0; c < n; c++)
    if (safe(r, c)) {
      board[r] = c;
      if (first(r + 1, n)) return 1;
    }
  return 0;
}

int main(void) {
  for (unsigned n = 1; n <= 9; n++) printf("%u-queens: %u\n", n, solve(n, 0, 0, 0));
  first(0, 8);
  for (int i = 0; i < 8; i++) printf("%d", board[i]);
  printf("\n");
  return 0;
}
