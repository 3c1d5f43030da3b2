/* Inline-asm sweep of the video/byte instructions: BYTEOP1P/2P/3P/16P/16M with their
   (T)/(R)/(RNDL)/(TH)/(LO)/(HI) options and I0/I1 byte alignment, BYTEPACK,
   BYTEUNPACK, SAA (sum of absolute differences into A0/A1), the A1.L + A1.H reduction,
   and DISALGNEXCPT misaligned loads. */
#include <stdio.h>

static unsigned rng = 0x0badf00du;
static unsigned next(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }

struct io { unsigned in[4], i0, i1, out[2], as, a0w, a1w; };

#define BOP(name, insn)                                                                  \
  static void name(struct io *p) {                                                       \
    __asm__ volatile(                                                                    \
        "R0 = [%0]; R1 = [%0 + 4]; R2 = [%0 + 8]; R3 = [%0 + 12];\n\t"                   \
        "R4 = [%0 + 16]; I0 = R4; R4 = [%0 + 20]; I1 = R4;\n\t"                          \
        "R4 = 0; R5 = 0; ASTAT = R4; A0 = R2; A1 = R3;\n\t" insn                          \
        "\n\t[%0 + 24] = R4; [%0 + 28] = R5; R4 = ASTAT; [%0 + 32] = R4;"                 \
        "\n\tR4 = A0.w; [%0 + 36] = R4; R4 = A1.w; [%0 + 40] = R4;"                       \
        :                                                                                \
        : "a"(p)                                                                         \
        : "R0", "R1", "R2", "R3", "R4", "R5", "I0", "I1", "A0", "A1", "CC", "memory");   \
  }

BOP(op1p, "R4 = BYTEOP1P (R1:0, R3:2);")
BOP(op1p_t, "R4 = BYTEOP1P (R1:0, R3:2) (T);")
BOP(op1p_tr, "R4 = BYTEOP1P (R1:0, R3:2) (T, R); R5 = BYTEOP1P (R1:0, R3:2) (R);")
BOP(op2p_rndl, "R4 = BYTEOP2P (R1:0, R3:2) (RNDL); R5 = BYTEOP2P (R1:0, R3:2) (RNDH);")
BOP(op2p_t, "R4 = BYTEOP2P (R1:0, R3:2) (TL); R5 = BYTEOP2P (R1:0, R3:2) (TH, R);")
BOP(op2p_r, "R4 = BYTEOP2P (R1:0, R3:2) (RNDL, R); R5 = BYTEOP2P (R1:0, R3:2) (TL, R);")
BOP(op3p, "R4 = BYTEOP3P (R1:0, R3:2) (LO); R5 = BYTEOP3P (R1:0, R3:2) (HI);")
BOP(op3p_r, "R4 = BYTEOP3P (R1:0, R3:2) (LO, R); R5 = BYTEOP3P (R1:0, R3:2) (HI, R);")
BOP(op16p, "(R4, R5) = BYTEOP16P (R1:0, R3:2);")
BOP(op16p_r, "(R4, R5) = BYTEOP16P (R1:0, R3:2) (R);")
BOP(op16m, "(R4, R5) = BYTEOP16M (R1:0, R3:2);")
BOP(op16m_r, "(R4, R5) = BYTEOP16M (R1:0, R3:2) (R);")
BOP(pack, "R4 = BYTEPACK (R0, R1); R5 = BYTEPACK (R2, R3);")
BOP(unpack, "(R4, R5) = BYTEUNPACK R1:0;")
BOP(unpack_r, "(R4, R5) = BYTEUNPACK R3:2 (R);")
BOP(saa, "A0 = 0; A1 = 0; SAA (R1:0, R3:2); R4 = A1.L + A1.H, R5 = A0.L + A0.H;")
BOP(saa_r, "SAA (R1:0, R3:2) (R); SAA (R1:0, R3:2); R4 = A1.L + A1.H, R5 = A0.L + A0.H;")
BOP(saa_sat, "R4 = -1; A0 = R4; A1 = R4; A0.x = R5.L; SAA (R1:0, R3:2); R4 = A0.w; R5 = A1.w;")
BOP(disalign, "DISALGNEXCPT || R4 = [I0++] || R5 = [I1++]; R0 = I0; R1 = I1; R4 = R4 + R0; R5 = R5 ^ R1;")
BOP(disalign2, "DISALGNEXCPT || R2 = [I0] || R3 = [I1]; R4 = ALIGN16 (R3, R2); R5 = ALIGN24 (R2, R3);")

static unsigned char mem[64] __attribute__((aligned(4)));

typedef void (*fn)(struct io *);
static const struct { const char *n; fn f; int usemem; } ops[] = {
    {"op1p", op1p, 0}, {"op1p_t", op1p_t, 0}, {"op1p_tr", op1p_tr, 0},
    {"op2p_rndl", op2p_rndl, 0}, {"op2p_t", op2p_t, 0}, {"op2p_r", op2p_r, 0},
    {"op3p", op3p, 0}, {"op3p_r", op3p_r, 0}, {"op16p", op16p, 0}, {"op16p_r", op16p_r, 0},
    {"op16m", op16m, 0}, {"op16m_r", op16m_r, 0}, {"pack", pack, 0}, {"unpack", unpack, 0},
    {"unpack_r", unpack_r, 0}, {"saa", saa, 0}, {"saa_r", saa_r, 0}, {"saa_sat", saa_sat, 0},
    {"disalign", disalign, 1}, {"disalign2", disalign2, 1}};

int main(void) {
  for (int i = 0; i < 64; i++) mem[i] = (unsigned char)(i * 29 + 3);
  for (unsigned k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    unsigned h = 0;
    for (int n = 0; n < 256; n++) {
      struct io io;
      for (int w = 0; w < 4; w++) io.in[w] = n < 16 ? (n & 1 ? 0xffffffffu : 0) ^ (n * 0x01010101u) : next();
      unsigned o0 = n & 3, o1 = (n >> 2) & 3;
      io.i0 = ops[k].usemem ? (unsigned)(mem + 8 + (n % 24)) : o0 + (next() & ~3u);
      io.i1 = ops[k].usemem ? (unsigned)(mem + 30 + (n % 17)) : o1 + (next() & ~3u);
      ops[k].f(&io);
      if (ops[k].usemem) io.out[0] -= (unsigned)mem, io.out[1] ^= (unsigned)mem;
      h = ((h ^ io.out[0]) * 16777619u ^ io.out[1]) * 31 + (io.as ^ io.a0w ^ (io.a1w << 1));
      if (n % 37 == 0)
        printf("%s %08x %08x %08x %08x a%u%u -> %08x %08x astat %08x a0 %08x a1 %08x\n", ops[k].n,
               io.in[0], io.in[1], io.in[2], io.in[3], io.i0 & 3, io.i1 & 3, io.out[0], io.out[1],
               io.as, io.a0w, io.a1w);
    }
    printf("%s hash %08x\n", ops[k].n, h);
  }
  return 0;
}
