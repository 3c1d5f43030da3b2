/* volatile-qualified loops: counters, delay loops, memory-mapped-style polling of a
   volatile variable, nested loops with early exits (hardware loop setup/teardown). */
#include <stdio.h>

static volatile unsigned status;
static volatile int sink;

int main(void) {
  volatile int i, j;
  unsigned total = 0;
  for (i = 0; i < 1000; i++) total += i;
  printf("total=%u\n", total);
  int polls = 0;
  status = 0;
  while (!(status & 0x80)) {
    polls++;
    status = status + 3;
  }
  printf("polls=%d status=%u\n", polls, status);
  int count = 0;
  for (i = 0; i < 20; i++)
    for (j = 0; j < 20; j++) {
      if (j > i) break;
      if ((i + j) % 3 == 0) continue;
      count++;
    }
  printf("count=%d\n", count);
  for (int k = 0; k < 5000; k++) sink = k;
  printf("sink=%d\n", sink);
  /* loops with trip counts 0, 1, 2 and large, nested counted loops */
  unsigned acc = 0;
  for (int n = 0; n < 6; n++) {
    for (int a = 0; a < n; a++)
      for (int b = 0; b < 3; b++) acc = acc * 3 + (unsigned)(a ^ b);
    printf("n=%d acc=%u\n", n, acc);
  }
  unsigned short w = 1;
  do w = (unsigned short)(w * 3 + 1); while (w != 1 && ++total < 100000);
  printf("w=%u total=%u\n", w, total);
  return 0;
}
