// dsp32alu: 16/32-bit and vector add/subtract, accumulator moves and
// arithmetic, MIN/MAX/ABS/NEG, rounding, SEARCH and the video byte ops.
#include "dsp_arith.h"
#include "exec.h"

namespace orgsim::isa {

using namespace dsp;

namespace {

struct AluFields {
  unsigned aopcde, HL, aop, s, x, dst0, dst1, src0, src1;
};

uint16_t half(uint32_t v, bool high) { return uint16_t(high ? v >> 16 : v); }

void write_half(Cpu& cpu, unsigned d, bool high, uint32_t v) {
  if (high) {
    cpu.set_dreg_hi(d, uint16_t(v));
  } else {
    cpu.set_dreg_lo(d, uint16_t(v));
  }
}

// The byte ops read a register pair R(n+1):R(n); only R1:0 and R3:2 exist.
void require_pairs(Cpu& cpu, const AluFields& f) {
  if ((f.src0 != 0 && f.src0 != 2) || (f.src1 != 0 && f.src1 != 2)) cpu.illegal_instruction();
}

void require_distinct(Cpu& cpu, unsigned a, unsigned b) {
  if (a == b) cpu.illegal_combination();
}

// The four bytes of pair `src` starting at byte I[ireg] & 3; (R) swaps the
// registers of the pair.
uint32_t pair_bytes(Cpu& cpu, unsigned src, bool reversed, unsigned ireg) {
  const uint32_t lo = cpu.dreg(src), hi = cpu.dreg(src + 1);
  const unsigned aln = cpu.s.i[ireg] & 3;
  return reversed ? align_bytes(hi, lo, aln) : align_bytes(lo, hi, aln);
}

// The byte ops tolerate misaligned loads in the same bundle.
void disable_align_exception(Cpu& cpu) { cpu.disable_align_exception(); }

// --- 16-bit and vector add/subtract --------------------------------------------

// Rd = Rs +|+ Rt etc. (aopcde 0): aop bit 1 picks the high lane's op, bit 0 the low's.
void vector_addsub(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  Lane16 hi, lo;
  const uint32_t t0 = (f.aop & 2) ? sub16(a >> 16, b >> 16, f.s, kScaleNone, hi)
                                  : add16(a >> 16, b >> 16, f.s, kScaleNone, hi);
  const uint32_t t1 =
      (f.aop & 1) ? sub16(a, b, f.s, kScaleNone, lo) : add16(a, b, f.s, kScaleNone, lo);
  Astat& st = cpu.s.astat;
  st.ac1 = hi.carry;
  set_ac0(st, lo.carry);
  st.az = hi.zero | lo.zero;
  st.an = hi.neg | lo.neg;
  set_v_sticky(st, hi.ovf | lo.ovf);
  cpu.set_dreg(f.dst0, f.x ? (t1 << 16 | t0) : (t0 << 16 | t1));
}

// Rd1 = Rs +|+ Rt, Rd0 = Rs -|- Rt (and the +|-/-|+ pair with HL), aop
// giving the (ASR)/(ASL) scaling (aopcde 1).
void quad_addsub(Cpu& cpu, const AluFields& f) {
  require_distinct(cpu, f.dst0, f.dst1);
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  const uint32_t ah = a >> 16, al = a & 0xFFFF, bh = b >> 16, bl = b & 0xFFFF;
  Lane16 fl;
  uint32_t d1, x0, x1;
  if (!f.HL) {
    d1 = add16(ah, bh, f.s, f.aop, fl) << 16 | add16(al, bl, f.s, f.aop, fl);
    x0 = sub16(ah, bh, f.s, f.aop, fl);
    x1 = sub16(al, bl, f.s, f.aop, fl);
  } else {
    d1 = add16(ah, bh, f.s, f.aop, fl) << 16 | sub16(al, bl, f.s, f.aop, fl);
    x0 = sub16(ah, bh, f.s, f.aop, fl);
    x1 = add16(al, bl, f.s, f.aop, fl);
  }
  const uint32_t d0 = f.x ? (x1 << 16 | x0) : (x0 << 16 | x1);
  Astat& st = cpu.s.astat;
  st.az = fl.zero;
  st.an = fl.neg;
  set_v_sticky(st, fl.ovf);
  cpu.set_dreg(f.dst0, d0);
  cpu.set_dreg(f.dst1, d1);
}

// Rd.H/L = Rs.H/L +/- Rt.H/L (aopcde 2/3).
void half_addsub(Cpu& cpu, const AluFields& f) {
  const uint32_t a = half(cpu.dreg(f.src0), f.aop & 2), b = half(cpu.dreg(f.src1), f.aop & 1);
  Lane16 fl;
  const uint32_t v =
      f.aopcde == 2 ? add16(a, b, f.s, kScaleNone, fl) : sub16(a, b, f.s, kScaleNone, fl);
  Astat& st = cpu.s.astat;
  set_ac0(st, fl.carry);
  set_v_sticky(st, fl.ovf);
  write_half(cpu, f.dst0, f.HL, v);
  st.an = (v >> 15) & 1;
  st.az = v == 0;
}

// Rd = Rs +/- Rt, and the dual Rd1 = Rs + Rt, Rd0 = Rs - Rt (aopcde 4).
void addsub32(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  Astat& st = cpu.s.astat;
  switch (f.aop) {
    case 0: cpu.set_dreg(f.dst0, add32(st, a, b, true, f.s)); break;
    case 1: cpu.set_dreg(f.dst0, sub32(st, a, b, true, f.s, false)); break;
    case 2:
      require_distinct(cpu, f.dst0, f.dst1);
      cpu.set_dreg(f.dst1, add32(st, a, b, true, f.s));
      cpu.set_dreg(f.dst0, sub32(st, a, b, true, f.s, true));
      break;
    default: cpu.illegal_instruction();
  }
}

// Rd.H/L = Rs +/- Rt (RND12): the sum shifted up 4 and rounded at bit 11.
void rnd12(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0);
  uint32_t b = cpu.dreg(f.src1);
  if (f.aop & 1) b = b == 0x80000000u ? 0x7FFFFFFFu : uint32_t(-int64_t(b));
  const bool sa = a >> 31, sb = b >> 31;
  uint32_t res = a + b;
  const bool s_sum = res >> 31;
  res += 0x800;
  const bool s_rnd = res >> 31;
  const int32_t top5 = int32_t(res) >> 27;
  bool ovf = false;
  if ((sa == sb && sa != s_sum) || (!sa && !sb && s_rnd) || (top5 != 0 && top5 != -1)) {
    if (sa && sb) {
      res = 0x80000000u;
    } else if (!sa && !sb) {
      res = 0x7FFFFFFFu;
    } else {
      res = s_sum ? 0x80000000u : 0x7FFFFFFFu;
    }
    ovf = true;
  } else {
    res <<= 4;
  }
  const uint32_t h = uint32_t(int32_t(res) >> 16);
  write_half(cpu, f.dst0, f.HL, h);
  Astat& st = cpu.s.astat;
  st.az = h == 0;
  st.an = (h >> 15) & 1;
  set_v_sticky(st, ovf);
}

// Rd.H/L = Rs +/- Rt (RND20): the sum shifted down 4 and rounded at bit 19.
void rnd20(Cpu& cpu, const AluFields& f) {
  const int32_t a = int32_t(cpu.dreg(f.src0));
  int32_t b = int32_t(cpu.dreg(f.src1));
  if (f.aop & 1) b = int32_t(0u - uint32_t(b));
  int32_t res = (a >> 4) + (b >> 4) + (((a & 0xF) + (b & 0xF)) >> 4);
  const uint32_t h = (uint32_t(res) + 0x8000) >> 16;
  write_half(cpu, f.dst0, f.HL, h);
  Astat& st = cpu.s.astat;
  st.az = h == 0;
  st.an = (h >> 15) & 1;
  set_v(st, false);
}

// --- MIN / MAX / ABS / NEG -------------------------------------------------------

uint32_t lanes_pick(uint32_t a, uint32_t b, bool want_min) {
  uint32_t r = a;
  const auto take = [&](unsigned shift) {
    const int16_t x = int16_t(a >> shift), y = int16_t(b >> shift);
    if (want_min ? x > y : x < y) r = (r & ~(0xFFFFu << shift)) | (b & (0xFFFFu << shift));
  };
  take(0);
  take(16);
  return r;
}

// aopcde 6: (V) forms on two 16-bit lanes.
void vector_minmaxabs(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  Astat& st = cpu.s.astat;
  uint32_t r;
  switch (f.aop) {
    case 0:
    case 1:
      r = lanes_pick(a, b, f.aop == 1);
      set_v(st, false);
      break;
    case 2: {
      uint32_t hi = uint32_t(a & 0x80000000u ? -int32_t(int16_t(a >> 16)) : int32_t(a >> 16)) << 16;
      uint32_t lo = uint32_t(a & 0x8000 ? -int32_t(int16_t(a)) : int32_t(a)) & 0xFFFF;
      bool ovf = false;
      if (hi == 0x80000000u) hi = 0x7FFF0000u, ovf = true;
      if (lo == 0x8000) lo = 0x7FFF, ovf = true;
      r = hi | lo;
      set_v_sticky(st, ovf);
      break;
    }
    default: cpu.illegal_instruction();
  }
  set_nz2x16(st, r);
  cpu.set_dreg(f.dst0, r);
}

// aopcde 7: 32-bit MAX, MIN, ABS, NEG.
void minmaxabsneg32(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  Astat& st = cpu.s.astat;
  uint32_t r;
  switch (f.aop) {
    case 0:
    case 1:
      if (f.s) cpu.illegal_instruction();
      r = (f.aop == 1 ? int32_t(a) > int32_t(b) : int32_t(a) < int32_t(b)) ? b : a;
      set_nz32(st, r);
      set_v(st, false);
      break;
    case 2: {
      if (f.s) cpu.illegal_instruction();
      r = (a >> 31) ? 0u - a : a;
      const bool ovf = r == 0x80000000u;
      if (ovf) r = 0x7FFFFFFFu;
      set_v_sticky(st, ovf);
      set_nz32(st, r);
      break;
    }
    default:
      // NEG: only the saturating form touches V.
      if (f.s && a == 0x80000000u) {
        r = 0x7FFFFFFFu;
        set_v_sticky(st, true);
      } else {
        r = 0u - a;
      }
      set_nz32(st, r);
      break;
  }
  cpu.set_dreg(f.dst0, r);
}

// Rd = -Rs (V) (aopcde 15).
void vector_neg(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0);
  uint32_t hi = uint32_t(-int32_t(int16_t(a >> 16))) << 16;
  uint32_t lo = uint32_t(-int32_t(int16_t(a))) & 0xFFFF;
  bool ovf = false, c0 = false, c1 = false;
  if (hi == 0x80000000u) {
    hi = 0x7FFF0000u;
    ovf = true;
  } else if (hi == 0) {
    c1 = true;
  }
  if (lo == 0x8000) {
    lo = 0x7FFF;
    ovf = true;
  } else if (lo == 0) {
    c0 = true;
  }
  Astat& st = cpu.s.astat;
  set_v_sticky(st, ovf);
  set_ac0(st, c0);
  st.ac1 = c1;
  set_nz2x16(st, hi | lo);
  cpu.set_dreg(f.dst0, hi | lo);
}

// Rd.H/L = Rs (RND) (aopcde 12, aop 3).
void rnd_half(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0);
  const uint32_t sum = a + 0x8000;
  int32_t res;
  bool ovf = false;
  if ((sum >> 16) && (a >> 31) != (sum >> 31)) {
    ovf = true;
    res = (a >> 31) ? 0x8000 : 0x7FFF;  // positive even when saturating low: AN stays 0
  } else {
    res = int32_t(sum) >> 16;
  }
  write_half(cpu, f.dst0, f.HL, uint32_t(res));
  Astat& st = cpu.s.astat;
  st.az = res == 0;
  st.an = res < 0;
  set_v_sticky(st, ovf);
}

// Rd.H = Rd.L = SIGN(Rs.H) * Rt.H + SIGN(Rs.L) * Rt.L (aopcde 12, aop 0).
void sign_mult(Cpu& cpu, const AluFields& f) {
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  uint16_t bh = uint16_t(b >> 16), bl = uint16_t(b);
  if (a & 0x80000000u) bh = uint16_t(-bh);
  if (a & 0x8000) bl = uint16_t(-bl);
  const uint32_t sum = uint16_t(bh + bl);
  cpu.set_dreg(f.dst0, sum << 16 | sum);
}

// --- accumulators -------------------------------------------------------------------

// aopcde 8: clear, saturate or copy accumulators.
void acc_clear_sat_copy(Cpu& cpu, const AluFields& f) {
  CpuState& s = cpu.s;
  if (f.aop == 3) {  // A(s) = A(!s)
    s.aw[f.s] = s.aw[!f.s];
    s.ax[f.s] = s.ax[!f.s];
    return;
  }
  if (!f.s) {  // A0 = 0, A1 = 0, A1 = A0 = 0
    if (f.aop != 1) s.set_acc(0, 0);
    if (f.aop != 0) s.set_acc(1, 0);
    return;
  }
  // A0 = A0 (S), A1 = A1 (S), A1 = A1 (S), A0 = A0 (S): saturate to 32 bits.
  // A skipped accumulator contributes a nonzero, positive value to AZ/AN.
  int64_t r[2] = {1, 1};
  for (unsigned n = 0; n < 2; ++n) {
    if (f.aop != 2 && f.aop != n) continue;
    uint32_t ovf = 0;
    r[n] = int32_t(sat_s32(s.acc(n), &ovf));
    s.set_acc(n, r[n]);
    set_av(s.astat, n, ovf);
  }
  s.astat.az = r[0] == 0 || r[1] == 0;
  s.astat.an = ((r[0] >> 31) & 1) || ((r[1] >> 31) & 1);
}

// aopcde 9: A.L = R.L, A.H = R.H, A = R, A.X = R.L.
void acc_load(Cpu& cpu, const AluFields& f) {
  CpuState& s = cpu.s;
  const unsigned n = f.aop >> 1;
  const uint32_t r = cpu.dreg(f.src0);
  if (!(f.aop & 1) && !f.s && !f.HL) {
    s.aw[n] = (s.aw[n] & 0xFFFF0000u) | (r & 0xFFFF);
  } else if (!(f.aop & 1) && !f.s && f.HL) {
    s.aw[n] = (r & 0xFFFF0000u) | (s.aw[n] & 0xFFFF);
  } else if (!(f.aop & 1) && f.s && !f.HL) {
    s.set_acc(n, int32_t(r));
  } else if ((f.aop & 1) && !f.s && !f.HL) {
    s.ax[n] = uint32_t(int32_t(int8_t(r)));
  } else {
    cpu.illegal_instruction();
  }
}

// A0 -= A1 [(W32)] (aopcde 11, aop 3).
void acc_sub(Cpu& cpu, const AluFields& f) {
  CpuState& s = cpu.s;
  const int64_t a0 = s.acc(0), a1 = s.acc(1);
  const bool carry = uint64_t(a1) < uint64_t(a0);
  int64_t r = a0 - a1;
  bool sat = false;
  if (r < kMin40) {
    r = kMin40, sat = true;
  } else if (r >= kMax40) {
    r = kMax40, sat = true;  // the hardware flags reaching the maximum, too
  }
  uint64_t bits = uint64_t(r) & kMask40;
  if (f.s) {  // (W32): keep a 32-bit result, with bit 39 as its sign
    if (bits & (uint64_t(1) << 39)) {
      bits &= 0x80FFFFFFFFull;
      sat = true;
    } else {
      bits &= 0xFFFFFFFFull;
    }
  }
  set_acc_bits(s, 0, bits);
  s.astat.az = bits == 0;
  s.astat.an = (bits >> 39) & 1;
  set_ac0(s.astat, carry);
  set_av(s.astat, 0, sat);
}

// A0 += A1 [(W32)], Rd = (A0 += A1), Rd.H/L = (A0 += A1) (aopcde 11, aop 0-2).
void acc_add(Cpu& cpu, const AluFields& f) {
  if ((f.aop == 0 && (f.s || f.HL)) || (f.aop == 1 && f.s) || (f.aop == 2 && f.HL))
    cpu.illegal_instruction();
  CpuState& s = cpu.s;
  const int64_t a0 = s.acc(0), a1 = s.acc(1);
  const bool carry = ~uint64_t(a1) < uint64_t(a0);
  bool ovf = false;
  int64_t r = sat_s40(a0 + a1, &ovf);
  if (f.aop == 2 && f.s) {  // (W32)
    r = (r & (int64_t(1) << 39)) ? (r & 0x80FFFFFFFFll) : (r & 0xFFFFFFFFll);
  }
  s.set_acc(0, r);
  s.astat.av0 = ovf && a1 != 0;
  if (ovf) s.astat.av0s = 1;
  Astat& st = s.astat;
  if (f.aop == 2) {
    st.az = r == 0;
    st.an = (uint64_t(r) >> 39) & 1;
    set_ac0(st, carry);
    return;
  }
  uint32_t sat = 0, d;
  if (f.aop == 1) {
    d = sat_s32(rnd16(r) * 65536, &sat);
    write_half(cpu, f.dst0, f.HL, d >> 16);
  } else {
    d = sat_s32(r, &sat);
    cpu.set_dreg(f.dst0, d);
  }
  st.az = d == 0;
  st.an = d >> 31;
  set_ac0(st, carry);
  set_v_sticky(st, sat);
}

// A = -A (aopcde 14).
void acc_neg(Cpu& cpu, const AluFields& f) {
  CpuState& s = cpu.s;
  if (f.aop == 3) {  // A1 = -A1, A0 = -A0: no flags
    if (f.HL) cpu.illegal_instruction();
    s.set_acc(0, sat_s40(-s.acc(0)));
    s.set_acc(1, sat_s40(-s.acc(1)));
    return;
  }
  if (f.aop == 2) cpu.illegal_instruction();  // there is no A2
  const int64_t src = s.acc(f.aop);
  bool ovf = false;
  s.set_acc(f.HL, sat_s40(-src, &ovf));
  s.astat.az = s.aw[f.HL] == 0 && (s.ax[f.HL] & 0xFF) == 0;
  s.astat.an = (s.ax[f.HL] >> 7) & 1;
  if (f.HL == 0) {
    set_ac0(s.astat, src == 0);
  } else {
    s.astat.ac1 = src == 0;
  }
  set_av(s.astat, f.HL, ovf);
}

int64_t acc_abs(int64_t v, bool* ovf) {
  if (v < 0) v = -v;
  *ovf = v == (int64_t(1) << 39);
  return *ovf ? kMax40 : v;
}

// A = ABS A (aopcde 16).
void acc_absolute(Cpu& cpu, const AluFields& f) {
  CpuState& s = cpu.s;
  if (f.aop == 3) {  // A1 = ABS A1, A0 = ABS A0
    if (f.HL) cpu.illegal_instruction();
    bool zero = false;
    for (unsigned n = 0; n < 2; ++n) {
      bool ovf;
      const int64_t r = acc_abs(s.acc(n), &ovf);
      s.set_acc(n, r);
      set_av(s.astat, n, ovf);
      zero |= r == 0;
    }
    s.astat.az = zero;
    s.astat.an = 0;
    return;
  }
  if (f.aop == 2) cpu.illegal_instruction();  // there is no A2
  bool ovf;
  const int64_t r = acc_abs(s.acc(f.aop), &ovf);
  s.set_acc(f.HL, r);
  set_av(s.astat, f.HL, ovf);
  s.astat.az = r == 0;
  s.astat.an = 0;
}

// Rd1 = A1 + A0, Rd0 = A1 - A0 [(S)] and the A0 +/- A1 pair (aopcde 17).
void acc_sum_diff(Cpu& cpu, const AluFields& f) {
  require_distinct(cpu, f.dst0, f.dst1);
  const int64_t a0 = cpu.s.acc(0), a1 = cpu.s.acc(1);
  int64_t sum = a0 + a1, diff = f.aop ? a0 - a1 : a1 - a0;
  uint32_t sat = 0;
  const uint32_t sdiff = sat_s32(diff, &sat), ssum = sat_s32(sum, &sat);
  if (f.s) {
    diff = sdiff;
    sum = ssum;
  }
  cpu.set_dreg(f.dst0, uint32_t(diff));
  cpu.set_dreg(f.dst1, uint32_t(sum));
  Astat& st = cpu.s.astat;
  set_v_sticky(st, sat);
  // AZ/AN look at the unsaturated 40-bit values when (S) is absent.
  st.an = ((diff >> 31) & 1) || ((sum >> 31) & 1);
  st.az = diff == 0 || sum == 0;
  st.ac1 = ~uint64_t(a0) < uint64_t(a1);
  set_ac0(st, f.aop ? uint64_t(a1) <= uint64_t(a0) : uint64_t(a0) <= uint64_t(a1));
}

// Rd0 = A0.L + A0.H, Rd1 = A1.L + A1.H (aopcde 12, aop 1).
void acc_half_sums(Cpu& cpu, const AluFields& f) {
  require_distinct(cpu, f.dst0, f.dst1);
  const auto sum = [&](unsigned n) {
    const uint32_t w = cpu.s.aw[n];
    return uint32_t(int32_t(int16_t(w >> 16)) + int16_t(w));
  };
  cpu.set_dreg(f.dst0, sum(0));
  cpu.set_dreg(f.dst1, sum(1));
}

// (Rd1, Rd0) = SEARCH Rs (GT/GE/LT/LE) (aopcde 13).
void vector_search(Cpu& cpu, const AluFields& f) {
  require_distinct(cpu, f.dst0, f.dst1);
  CpuState& s = cpu.s;
  const int16_t a0 = int16_t(s.aw[0]), a1 = int16_t(s.aw[1]);
  const uint32_t r = cpu.dreg(f.src0);
  const int16_t lo = int16_t(r), hi = int16_t(r >> 16);
  const auto hit = [&](int16_t v, int16_t best) {
    switch (f.aop) {
      case 0: return v > best;
      case 1: return v >= best;
      case 2: return v < best;
      default: return v <= best;
    }
  };
  const bool up_hi = hit(hi, a1), up_lo = hit(lo, a0);
  // The accumulators keep only the sign-extended low halves.
  s.set_acc(1, up_hi ? hi : a1);
  if (up_hi) cpu.set_dreg(f.dst1, cpu.preg(0));
  s.set_acc(0, up_lo ? lo : a0);
  if (up_lo) cpu.set_dreg(f.dst0, cpu.preg(0));
}

// --- video byte ops ---------------------------------------------------------------

// SAA (Rs1:0, Rt1:0) [(R)] (aopcde 18, aop 0): sums of absolute byte
// differences into the four 16-bit accumulator halves, saturating unsigned.
void saa(Cpu& cpu, const AluFields& f) {
  require_pairs(cpu, f);
  const uint32_t a = pair_bytes(cpu, f.src0, f.s, 0), b = pair_bytes(cpu, f.src1, f.s, 1);
  uint32_t d[4];
  for (unsigned n = 0; n < 4; ++n) {
    const int32_t diff = int32_t(byte_of(a, n)) - int32_t(byte_of(b, n));
    d[n] = uint32_t(diff < 0 ? -diff : diff);
  }
  CpuState& s = cpu.s;
  const uint32_t w0 = s.aw[0], w1 = s.aw[1];
  s.aw[0] = sat_u16(d[1] + (w0 >> 16)) << 16 | sat_u16(d[0] + (w0 & 0xFFFF));
  s.aw[1] = sat_u16(d[3] + (w1 >> 16)) << 16 | sat_u16(d[2] + (w1 & 0xFFFF));
  s.ax[0] = s.ax[1] = 0;
  disable_align_exception(cpu);
}

// Rd = BYTEOP1P (Rs1:0, Rt1:0) [(T)] [(R)]: byte averages (aopcde 20).
void byteop1p(Cpu& cpu, const AluFields& f) {
  require_pairs(cpu, f);
  const uint32_t a = pair_bytes(cpu, f.src0, f.s, 0), b = pair_bytes(cpu, f.src1, f.s, 1);
  const unsigned round = f.aop == 0;
  uint32_t r = 0;
  for (unsigned n = 0; n < 4; ++n) r |= ((byte_of(a, n) + byte_of(b, n) + round) >> 1) << (8 * n);
  cpu.set_dreg(f.dst0, r);
  disable_align_exception(cpu);
}

// (Rd1, Rd0) = BYTEOP16P/M (Rs1:0, Rt1:0) [(R)]: bytes summed or
// subtracted into 16-bit lanes (aopcde 21).
void byteop16(Cpu& cpu, const AluFields& f) {
  require_pairs(cpu, f);
  require_distinct(cpu, f.dst0, f.dst1);
  const uint32_t a = pair_bytes(cpu, f.src0, f.s, 0), b = pair_bytes(cpu, f.src1, f.s, 1);
  uint32_t lane[4];
  for (unsigned n = 0; n < 4; ++n) {
    lane[n] = (f.aop ? byte_of(a, n) - byte_of(b, n) : byte_of(a, n) + byte_of(b, n)) & 0xFFFF;
  }
  cpu.set_dreg(f.dst0, lane[1] << 16 | lane[0]);
  cpu.set_dreg(f.dst1, lane[3] << 16 | lane[2]);
  disable_align_exception(cpu);
}

// Rd = BYTEOP2P (Rs1:0, Rt1:0) (RNDL/RNDH/TL/TH) [(R)] (aopcde 22): the
// average of 2x2 byte blocks, placed in the low or high bytes of each half.
void byteop2p(Cpu& cpu, const AluFields& f) {
  require_pairs(cpu, f);
  const uint32_t a = pair_bytes(cpu, f.src0, f.s, 0), b = pair_bytes(cpu, f.src1, f.s, 0);
  const unsigned round = f.aop == 0 ? 2 : 0;
  const uint32_t t0 =
      ((byte_of(b, 1) + byte_of(b, 0) + byte_of(a, 1) + byte_of(a, 0) + round) >> 2) & 0xFF;
  const uint32_t t1 =
      ((byte_of(b, 3) + byte_of(b, 2) + byte_of(a, 3) + byte_of(a, 2) + round) >> 2) & 0xFF;
  const unsigned sh = f.HL * 8;
  cpu.set_dreg(f.dst0, t1 << (16 + sh) | t0 << sh);
  disable_align_exception(cpu);
}

// Rd = BYTEOP3P (Rs1:0, Rt1:0) (LO/HI) [(R)] (aopcde 23): signed 16-bit
// lanes plus bytes, clipped to 0..255.
void byteop3p(Cpu& cpu, const AluFields& f) {
  require_pairs(cpu, f);
  const uint32_t a = pair_bytes(cpu, f.src0, f.s, 0), b = pair_bytes(cpu, f.src1, f.s, 1);
  const unsigned pick = 8 * !f.HL;
  const auto clip = [](int32_t v) { return uint32_t(v < 0 ? 0 : v > 255 ? 255 : v); };
  const uint32_t t0 = clip(int16_t(a) + int32_t((b >> pick) & 0xFF));
  const uint32_t t1 = clip(int16_t(a >> 16) + int32_t((b >> (16 + pick)) & 0xFF));
  cpu.set_dreg(f.dst0, t0 << (8 * f.HL) | t1 << (16 + 8 * f.HL));
  disable_align_exception(cpu);
}

// Rd = BYTEPACK (Rs, Rt) and (Rd1, Rd0) = BYTEUNPACK Rs1:0 [(R)] (aopcde 24).
void bytepack_unpack(Cpu& cpu, const AluFields& f) {
  if (f.aop == 0) {
    if (f.s) cpu.illegal_instruction();
    const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
    cpu.set_dreg(f.dst0,
                 byte_of(a, 0) | byte_of(a, 2) << 8 | byte_of(b, 0) << 16 | byte_of(b, 2) << 24);
  } else {
    require_pairs(cpu, f);
    require_distinct(cpu, f.dst0, f.dst1);
    const unsigned hi = f.s ? f.src0 : f.src0 + 1, lo = f.s ? f.src0 + 1 : f.src0;
    const uint64_t pair = uint64_t(cpu.dreg(hi)) << 32 | cpu.dreg(lo);
    const uint32_t bytes = uint32_t(pair >> (8 * (cpu.s.i[0] & 3)));
    cpu.set_dreg(f.dst0, byte_of(bytes, 0) | byte_of(bytes, 1) << 16);
    cpu.set_dreg(f.dst1, byte_of(bytes, 2) | byte_of(bytes, 3) << 16);
  }
  disable_align_exception(cpu);
}

// The fast engine's forms of vector_addsub and of addsub32's single add or
// subtract (fast_forms.cc): a = Rd, b = Rs, c = Rt, d = the x (swap) bit.
template <bool kDirect, unsigned kAop, bool kSat>
void fast_vector_addsub(Cpu& cpu, const FastInsn& x) {
  const uint32_t a = cpu.s.dpreg[x.b], b = cpu.s.dpreg[x.c];
  Lane16 hi, lo;
  const uint32_t t0 = (kAop & 2) ? sub16(a >> 16, b >> 16, kSat, kScaleNone, hi)
                                 : add16(a >> 16, b >> 16, kSat, kScaleNone, hi);
  const uint32_t t1 =
      (kAop & 1) ? sub16(a, b, kSat, kScaleNone, lo) : add16(a, b, kSat, kScaleNone, lo);
  Astat& st = cpu.s.astat;
  st.ac1 = hi.carry;
  set_ac0(st, lo.carry);
  st.az = hi.zero | lo.zero;
  st.an = hi.neg | lo.neg;
  set_v_sticky(st, hi.ovf | lo.ovf);
  cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], x.d ? (t1 << 16 | t0) : (t0 << 16 | t1));
}

template <bool kDirect, bool kSub, bool kSat>
void fast_addsub32(Cpu& cpu, const FastInsn& x) {
  const uint32_t a = cpu.s.dpreg[x.b], b = cpu.s.dpreg[x.c];
  Astat& st = cpu.s.astat;
  cpu.write_reg<kDirect>(cpu.s.dpreg[x.a],
                         kSub ? sub32(st, a, b, true, kSat, false) : add32(st, a, b, true, kSat));
}

template <bool kDirect>
FastFn vector_addsub_fn(unsigned aop, bool sat) {
  static constexpr FastFn kForms[2][4] = {
      {fast_vector_addsub<kDirect, 0, false>, fast_vector_addsub<kDirect, 1, false>,
       fast_vector_addsub<kDirect, 2, false>, fast_vector_addsub<kDirect, 3, false>},
      {fast_vector_addsub<kDirect, 0, true>, fast_vector_addsub<kDirect, 1, true>,
       fast_vector_addsub<kDirect, 2, true>, fast_vector_addsub<kDirect, 3, true>}};
  return kForms[sat][aop];
}

template <bool kDirect>
FastFn addsub32_fn(bool sub, bool sat) {
  static constexpr FastFn kForms[2][2] = {
      {fast_addsub32<kDirect, false, false>, fast_addsub32<kDirect, false, true>},
      {fast_addsub32<kDirect, true, false>, fast_addsub32<kDirect, true, true>}};
  return kForms[sub][sat];
}

}  // namespace

FastFn select_dsp32alu_fast(const Insn& insn, bool direct, FastInsn& x) {
  const uint16_t iw0 = insn.iw0, iw1 = insn.iw1;
  const unsigned aopcde = field(iw0, 0, 5), HL = field(iw0, 5, 1), aop = field(iw1, 14, 2);
  const bool sat = field(iw1, 13, 1), xbit = field(iw1, 12, 1);
  x.a = uint8_t(field(iw1, 9, 3));
  x.b = uint8_t(field(iw1, 3, 3));
  x.c = uint8_t(field(iw1, 0, 3));
  x.d = uint8_t(xbit);
  // exec_dsp32alu's paths to vector_addsub and to addsub32's aop 0 and 1.
  if (aopcde == 0 && HL == 0) {
    return direct ? vector_addsub_fn<true>(aop, sat) : vector_addsub_fn<false>(aop, sat);
  }
  if (aopcde == 4 && !xbit && HL == 0 && aop <= 1) {
    return direct ? addsub32_fn<true>(aop == 1, sat) : addsub32_fn<false>(aop == 1, sat);
  }
  return nullptr;
}

void exec_dsp32alu(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0, iw1 = insn.iw1;
  const AluFields f{field(iw0, 0, 5),  field(iw0, 5, 1),  field(iw1, 14, 2),
                    field(iw1, 13, 1), field(iw1, 12, 1), field(iw1, 9, 3),
                    field(iw1, 6, 3),  field(iw1, 3, 3),  field(iw1, 0, 3)};
  const bool x0 = f.x == 0, s0 = f.s == 0, hl0 = f.HL == 0;
  const bool aop01 = f.aop <= 1;
  switch (f.aopcde) {
    case 0:
      if (!hl0) break;
      return vector_addsub(cpu, f);
    case 1:
      if (f.aop == 1) break;
      return quad_addsub(cpu, f);
    case 2:
    case 3:
      if (!x0) break;
      return half_addsub(cpu, f);
    case 4:
      if (!x0 || !hl0) break;
      return addsub32(cpu, f);
    case 5:
      if (aop01 && x0 && s0) return rnd12(cpu, f);
      if (!aop01 && !x0 && s0) return rnd20(cpu, f);
      break;
    case 6:
      if (!x0 || !s0 || !hl0) break;
      return vector_minmaxabs(cpu, f);
    case 7:
      if (!x0 || !hl0) break;
      return minmaxabsneg32(cpu, f);
    case 8:
      if (!x0 || !hl0) break;
      return acc_clear_sat_copy(cpu, f);
    case 9:
      if (!x0) break;
      return acc_load(cpu, f);
    case 10:
      if (!aop01 || !x0 || !s0 || !hl0) break;
      cpu.set_dreg_lo(f.dst0, uint16_t(int8_t(cpu.s.ax[f.aop])));
      return;
    case 11:
      if (!x0) break;
      if (f.aop == 3) {
        if (!hl0) break;
        return acc_sub(cpu, f);
      }
      return acc_add(cpu, f);
    case 12:
      if (!x0 || !s0) break;
      if (f.aop == 3) return rnd_half(cpu, f);
      if (f.aop == 0 && hl0) return sign_mult(cpu, f);
      if (f.aop == 1 && hl0) return acc_half_sums(cpu, f);
      break;
    case 13:
      if (!x0 || !s0 || !hl0) break;
      return vector_search(cpu, f);
    case 14:
      if (!x0 || !s0) break;
      return acc_neg(cpu, f);
    case 15:
      if (f.aop != 3 || !x0 || !s0 || !hl0) break;
      return vector_neg(cpu, f);
    case 16:
      if (!x0 || !s0) break;
      return acc_absolute(cpu, f);
    case 17:
      if (!aop01 || !x0 || !hl0) break;
      return acc_sum_diff(cpu, f);
    case 18:
      if (!x0 || !hl0) break;
      if (f.aop == 0) return saa(cpu, f);
      if (f.aop == 3 && s0) return disable_align_exception(cpu);
      break;
    case 20:
      if (!aop01 || !x0 || !hl0) break;
      return byteop1p(cpu, f);
    case 21:
      if (!aop01 || !x0 || !hl0) break;
      return byteop16(cpu, f);
    case 22:
      if (!aop01 || !x0) break;
      return byteop2p(cpu, f);
    case 23:
      if (f.aop != 0 || !x0) break;
      return byteop3p(cpu, f);
    case 24:
      if (!aop01 || !x0 || !hl0) break;
      return bytepack_unpack(cpu, f);
    default: break;
  }
  cpu.illegal_instruction();
}

}  // namespace orgsim::isa
