/* Reading stdin when it is empty (the runner connects it to /dev/null): EOF paths. */
#include <stdio.h>

int main(void) {
  int c = getchar();
  printf("getchar EOF: %d\n", c == EOF);
  printf("feof: %d\n", feof(stdin) != 0);
  char buf[16];
  printf("fgets null: %d\n", fgets(buf, sizeof buf, stdin) == NULL);
  int x;
  printf("scanf: %d\n", scanf("%d", &x));
  return 0;
}
