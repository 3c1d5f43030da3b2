/* A non-zero exit status from main must reach the host. */
// diff-exit: 42
#include <stdio.h>

static volatile int k = 6;

int main(void) {
  printf("returning %d\n", k * 7);
  return k * 7;
}
