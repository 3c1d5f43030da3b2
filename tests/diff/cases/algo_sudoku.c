/* Sudoku solver by backtracking with bitmask candidate sets. */
#include <stdio.h>

static int grid[81];
static unsigned rows[9], cols[9], boxes[9];
static long nodes;

static int solve(int pos) {
  while (pos < 81 && grid[pos]) pos++;
  if (pos == 81) return 1;
  int r = pos / 9, c = pos % 9, b = r / 3 * 3 + c / 3;
  unsigned used = rows[r] | cols[c] | boxes[b];
  for (int d = 1; d <= 9; d++) {
    unsigned m = 1u << d;
    if (used & m) continue;
    nodes++;
    grid[pos] = d; rows[r] |= m; cols[c] |= m; boxes[b] |= m;
    if (solve(pos + 1)) return 1;
    grid[pos] = 0; rows[r] &= ~m; cols[c] &= ~m; boxes[b] &= ~m;
  }
  return 0;
}

int main(void) {
  const char *puzzle = "530070000600195000098000060800060003400803001700020006060000280000419005000080079";
  for (int i = 0; i < 81; i++) {
    grid[i] = puzzle[i] - '0';
    if (grid[i]) { unsigned m = 1u << grid[i]; rows[i / 9] |= m; cols[i % 9] |= m; boxes[i / 27 * 3 + i % 9 / 3] |= m; }
  }
  int ok = solve(0);
  printf("solved=%d nodes=%ld\n", ok, nodes);
  for (int r = 0; r < 9; r++) {
    for (int c = 0; c < 9; c++) printf("%d%s", grid[r * 9 + c], c % 3 == 2 && c < 8 ? "|" : "");
    printf("\n");
  }
  return 0;
}
