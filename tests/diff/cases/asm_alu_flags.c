/* Inline-asm sweep of 32/16-bit ALU instructions and the ASTAT flags they leave:
   add/sub (NS and S), negate, abs, min, max, 16-bit half adds, with ASTAT cleared
   before each operation. Random and edge-value operands. */
#include <stdio.h>

static unsigned rng = 0x2545f491u;
static unsigned next(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }
static const unsigned edges[] = {0, 1, 0xffffffffu, 0x7fffffffu, 0x80000000u, 0x7fff, 0x8000,
                                 0xffff, 0x10000, 0xffff8000u, 0x00007fffu, 0x40000000u};

#define OP2(name, insn)                                                              \
  static void name(unsigned a, unsigned b, unsigned *r, unsigned *as) {              \
    unsigned t0, t1;                                                                 \
    __asm__ volatile("%2 = 0; ASTAT = %2;\n\t" insn "\n\t%3 = ASTAT;"              \
                     : "=&d"(t0), "+d"(b), "=&d"(t1), "=&d"(*as)                     \
                     : "d"(a)                                                        \
                     : "CC");                                                        \
    (void)t1;                                                                        \
    *r = t0;                                                                         \
  }

/* operands: %0 result, %1 b, %4 a */
OP2(op_add_ns, "%0 = %4 + %1 (NS);")
OP2(op_add_s, "%0 = %4 + %1 (S);")
OP2(op_sub_ns, "%0 = %4 - %1 (NS);")
OP2(op_sub_s, "%0 = %4 - %1 (S);")
OP2(op_neg_ns, "%0 = - %4 (NS);")
OP2(op_neg_s, "%0 = - %4 (S);")
OP2(op_abs, "%0 = ABS %4;")
OP2(op_min, "%0 = MIN (%4, %1);")
OP2(op_max, "%0 = MAX (%4, %1);")
OP2(op_add_ll_s, "%0.L = %4.L + %1.L (S);")
OP2(op_add_hh_ns, "%0.H = %4.H + %1.H (NS);")
OP2(op_sub_lh_s, "%0.L = %4.L - %1.H (S);")
OP2(op_sub_hl_ns, "%0.H = %4.H - %1.L (NS);")
OP2(op_add16, "%0 = %4 + %1;")
OP2(op_sub16, "%0 = %4 - %1;")
OP2(op_rnd12, "%0.L = %4 + %1 (RND12);")
OP2(op_rnd20, "%0.H = %4 - %1 (RND20);")
OP2(op_abs2x16, "%0 = ABS %4 (V);")
OP2(op_neg2x16, "%0 = - %4 (V);")
OP2(op_rnd, "%0.L = %4 (RND);")

typedef void (*opfn)(unsigned, unsigned, unsigned *, unsigned *);
static const struct { const char *name; opfn f; } ops[] = {
    {"add_ns", op_add_ns}, {"add_s", op_add_s}, {"sub_ns", op_sub_ns}, {"sub_s", op_sub_s},
    {"neg_ns", op_neg_ns}, {"neg_s", op_neg_s}, {"abs", op_abs}, {"min", op_min},
    {"max", op_max}, {"add_ll_s", op_add_ll_s}, {"add_hh_ns", op_add_hh_ns},
    {"sub_lh_s", op_sub_lh_s}, {"sub_hl_ns", op_sub_hl_ns}, {"add", op_add16},
    {"sub", op_sub16}, {"rnd12", op_rnd12}, {"rnd20", op_rnd20}, {"abs2x16", op_abs2x16},
    {"neg2x16", op_neg2x16}, {"rnd", op_rnd}};

int main(void) {
  const int ne = sizeof edges / sizeof edges[0];
  for (unsigned k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    unsigned h = 0, r, as;
    for (int i = 0; i < ne; i++)
      for (int j = 0; j < ne; j++) {
        ops[k].f(edges[i], edges[j], &r, &as);
        h = (h ^ r) * 16777619u ^ as;
        if (j == (i * 5) % ne) printf("%s %08x %08x -> %08x astat %08x\n", ops[k].name, edges[i], edges[j], r, as);
      }
    for (int n = 0; n < 300; n++) {
      unsigned a = next(), b = next();
      if (n & 1) a >>= (b & 31);
      ops[k].f(a, b, &r, &as);
      h = (h ^ r) * 16777619u ^ as;
    }
    printf("%s hash %08x\n", ops[k].name, h);
  }
  return 0;
}
