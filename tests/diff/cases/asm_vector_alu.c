/* Inline-asm sweep of dual-16-bit and quad ALU operations with ASTAT: +|+, +|-, -|+,
   -|- (with S, CO, ASR, ASL), quad +|+ / -|-, 32-bit dual add/sub, vector MIN/MAX/ABS,
   CC compares and moves, sign/zero extension, and RND12/RND20 add/sub. */
#include <stdio.h>

static unsigned rng = 0xdeadbeefu;
static unsigned next(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }

#define OP(name, insn)                                                              \
  static unsigned name(unsigned a, unsigned b, unsigned *r2, unsigned *as) {        \
    unsigned r, z, s;                                                               \
    __asm__ volatile("%1 = 0; ASTAT = %1;\n\t" insn "\n\t%3 = ASTAT;"              \
                     : "=&d"(r), "=&d"(z), "=&d"(s), "=&d"(*as)                     \
                     : "d"(a), "d"(b)                                               \
                     : "CC");                                                       \
    *r2 = s;                                                                        \
    return r;                                                                       \
  }
/* %0 and %2 results, %1 zero/temporary, %4 a, %5 b */
OP(addadd, "%0 = %4 +|+ %5; %2 = 0;")
OP(addsub_s, "%0 = %4 +|- %5 (S); %2 = 0;")
OP(subadd_co, "%0 = %4 -|+ %5 (CO); %2 = 0;")
OP(subsub_sco, "%0 = %4 -|- %5 (SCO); %2 = 0;")
OP(addadd_asr, "%0 = %4 +|+ %5, %2 = %4 -|- %5 (ASR);")
OP(subsub_asl, "%0 = %4 +|- %5, %2 = %4 -|+ %5 (ASL);")
OP(addsub_s_asr, "%0 = %4 +|- %5, %2 = %4 -|+ %5 (S, ASR);")
OP(quad, "%0 = %4 +|+ %5, %2 = %4 -|- %5;")
OP(quad_s_asl, "%0 = %4 +|- %5, %2 = %4 -|+ %5 (S, ASL);")
OP(quad_co, "%0 = %4 +|+ %5, %2 = %4 -|- %5 (CO);")
OP(dual32, "%0 = %4 + %5, %2 = %4 - %5;")
OP(dual32_s, "%0 = %4 + %5, %2 = %4 - %5 (S);")
OP(minv, "%0 = MIN (%4, %5) (V); %2 = 0;")
OP(maxv, "%0 = MAX (%4, %5) (V); %2 = 0;")
OP(absv, "%0 = ABS %4 (V); %2 = ABS %5;")
OP(rnd_add, "%0.L = %4 + %5 (RND12); %0.H = %4 - %5 (RND20); %2 = 0;")
OP(sat_rnd, "%0.L = %4 (RND); %0.H = %5 (RND); %2 = 0;")
OP(cc_lt, "CC = %4 < %5; %0 = CC; CC = %4 <= %5; %2 = CC;")
OP(cc_ult, "CC = %4 < %5 (IU); %0 = CC; CC = %4 <= %5 (IU); %2 = CC;")
OP(cc_eq, "CC = %4 == %5; %0 = CC; CC = %4 == -3; %2 = CC;")
OP(cc_imm, "CC = %4 < 3; %0 = CC; CC = %4 <= 4 (IU); %2 = CC;")
OP(cc_acc, "A0 = %4; A1 = %5; CC = A0 < A1; %0 = CC; CC = A0 <= A1; %2 = CC;")
OP(cc_mov, "%0 = %4; %2 = %5; CC = %4 < %5; IF CC %0 = %5; IF !CC %2 = %4;")
OP(cc_ops, "CC = %4 < %5; CC = !CC; %0 = CC; %1 = %5; CC = %1; %2 = ASTAT;")
OP(sign_ext, "%0 = %4.L (X); %2 = %5.L (Z);")
OP(byte_ext, "%0 = %4.B (X); %2 = %5.B (Z);")
OP(neg_cc, "%0 = -%4; CC = AZ; %2 = CC; %1 = CC; %2 = %2 + %1;")
OP(add_imm, "%0 = %4; %0 += -64; %2 = %5; %2 += 63;")
OP(disalign, "%0 = %4; %2 = %5; %0 = ALIGN8 (%2, %0);")

typedef unsigned (*fn)(unsigned, unsigned, unsigned *, unsigned *);
static const struct { const char *n; fn f; } ops[] = {
    {"addadd", addadd}, {"addsub_s", addsub_s}, {"subadd_co", subadd_co},
    {"subsub_sco", subsub_sco}, {"addadd_asr", addadd_asr}, {"subsub_asl", subsub_asl},
    {"addsub_s_asr", addsub_s_asr}, {"quad", quad}, {"quad_s_asl", quad_s_asl},
    {"quad_co", quad_co}, {"dual32", dual32}, {"dual32_s", dual32_s}, {"minv", minv},
    {"maxv", maxv}, {"absv", absv}, {"rnd_add", rnd_add}, {"sat_rnd", sat_rnd},
    {"cc_lt", cc_lt}, {"cc_ult", cc_ult}, {"cc_eq", cc_eq}, {"cc_imm", cc_imm},
    {"cc_acc", cc_acc}, {"cc_mov", cc_mov}, {"cc_ops", cc_ops}, {"sign_ext", sign_ext},
    {"byte_ext", byte_ext}, {"neg_cc", neg_cc}, {"add_imm", add_imm},
    {"disalign", disalign}};

int main(void) {
  static const unsigned vals[] = {0, 1, 0xffffffffu, 0x80008000u, 0x7fff7fffu, 0x80007fffu,
                                  0x7fff8000u, 0x00010001u, 0xfffdfffdu, 0x40004000u, 0x12345678u};
  const int nv = sizeof vals / sizeof vals[0];
  for (unsigned k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    unsigned h = 0, r2, as;
    for (int i = 0; i < nv; i++)
      for (int j = 0; j < nv; j++) {
        unsigned r = ops[k].f(vals[i], vals[j], &r2, &as);
        h = ((h ^ r) * 16777619u ^ r2) * 31 + as;
        if (j == (i * 4) % nv)
          printf("%s %08x %08x -> %08x %08x astat %08x\n", ops[k].n, vals[i], vals[j], r, r2, as);
      }
    for (int n = 0; n < 300; n++) {
      unsigned a = next(), b = next();
      unsigned r = ops[k].f(a, b, &r2, &as);
      h = ((h ^ r) * 16777619u ^ r2) * 31 + as;
    }
    printf("%s hash %08x\n", ops[k].n, h);
  }
  return 0;
}
