/* argc/argv passed through the simulator (argv[0] is not printed: it is a host path). */
// diff-args: alpha "two words" 123 -x --flag=value ""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv) {
  printf("argc=%d\n", argc);
  printf("argv[0] non-empty: %d\n", argc > 0 && argv[0] && argv[0][0] != 0);
  for (int i = 1; i < argc; i++) printf("argv[%d]=[%s] len=%u\n", i, argv[i], (unsigned)strlen(argv[i]));
  printf("argv[argc] null: %d\n", argv[argc] == NULL);
  int sum = 0;
  for (int i = 1; i < argc; i++) sum += atoi(argv[i]);
  printf("sum=%d\n", sum);
  return argc == 7 ? 0 : 1;
}
