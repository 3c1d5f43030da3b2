/* Struct layout/alignment, struct copy and return by value, unions for type punning. */
#include <stddef.h>
#include <stdio.h>
#include <string.h>

struct s1 { char a; short b; char c; int d; char e; };
struct s2 { double x, y; int tag; };
struct big { int v[20]; };

static struct s2 mk(double x, double y, int t) { struct s2 r = {x, y, t}; return r; }
static struct big twice(struct big b) { for (int i = 0; i < 20; i++) b.v[i] *= 2; return b; }

union pun { float f; unsigned u; unsigned char b[4]; short h[2]; };

int main(void) {
  printf("s1 size=%u off b=%u c=%u d=%u e=%u\n", (unsigned)sizeof(struct s1),
         (unsigned)offsetof(struct s1, b), (unsigned)offsetof(struct s1, c),
         (unsigned)offsetof(struct s1, d), (unsigned)offsetof(struct s1, e));
  printf("s2 size=%u big=%u align(double)=%u align(ll)=%u\n", (unsigned)sizeof(struct s2),
         (unsigned)sizeof(struct big), (unsigned)__alignof__(double),
         (unsigned)__alignof__(long long));
  struct s2 a = mk(1.5, -2.25, 7), b = a;
  b.tag++;
  printf("%g %g %d %d\n", b.x, b.y, b.tag, a.tag);
  struct big g;
  for (int i = 0; i < 20; i++) g.v[i] = i * i;
  struct big h = twice(g);
  printf("big %d %d %d %d\n", g.v[19], h.v[19], h.v[3], memcmp(&g, &h, sizeof g) != 0);
  union pun p;
  p.f = -1.0f;
  printf("pun %08x %02x%02x%02x%02x %d %d\n", p.u, p.b[0], p.b[1], p.b[2], p.b[3], p.h[0], p.h[1]);
  p.u = 0x40490fdbu;
  printf("pi=%.7f\n", (double)p.f);
  struct s1 arr[3] = {{1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}};
  arr[2] = arr[0];
  arr[2].d += arr[1].d;
  printf("arr %d %d %d\n", arr[2].a, arr[2].d, arr[2].e);
  return 0;
}
