/* Inline-asm sweep of the multiplier/accumulator: 16x16 multiplies into data
   registers and accumulators with every option flag (FU, IS, IU, T, S2RND, ISS2, IH,
   M), accumulate/subtract, extraction with rounding and saturation, 32-bit multiply,
   and the resulting ASTAT (AV0/AV1/V and sticky bits). */
#include <stdio.h>

static unsigned rng = 0x1234567u;
static unsigned next(void) { rng ^= rng << 13; rng ^= rng >> 17; rng ^= rng << 5; return rng; }

struct out { unsigned r, a0w, a0x, a1w, a1x, as; };

/* "Rx = A1 + A0, Ry = A1 - A0" leaves V/VS/V_COPY undefined in the GNU simulator
   (it reads an uninitialised overflow flag when neither result saturates), so those
   bits are masked for that operation. */
static void acc_x_add(unsigned, unsigned, unsigned, struct out *);

#define OP(name, insn)                                                                   \
  static void name(unsigned a, unsigned b, unsigned c, struct out *o) {                  \
    unsigned r = c, z;                                                                   \
    __asm__ volatile("%1 = 0; ASTAT = %1; A0 = %3; A1 = %3; A1.x = %1.L; A0.x = %3.L;\n\t" \
                     insn                                                                \
                     "\n\t%1 = ASTAT; [%5 + 20] = %1; %1 = A0.w; [%5 + 4] = %1;"          \
                     "\n\t%1 = A0.x; [%5 + 8] = %1; %1 = A1.w; [%5 + 12] = %1;"           \
                     "\n\t%1 = A1.x; [%5 + 16] = %1;"                                    \
                     : "+d"(r), "=&d"(z)                                                 \
                     : "d"(a), "d"(c), "d"(b), "a"(o)                                    \
                     : "CC", "A0", "A1", "memory");                                      \
    o->r = r, o->a0x &= 0xff, o->a1x &= 0xff;                                            \
    if (name == acc_x_add) o->as &= ~0x03000008u;                                        \
  }
/* %0 result (pre-set to c), %2 a, %3 c, %4 b; %1 is free as a temporary */
OP(mul_ll, "%0.L = %2.L * %4.L;")
OP(mul_hh_fu, "%0.H = %2.H * %4.H (FU);")
OP(mul_lh_is, "%0.L = %2.L * %4.H (IS);")
OP(mul_hl_iu, "%0.H = %2.H * %4.L (IU);")
OP(mul_t, "%0.L = %2.L * %4.L (T);")
OP(mul_s2rnd, "%0.H = %2.H * %4.L (S2RND);")
OP(mul_iss2, "%0.L = %2.L * %4.H (ISS2);")
OP(mul_ih, "%0.L = %2.L * %4.L (IH);")
OP(mul32_dreg, "%0 = %2.L * %4.H;")
OP(mul32_fu, "%0 = %2.H * %4.H (FU);")
OP(mul32_is, "%0 = %2.L * %4.L (IS);")
OP(mul32_iss2, "%0 = %2.H * %4.L (ISS2);")
OP(mac_a0, "A0 += %2.L * %4.L;")
OP(msu_a0, "A0 -= %2.H * %4.H;")
OP(mac_a1_fu, "A1 += %2.H * %4.L (FU);")
OP(mac_a1_is, "A1 += %2.L * %4.H (IS);")
OP(mac_w32, "A1 += %2.H * %4.H (W32);")
OP(mac_m, "A1 += %2.H * %4.L (M), A0 += %2.L * %4.L;")
OP(mac_m_is, "A1 -= %2.H * %4.L (M, IS);")
OP(mac_extract, "%0.L = (A0 += %2.L * %4.H);")
OP(mac_extract_t, "%0.H = (A1 += %2.H * %4.H) (T);")
OP(mac_extract_is, "%0.L = (A0 -= %2.L * %4.L) (IS);")
OP(mac_extract32, "%0 = (A0 += %2.L * %4.L);")
OP(mac_pair, "%0.H = (A1 += %2.H * %4.H), %0.L = (A0 += %2.L * %4.L);")
OP(mac_pair_s2rnd, "%0.H = (A1 -= %2.H * %4.L), %0.L = (A0 += %2.L * %4.H) (S2RND);")
OP(mac_pair_fu, "%0.H = (A1 += %2.H * %4.H), %0.L = (A0 += %2.L * %4.L) (FU);")
OP(acc_move, "A0 += A1; %0 = A0;")
OP(acc_sub, "A0 -= A1 (W32); %0.L = A0 (IS);")
OP(acc_neg_abs, "A0 = -A0; A1 = ABS A1;")
OP(acc_sat, "A0 = A0 (S); A1 = A1 (S);")
OP(acc_shift, "A0 = A0 >>> 5; A1 = A1 << 3;")
OP(acc_ashift, "A0 = ASHIFT A0 BY %4.L; A1 = LSHIFT A1 BY %2.L;")
OP(acc_rnd, "%0.L = A0 (S2RND); %0.H = A1 (FU);")
OP(acc_x_add, "%0 = A1 + A0, %1 = A1 - A0 (S); %0 = %0 + %1;")
OP(acc_hl, "%0.H = A1, %0.L = A0 (IU);")
OP(mul32, "%0 *= %2;")
OP(mulv, "%0.H = %2.H * %4.H, %0.L = %2.L * %4.L;")
OP(mulv_is, "%0.H = %2.H * %4.L, %0.L = %2.L * %4.H (IS);")

typedef void (*fn)(unsigned, unsigned, unsigned, struct out *);
static const struct { const char *n; fn f; } ops[] = {
    {"mul_ll", mul_ll}, {"mul_hh_fu", mul_hh_fu}, {"mul_lh_is", mul_lh_is},
    {"mul_hl_iu", mul_hl_iu}, {"mul_t", mul_t}, {"mul_s2rnd", mul_s2rnd},
    {"mul_iss2", mul_iss2}, {"mul_ih", mul_ih}, {"mul32_dreg", mul32_dreg},
    {"mul32_fu", mul32_fu}, {"mul32_is", mul32_is}, {"mul32_iss2", mul32_iss2},
    {"mac_a0", mac_a0}, {"msu_a0", msu_a0}, {"mac_a1_fu", mac_a1_fu}, {"mac_a1_is", mac_a1_is},
    {"mac_w32", mac_w32}, {"mac_m", mac_m}, {"mac_m_is", mac_m_is},
    {"mac_extract", mac_extract}, {"mac_extract_t", mac_extract_t},
    {"mac_extract_is", mac_extract_is}, {"mac_extract32", mac_extract32},
    {"mac_pair", mac_pair}, {"mac_pair_s2rnd", mac_pair_s2rnd}, {"mac_pair_fu", mac_pair_fu},
    {"acc_move", acc_move}, {"acc_sub", acc_sub}, {"acc_neg_abs", acc_neg_abs},
    {"acc_sat", acc_sat}, {"acc_shift", acc_shift}, {"acc_ashift", acc_ashift},
    {"acc_rnd", acc_rnd}, {"acc_x_add", acc_x_add}, {"acc_hl", acc_hl}, {"mul32", mul32},
    {"mulv", mulv}, {"mulv_is", mulv_is}};

int main(void) {
  static const unsigned vals[] = {0, 1, 0xffffffffu, 0x80008000u, 0x7fff7fffu, 0x80007fffu,
                                  0x12345678u, 0xfedc0123u, 0x00018000u, 0x40004000u};
  for (unsigned k = 0; k < sizeof ops / sizeof ops[0]; k++) {
    unsigned h = 0;
    struct out o;
    for (unsigned i = 0; i < 10; i++)
      for (unsigned j = 0; j < 10; j++) {
        unsigned c = vals[(i + j) % 10] ^ 0x5a5a0000u;
        ops[k].f(vals[i], vals[j], c, &o);
        h = ((h ^ o.r) * 16777619u ^ o.a0w ^ (o.a0x << 8) ^ o.a1w ^ (o.a1x << 16)) * 31 + o.as;
        if (j == (i * 3) % 10)
          printf("%s %08x %08x %08x -> %08x a0=%02x%08x a1=%02x%08x astat %08x\n", ops[k].n,
                 vals[i], vals[j], c, o.r, o.a0x, o.a0w, o.a1x, o.a1w, o.as);
      }
    for (int n = 0; n < 300; n++) {
      unsigned a = next(), b = next(), c = next();
      ops[k].f(a, b, c, &o);
      h = ((h ^ o.r) * 16777619u ^ o.a0w ^ (o.a0x << 8) ^ o.a1w ^ (o.a1x << 16)) * 31 + o.as;
    }
    printf("%s hash %08x\n", ops[k].n, h);
  }
  return 0;
}
