/* Text file round trip: fprintf lines, fgets/fscanf them back, line counting, rename-free. */
#include <stdio.h>
#include <string.h>

int main(void) {
  const char *name = "lines.txt";
  FILE *f = fopen(name, "w");
  if (!f) { printf("cannot create\n"); return 1; }
  for (int i = 0; i < 50; i++) fprintf(f, "line %d value %d %s\n", i, i * i - 7, i % 3 ? "x" : "yy");
  fclose(f);
  f = fopen(name, "r");
  char line[128];
  int n = 0, total = 0;
  while (fgets(line, sizeof line, f)) {
    int a, b;
    char s[8];
    if (sscanf(line, "line %d value %d %7s", &a, &b, s) == 3) total += a + b + (int)strlen(s);
    if (n % 10 == 0) printf("%s", line);
    n++;
  }
  printf("lines=%d total=%d\n", n, total);
  rewind(f);
  int a, b, sum = 0;
  char s[8];
  while (fscanf(f, "line %d value %d %7s\n", &a, &b, s) == 3) sum += b;
  printf("fscanf sum=%d\n", sum);
  fclose(f);
  f = fopen(name, "r+");
  fseek(f, 0, SEEK_SET);
  fputs("LINE", f);
  fclose(f);
  f = fopen(name, "r");
  fgets(line, sizeof line, f);
  printf("first: %s", line);
  fclose(f);
  remove(name);
  return 0;
}
