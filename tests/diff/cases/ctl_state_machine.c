/* A table-driven and a switch-driven state machine parsing a CSV-ish stream; goto loops. */
#include <stdio.h>

enum st { START, FIELD, QUOTED, QUOTE_IN_QUOTED, END };

int main(void) {
  const char *in = "name,age,\"quote, with comma\",x\n\"a \"\"b\"\" c\",42,,end\nlast,1,2,3\n";
  enum st s = START;
  int fields = 0, rows = 0, chars = 0;
  char buf[64];
  int bl = 0;
  for (const char *p = in;; p++) {
    char c = *p;
    switch (s) {
      case START:
      case FIELD:
        if (c == '"' && s == START) { s = QUOTED; break; }
        if (c == ',' || c == '\n' || !c) {
          buf[bl] = 0;
          printf("r%d f%d [%s]\n", rows, fields, buf);
          fields++, bl = 0;
          if (c == '\n') rows++, fields = 0;
          s = c ? START : END;
        } else buf[bl++] = c, chars++, s = FIELD;
        break;
      case QUOTED:
        if (c == '"') s = QUOTE_IN_QUOTED;
        else buf[bl++] = c, chars++;
        break;
      case QUOTE_IN_QUOTED:
        if (c == '"') { buf[bl++] = '"'; s = QUOTED; break; }
        s = FIELD;
        p--;
        break;
      case END: break;
    }
    if (s == END || !c) break;
  }
  printf("rows=%d chars=%d\n", rows, chars);
  int i = 0, evens = 0;
again:
  if (i % 2 == 0) evens++;
  if (++i < 25) goto again;
  printf("goto loop evens=%d\n", evens);
  return 0;
}
