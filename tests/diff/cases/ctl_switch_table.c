/* Dense switch (jump table), sparse switch (compare tree), fallthrough, computed goto. */
#include <stdio.h>

static int dense(int x) {
  switch (x) {
    case 0: return 10;
    case 1: return 21;
    case 2: return 32;
    case 3: return 43;
    case 4:
    case 5: return 55;
    case 6: return 66;
    case 7: x += 100; /* fallthrough */
    case 8: return x * 2;
    case 9: return -9;
    case 10: return 1000;
    case 11: return 1111;
    case 12: return 12;
    default: return -1;
  }
}

static const char *sparse(unsigned x) {
  switch (x) {
    case 1: return "one";
    case 100: return "hundred";
    case 1000: return "thousand";
    case 65535: return "max16";
    case 0x80000000u: return "bit31";
    case 7777777: return "sevens";
    default: return "other";
  }
}

static int interp(const unsigned char *code) {
  static void *labels[] = {&&op_push, &&op_add, &&op_mul, &&op_halt};
  int stack[16], sp = 0;
  const unsigned char *pc = code;
#define NEXT goto *labels[*pc++]
  NEXT;
op_push: stack[sp++] = *pc++; NEXT;
op_add: sp--; stack[sp - 1] += stack[sp]; NEXT;
op_mul: sp--; stack[sp - 1] *= stack[sp]; NEXT;
op_halt: return stack[sp - 1];
}

int main(void) {
  for (volatile int i = -2; i < 15; i++) printf("dense(%d)=%d\n", i, dense(i));
  unsigned vals[] = {0, 1, 100, 1000, 65535, 0x80000000u, 7777777, 42};
  for (int i = 0; i < 8; i++) printf("sparse(%u)=%s\n", vals[i], sparse(vals[i]));
  const unsigned char prog[] = {0, 6, 0, 7, 2, 0, 8, 1, 3};
  printf("computed goto: %d\n", interp(prog));
  return 0;
}
