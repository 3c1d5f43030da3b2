/* Building text with sprintf into buffers: aligned tables, hex dumps, nested %s. */
#include <stdio.h>
#include <string.h>

int main(void) {
  char line[128], out[4096];
  int o = 0;
  const char *names[] = {"alpha", "beta", "gamma", "delta", "epsilon"};
  o += sprintf(out + o, "%-8s|%6s|%8s|%10s\n", "name", "n", "hex", "ratio");
  for (int i = 0; i < 5; i++) {
    int n = (i + 1) * 1234 - 2000;
    sprintf(line, "%-8s|%6d|%08x|%10.4f", names[i], n, (unsigned)n * 2654435761u, n / 7.0);
    o += sprintf(out + o, "%s\n", line);
  }
  for (int row = 0; row < 4; row++) {
    o += sprintf(out + o, "%04x:", row * 16);
    for (int c = 0; c < 16; c++) o += sprintf(out + o, " %02x", (row * 16 + c) * 37 & 255);
    o += sprintf(out + o, "\n");
  }
  fputs(out, stdout);
  printf("total %d chars, strlen %u\n", o, (unsigned)strlen(out));
  char a[32], b[64];
  snprintf(a, sizeof a, "<%s>", "inner");
  snprintf(b, sizeof b, "[%s|%s|%.2s]", a, a + 1, a);
  printf("%s\n", b);
  return 0;
}
