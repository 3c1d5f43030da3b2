/* Tagged unions, arrays of structs with mixed types, designated initialisers,
   compound literals, nested structs passed and returned by value. */
#include <stdio.h>

enum kind { K_INT, K_DBL, K_STR, K_PAIR };
struct val {
  enum kind k;
  union { long long i; double d; const char *s; struct { short a, b; } pair; } u;
};

static void show(struct val v) {
  switch (v.k) {
    case K_INT: printf("int %lld\n", v.u.i); break;
    case K_DBL: printf("dbl %.6f\n", v.u.d); break;
    case K_STR: printf("str %s\n", v.u.s); break;
    case K_PAIR: printf("pair %d %d\n", v.u.pair.a, v.u.pair.b); break;
  }
}

struct point { int x, y; };
struct rect { struct point lo, hi; };
static struct rect grow(struct rect r, int d) { r.lo.x -= d; r.lo.y -= d; r.hi.x += d; r.hi.y += d; return r; }
static int area(const struct rect *r) { return (r->hi.x - r->lo.x) * (r->hi.y - r->lo.y); }

int main(void) {
  struct val vs[] = {
      {.k = K_INT, .u.i = -1234567890123LL},
      {.k = K_DBL, .u.d = 2.718281828},
      {.k = K_STR, .u.s = "tagged"},
      {.k = K_PAIR, .u.pair = {-7, 300}},
  };
  for (unsigned i = 0; i < sizeof vs / sizeof vs[0]; i++) show(vs[i]);
  show((struct val){K_INT, {.i = 99}});
  struct rect r = {{1, 2}, {4, 6}};
  struct rect g = grow(r, 3);
  printf("area %d -> %d; g=(%d,%d)-(%d,%d)\n", area(&r), area(&g), g.lo.x, g.lo.y, g.hi.x, g.hi.y);
  int arr[10] = {[2] = 5, [7] = 9, [9] = -1};
  for (int i = 0; i < 10; i++) printf("%d ", arr[i]);
  printf("\n");
  struct point *pts = (struct point[]){{1, 1}, {2, 4}, {3, 9}};
  int s = 0;
  for (int i = 0; i < 3; i++) s += pts[i].x * pts[i].y;
  printf("s=%d\n", s);
  return 0;
}
