/* abort() must terminate with the same status under both simulators. */
// diff-exit: any
#include <stdio.h>
#include <stdlib.h>

int main(void) {
  printf("about to abort\n");
  fflush(stdout);
  abort();
  printf("not reached\n");
  return 0;
}
