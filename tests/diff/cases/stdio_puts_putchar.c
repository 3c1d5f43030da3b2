/* puts/putchar/fputs/fprintf(stdout) and fflush ordering; stderr is not compared. */
#include <stdio.h>

int main(void) {
  puts("puts line");
  putchar('x');
  putchar('\n');
  fputs("fputs no newline ", stdout);
  fprintf(stdout, "fprintf %d\n", 7);
  fflush(stdout);
  fprintf(stderr, "to stderr\n");
  for (int i = 0; i < 5; i++) printf("%d%c", i, i == 4 ? '\n' : ',');
  char big[600];
  for (int i = 0; i < 599; i++) big[i] = (char)('a' + i % 26);
  big[599] = 0;
  puts(big);
  fwrite("fwrite\n", 1, 7, stdout);
  printf("no trailing newline");
  return 0;
}
