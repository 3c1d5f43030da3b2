/* Toolchain smoke test: stdio, malloc, soft float and 64-bit arithmetic on a
 * simulated BF537. Its output is checked by tests/firmware. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t fib(unsigned n) {
  uint64_t a = 0, b = 1;
  while (n--) {
    uint64_t t = a + b;
    a = b;
    b = t;
  }
  return a;
}

int main(int argc, char **argv) {
  volatile float x = 1.5f, y = 2.25f;
  volatile double z = 3.0;
  char *buf = malloc(64);
  if (!buf) return 2;
  strcpy(buf, "orgsim");
  printf("hello from %s on a simulated bf537\n", buf);
  printf("float %d double %d\n", (int)(x * y * 1000.0f), (int)(z / 7.0 * 1e6));
  printf("fib(80) = %llu\n", (unsigned long long)fib(80));
  printf("argc = %d, argv[0] ends in hello.elf: %s\n", argc,
         argc > 0 && strstr(argv[0], "hello.elf") ? "yes" : "no");
  free(buf);
  return 0;
}
