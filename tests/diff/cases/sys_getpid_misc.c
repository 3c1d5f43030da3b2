/* Miscellaneous libgloss calls whose results are stable: getpid() > 0, isatty, errno
   for failing calls, writes to fd 1 directly. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int main(void) {
  printf("getpid positive: %d\n", getpid() > 0);
  printf("getpid stable: %d\n", getpid() == getpid());
  fflush(stdout);
  const char msg[] = "direct write to fd 1\n";
  fflush(stdout);
  write(1, msg, strlen(msg));
  errno = 0;
  FILE *f = fopen("does/not/exist.txt", "r");
  printf("fopen missing null: %d errno set: %d\n", f == NULL, errno != 0);
  char buf[4];
  printf("read bad fd < 0: %d\n", (int)read(99, buf, 4) < 0);
  printf("close bad fd < 0: %d\n", close(99) < 0);
  return 0;
}
