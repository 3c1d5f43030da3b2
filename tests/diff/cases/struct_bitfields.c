/* Bitfields: signed/unsigned, crossing byte boundaries, packed structs, read-modify-write. */
#include <stdio.h>
#include <string.h>

struct flags {
  unsigned a : 1;
  unsigned b : 3;
  signed c : 5;
  unsigned d : 7;
  signed e : 12;
  unsigned f : 4;
};

struct __attribute__((packed)) pk {
  char c;
  int i;
  short s;
  long long ll;
};

struct hw_reg {
  unsigned enable : 1, mode : 2, : 5, divisor : 8, count : 16;
};

int main(void) {
  struct flags f;
  memset(&f, 0, sizeof f);
  printf("sizeof flags=%u pk=%u hw=%u\n", (unsigned)sizeof f, (unsigned)sizeof(struct pk),
         (unsigned)sizeof(struct hw_reg));
  for (int i = 0; i < 40; i++) {
    f.a = i; f.b = i * 3; f.c = i - 20; f.d = i * 5; f.e = i * 150 - 2048; f.f = ~i;
    unsigned raw;
    memcpy(&raw, &f, 4);
    printf("%d: %u %u %d %u %d %u raw=%08x\n", i, f.a, f.b, f.c, f.d, f.e, f.f, raw);
  }
  f.c = 15; f.c++;
  printf("c wrapped=%d\n", f.c);
  volatile struct pk p = {1, 0x12345678, -2, 0x1122334455667788LL};
  p.i += 1; p.s *= 3; p.ll ^= 0xff;
  printf("pk %d %x %d %llx\n", p.c, p.i, p.s, (unsigned long long)p.ll);
  union { struct hw_reg r; unsigned u; } hw = {.u = 0};
  hw.r.enable = 1; hw.r.mode = 2; hw.r.divisor = 0xab; hw.r.count = 0xbeef;
  printf("hw=%08x\n", hw.u);
  hw.u = 0xffffffffu;
  printf("fields %u %u %u %u\n", hw.r.enable, hw.r.mode, hw.r.divisor, hw.r.count);
  return 0;
}
