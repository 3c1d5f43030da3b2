/* Inline-asm test of the address generators: circular buffers (I/B/L/M registers)
   with post-modify by M registers and immediates, forward and backward wrap, I += M
   (BREV) bit-reversed addressing, pointer post-increment/decrement loads of bytes and
   halves (sign/zero-extended), pre-decrement stores, and indexed P-register forms. */
#include <stdio.h>

static short buf[16] __attribute__((aligned(4)));
static unsigned char bytes[32] __attribute__((aligned(4)));

static unsigned circ_walk(int len_bytes, int step_bytes, int n, int start) {
  unsigned h = 0, v, idx;
  for (int k = 0; k < n; k++) {
    /* Each call re-establishes the circular registers from the saved index. */
    __asm__ volatile("B0 = %2; L0 = %3; M0 = %4; I0 = %5;\n\t"
                     "%0 = 0; %0.L = W[I0]; I0 += M0; %1 = I0; L0 = 0;"
                     : "=&d"(v), "=&d"(idx)
                     : "d"(buf), "d"(len_bytes), "d"(step_bytes), "d"((char *)buf + start)
                     : "I0", "B0", "L0", "M0");
    start = (int)(idx - (unsigned)buf);
    h = h * 31 + (v & 0xffff) + (unsigned)start * 7;
  }
  return h;
}

static unsigned circ_loads(int len_bytes, int n) {
  unsigned h = 0, v, last = 0;
  for (int k = 0; k < n; k++) {
    __asm__ volatile("B1 = %1; L1 = %2; I1 = %3;\n\t"
                     "R0 = 0; R1 = 0; R0.L = W[I1++]; R1.H = W[I1--]; R0 = R0 + R1; I1 -= 2; I1 -= 4;\n\t"
                     "%0 = R0; R0 = I1; [%4] = R0; L1 = 0;"
                     : "=&d"(v)
                     : "d"(buf), "d"(len_bytes), "d"((char *)buf + (k * 6) % len_bytes), "a"(&last)
                     : "I1", "B1", "L1", "R0", "R1", "memory");
    h = h * 33 + v + ((last - (unsigned)buf) & 0xff);
  }
  return h;
}

static unsigned brev(int n) {
  unsigned h = 0, v;
  unsigned idx = 0;
  for (int k = 0; k < n; k++) {
    __asm__ volatile("I2 = %1; M2 = %2; I2 += M2 (BREV); %0 = I2;" : "=d"(v) : "d"(idx), "d"(8) : "I2", "M2");
    idx = v;
    h = h * 17 + v;
  }
  return h;
}

static unsigned ptr_ops(void) {
  unsigned r[8];
  unsigned char *p = bytes + 4;
  __asm__ volatile(
      "P0 = %1; P1 = %2;\n\t"
      "R0 = B[P0++] (X); R1 = B[P0--] (Z); R2 = W[P0 + 2] (X);\n\t"
      "P0 += 1; R3 = B[P0] (X); P0 = P1;\n\t"
      "R4 = W[P0++] (Z); R5 = W[P0--] (X); R6 = [P0 + 4];\n\t"
      "P0 = P1; P0 += 16; R7 = 0x5a5a (Z); P0 += -4; [P0] = R7; R7 = [P0 + 4];\n\t"
      "P2 = 4; P0 = P0 + (P2 << 1); W[P0] = R1.L; P0 = P1; R7 = R7 + R0;\n\t"
      "[%0] = R0; [%0 + 4] = R1; [%0 + 8] = R2; [%0 + 12] = R3;\n\t"
      "[%0 + 16] = R4; [%0 + 20] = R5; [%0 + 24] = R6; [%0 + 28] = R7;"
      :
      : "a"(r), "a"(p), "a"(bytes + 8)
      : "P0", "P1", "P2", "R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7", "memory");
  unsigned h = 0;
  for (int i = 0; i < 8; i++) printf("%08x ", r[i]), h = h * 31 + r[i];
  printf("\n");
  for (int i = 0; i < 32; i++) h = h * 3 + bytes[i];
  return h;
}

int main(void) {
  for (int i = 0; i < 16; i++) buf[i] = (short)(i * 1111 - 8000);
  for (int i = 0; i < 32; i++) bytes[i] = (unsigned char)(0x80 + i * 9);
  int lens[] = {2, 6, 10, 16, 32};
  int steps[] = {2, 4, 6, -2, -4, 8, 30, -30};
  for (int a = 0; a < 5; a++)
    for (int b = 0; b < 8; b++) {
      if (steps[b] >= lens[a] || -steps[b] >= lens[a]) continue;
      printf("circ len %d step %d: %08x\n", lens[a], steps[b], circ_walk(lens[a], steps[b], 20, 0));
    }
  printf("circ loads %08x %08x\n", circ_loads(12, 20), circ_loads(32, 20));
  printf("brev %08x\n", brev(16));
  printf("ptr ops %08x\n", ptr_ops());
  return 0;
}
