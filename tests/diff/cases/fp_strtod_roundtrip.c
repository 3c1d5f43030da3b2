/* Decimal <-> binary round trips: %.17g/%.9g printing then strtod/strtof parsing. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void) {
  uint64_t x = 0x3ff0000000000001ULL;
  int bad = 0;
  for (int i = 0; i < 60; i++) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    uint64_t b = (x >> 2) & 0x7fefffffffffffffULL;
    double d;
    memcpy(&d, &b, 8);
    char buf[40];
    snprintf(buf, sizeof buf, "%.17g", d);
    double e = strtod(buf, NULL);
    uint64_t be;
    memcpy(&be, &e, 8);
    if (be != b) bad++;
    if (i % 6 == 0) printf("%016llx %s\n", (unsigned long long)b, buf);
  }
  printf("double mismatches=%d\n", bad);
  bad = 0;
  uint32_t y = 12345;
  for (int i = 0; i < 60; i++) {
    y = y * 1664525u + 1013904223u;
    uint32_t b = y & 0x7f7fffffu;
    float f;
    memcpy(&f, &b, 4);
    char buf[40];
    snprintf(buf, sizeof buf, "%.9g", (double)f);
    float g = strtof(buf, NULL);
    uint32_t bg;
    memcpy(&bg, &g, 4);
    if (bg != b) bad++;
    if (i % 10 == 0) printf("%08x %s\n", b, buf);
  }
  printf("float mismatches=%d\n", bad);
  return 0;
}
