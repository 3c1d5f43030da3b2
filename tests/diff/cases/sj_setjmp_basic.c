/* setjmp/longjmp: return values, nested jumps, volatile locals preserved. */
#include <setjmp.h>
#include <stdio.h>

static jmp_buf env, env2;
static int depth;

static void thrower(int n) {
  depth++;
  if (n == 0) longjmp(env, depth);
  thrower(n - 1);
}

static void inner(void) { longjmp(env2, 0); /* 0 becomes 1 */ }

int main(void) {
  volatile int counter = 0;
  int r = setjmp(env);
  counter++;
  printf("setjmp returned %d counter %d\n", r, counter);
  if (counter < 4) {
    depth = 0;
    thrower(counter * 5);
  }
  int r2 = setjmp(env2);
  printf("r2=%d\n", r2);
  if (r2 == 0) inner();
  volatile double d = 1.5;
  if (!setjmp(env)) {
    d *= 4;
    longjmp(env, 77);
  }
  printf("d=%g\n", d);
  return 0;
}
