/* exit() from a nested call, with atexit handlers run in reverse order. */
// diff-exit: 3
#include <stdio.h>
#include <stdlib.h>

static void h1(void) { printf("atexit 1\n"); }
static void h2(void) { printf("atexit 2\n"); }

static void deep(int n) {
  if (n == 0) {
    printf("leaving from depth\n");
    exit(3);
  }
  deep(n - 1);
  printf("not reached\n");
}

int main(void) {
  atexit(h1);
  atexit(h2);
  deep(10);
  return 0;
}
