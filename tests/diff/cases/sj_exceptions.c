/* An exception-handling pattern on setjmp/longjmp: try/catch with a handler stack. */
#include <setjmp.h>
#include <stdio.h>
#include <string.h>

static jmp_buf *handlers[8];
static int nh;

#define TRY(buf) (handlers[nh++] = &(buf), setjmp(buf))
#define END_TRY() (nh--)
static void throw_(int code) { longjmp(*handlers[--nh], code); }

static int parse_digit(char c) {
  if (c < '0' || c > '9') throw_(100 + c);
  return c - '0';
}

static int parse(const char *s) {
  int v = 0;
  for (; *s; s++) v = v * 10 + parse_digit(*s);
  return v;
}

int main(void) {
  const char *inputs[] = {"123", "45x6", "", "9999", "7?"};
  for (volatile int i = 0; i < 5; i++) {
    jmp_buf b;
    int code = TRY(b);
    if (code == 0) {
      int v = parse(inputs[i]);
      END_TRY();
      printf("'%s' -> %d\n", inputs[i], v);
    } else {
      printf("'%s' threw %d (depth %d)\n", inputs[i], code, nh);
    }
  }
  jmp_buf outer, inner;
  int c1 = TRY(outer);
  if (!c1) {
    int c2 = TRY(inner);
    if (!c2) throw_(1);
    printf("inner caught %d, rethrow\n", c2);
    throw_(c2 + 1);
  } else {
    printf("outer caught %d\n", c1);
  }
  return 0;
}
