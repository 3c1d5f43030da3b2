/* The program the GDB server's batch test debugs (tests/gdb): a global
 * that a watchpoint follows, a local to print, a call to step over. Built
 * with -O0 -g so that every line and variable is where gdb expects it. */
#include <stdio.h>

volatile int counter;

int square(int x) { return x * x; }

int main(void) {
  int local = 6;
  for (int k = 0; k < 3; ++k) counter += square(local + k);
  printf("counter %d\n", counter);
  return counter == 149 ? 0 : 1; /* 36 + 49 + 64 */
}
