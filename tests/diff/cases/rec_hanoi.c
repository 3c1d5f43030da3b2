/* Towers of Hanoi: recursive move listing and iterative check. */
#include <stdio.h>

static int pegs[3][16], top[3];
static unsigned moves, chk;

static void move(int from, int to) {
  int d = pegs[from][--top[from]];
  if (top[to] && pegs[to][top[to] - 1] < d) printf("illegal move\n");
  pegs[to][top[to]++] = d;
  moves++;
  chk = chk * 3 + (unsigned)(from * 3 + to) + (unsigned)d;
}

static void hanoi(int n, int a, int b, int c) {
  if (!n) return;
  hanoi(n - 1, a, c, b);
  if (n >= 9) printf("move disk %d %c->%c\n", n, 'A' + a, 'A' + c);
  move(a, c);
  hanoi(n - 1, b, a, c);
}

int main(void) {
  for (int n = 1; n <= 12; n++) {
    top[0] = top[1] = top[2] = 0;
    for (int d = n; d >= 1; d--) pegs[0][top[0]++] = d;
    moves = chk = 0;
    hanoi(n, 0, 1, 2);
    printf("n=%d moves=%u chk=%08x final=%d\n", n, moves, chk, top[2]);
  }
  return 0;
}
