/* Function pointers: tables, callbacks, returning function pointers, qsort comparators. */
#include <stdio.h>

typedef int (*binop)(int, int);
static int add(int a, int b) { return a + b; }
static int sub(int a, int b) { return a - b; }
static int mul(int a, int b) { return a * b; }
static int divi(int a, int b) { return b ? a / b : 0; }
static int maxi(int a, int b) { return a > b ? a : b; }

static binop table[] = {add, sub, mul, divi, maxi};
static const char *names[] = {"add", "sub", "mul", "div", "max"};

static binop pick(int i) { return table[i % 5]; }
static int fold(const int *v, int n, binop f, int init) {
  for (int i = 0; i < n; i++) init = f(init, v[i]);
  return init;
}

struct shape {
  const char *name;
  int (*area)(const struct shape *);
  int w, h;
};
static int rect_area(const struct shape *s) { return s->w * s->h; }
static int tri_area(const struct shape *s) { return s->w * s->h / 2; }

int main(void) {
  int v[] = {3, 1, 4, 1, 5, 9, 2, 6};
  for (int i = 0; i < 5; i++) printf("%s fold=%d pick=%d\n", names[i], fold(v, 8, table[i], 1), pick(i + 5)(20, 4));
  struct shape sh[] = {{"rect", rect_area, 3, 4}, {"tri", tri_area, 5, 6}, {"sq", rect_area, 7, 7}};
  for (int i = 0; i < 3; i++) printf("%s area %d\n", sh[i].name, sh[i].area(&sh[i]));
  volatile binop vp = mul;
  printf("volatile fp %d\n", vp(6, 7));
  int (*arr2[2][2])(int, int) = {{add, sub}, {mul, maxi}};
  int acc = 0;
  for (int i = 0; i < 2; i++) for (int j = 0; j < 2; j++) acc = acc * 10 + arr2[i][j](i + 2, j + 1);
  printf("acc=%d\n", acc);
  return 0;
}
