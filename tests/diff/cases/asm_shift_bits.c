/* Inline-asm sweep of shifter and bit instructions with ASTAT: ASHIFT/LSHIFT/ROT by
   register (32-bit, 16-bit halves, vector, saturating), immediate shifts, SIGNBITS,
   EXPADJ, ONES, EXTRACT/DEPOSIT, BITSET/BITCLR/BITTGL/BITTST, BXOR via CC. */
#include <stdio.h>

static unsigned rng = 0x9e3779b9u;
static unsigned next(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }

#define OP(name, insn)                                                              \
  static unsigned name(unsigned a, unsigned b, unsigned *as) {                      \
    unsigned r, z;                                                                  \
    __asm__ volatile("%1 = 0; ASTAT = %1;\n\t" insn "\n\t%2 = ASTAT;"              \
                     : "=&d"(r), "=&d"(z), "=&d"(*as)                               \
                     : "d"(a), "d"(b)                                               \
                     : "CC");                                                       \
    return r;                                                                       \
  }
/* %0 result, %3 a, %4 b */
OP(ashift32, "%0 = ASHIFT %3 BY %4.L;")
OP(ashift32s, "%0 = ASHIFT %3 BY %4.L (S);")
OP(lshift32, "%0 = LSHIFT %3 BY %4.L;")
OP(rot32, "%0 = %3; CC = %4 < 0; %0 = ROT %0 BY %4.L;")
OP(ashift16, "%0 = %3; %0.L = ASHIFT %3.H BY %4.L;")
OP(ashift16s, "%0 = %3; %0.H = ASHIFT %3.L BY %4.L (S);")
OP(lshift16, "%0 = %3; %0.L = LSHIFT %3.L BY %4.L;")
OP(ashiftv, "%0 = ASHIFT %3 BY %4.L (V);")
OP(ashiftvs, "%0 = ASHIFT %3 BY %4.L (V, S);")
OP(lshiftv, "%0 = LSHIFT %3 BY %4.L (V);")
OP(asr_imm, "%0 = %3 >>> 7;")
OP(lsl_imm_s, "%0 = %3 << 9 (S);")
OP(lsr_imm, "%0 = %3 >> 13;")
OP(asr_v, "%0 = %3 >>> 3 (V);")
OP(lsl_vs, "%0 = %3 << 5 (V, S);")
OP(signbits32, "%0 = %3; %0.L = SIGNBITS %3;")
OP(signbits16, "%0 = %3; %0.L = SIGNBITS %3.H;")
OP(signbitsa, "A0 = 0; A0.w = %3; A0.x = %4.L; %0 = %3; %0.L = SIGNBITS A0;")
OP(expadj32, "%0 = %3; %0.L = EXPADJ (%3, %4.L);")
OP(expadjv, "%0 = %3; %0.L = EXPADJ (%3, %4.L) (V);")
OP(ones, "%0 = %3; %0.L = ONES %3;")
OP(extract_z, "%0 = EXTRACT (%3, %4.L) (Z);")
OP(extract_x, "%0 = EXTRACT (%3, %4.L) (X);")
OP(deposit, "%0 = DEPOSIT (%3, %4);")
OP(deposit_x, "%0 = DEPOSIT (%3, %4) (X);")
OP(bitops, "%0 = %3; BITSET (%0, 3); BITCLR (%0, 30); BITTGL (%0, 17); CC = BITTST (%0, 5); %1 = CC; %0 = %0 + %1;")
OP(lshift_cc, "CC = BITTST (%4, 0); %0 = ROT %3 BY 1;")
OP(bxorshift, "A0 = 0; A0.w = %3; A0.x = %4.L; CC = %4 < 0; %0 = %4; %0.L = CC = BXORSHIFT (A0, %4);")
OP(bxor, "A0 = 0; A0.w = %3; %0 = %4; %0.L = CC = BXOR (A0, %4);")
OP(align8, "%0 = ALIGN8 (%3, %4);")
OP(align16, "%0 = ALIGN16 (%3, %4);")
OP(align24, "%0 = ALIGN24 (%3, %4);")
OP(pack, "%0 = PACK (%3.L, %4.H);")

typedef unsigned (*fn)(unsigned, unsigned, unsigned *);
static const struct { const char *n; fn f; int amt; } ops[] = {
    {"ashift32", ashift32, 1}, {"ashift32s", ashift32s, 1}, {"lshift32", lshift32, 1},
    {"rot32", rot32, 1}, {"ashift16", ashift16, 2}, {"ashift16s", ashift16s, 2},
    {"lshift16", lshift16, 2}, {"ashiftv", ashiftv, 2}, {"ashiftvs", ashiftvs, 2},
    {"lshiftv", lshiftv, 2}, {"asr_imm", asr_imm, 0}, {"lsl_imm_s", lsl_imm_s, 0},
    {"lsr_imm", lsr_imm, 0}, {"asr_v", asr_v, 0}, {"lsl_vs", lsl_vs, 0},
    {"signbits32", signbits32, 0}, {"signbits16", signbits16, 0}, {"signbitsa", signbitsa, 0},
    {"expadj32", expadj32, 0}, {"expadjv", expadjv, 0}, {"ones", ones, 0},
    {"extract_z", extract_z, 3}, {"extract_x", extract_x, 3}, {"deposit", deposit, 4},
    {"deposit_x", deposit_x, 4}, {"bitops", bitops, 0}, {"lshift_cc", lshift_cc, 0},
    {"bxorshift", bxorshift, 0}, {"bxor", bxor, 0}, {"align8", align8, 0},
    {"align16", align16, 0}, {"align24", align24, 0}, {"pack", pack, 0}};

static unsigned amount(int kind, unsigned b) {
  switch (kind) {
    case 1: return (unsigned)((int)(b % 64) - 32) & 0xffff;  /* -32..31 */
    case 2: return (unsigned)((int)(b % 32) - 16) & 0xffff;  /* -16..15 */
    case 3: return ((b >> 8) & 0x1f) << 8 | (b & 0x1f);       /* pos in 15:8, len in 4:0 */
    case 4: return (b & 0xffff0000u) | ((b >> 8) & 0x1f) << 8 | (b & 0x1f);
    default: return b;
  }
}

int main(void) {
  static const unsigned vals[] = {0, 1, 0xffffffffu, 0x80000000u, 0x7fffffffu, 0x00008000u,
                                  0x12345678u, 0xfedcba98u, 0x0000ffffu, 0xffff0000u};
  for (unsigned k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    unsigned h = 0, as;
    for (unsigned i = 0; i < 10; i++)
      for (unsigned j = 0; j < 10; j++) {
        unsigned b = amount(ops[k].amt, vals[j] * 2654435761u);
        unsigned r = ops[k].f(vals[i], b, &as);
        h = (h ^ r) * 16777619u ^ as;
        if (j == i) printf("%s %08x %08x -> %08x astat %08x\n", ops[k].n, vals[i], b, r, as);
      }
    for (int n = 0; n < 400; n++) {
      unsigned a = next(), b = amount(ops[k].amt, next());
      unsigned r = ops[k].f(a, b, &as);
      h = (h ^ r) * 16777619u ^ as;
    }
    printf("%s hash %08x\n", ops[k].n, h);
  }
  return 0;
}
