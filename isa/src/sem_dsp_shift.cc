// dsp32shift / dsp32shiftimm: arithmetic, logical and rotate shifts of
// 16-bit halves, 32-bit registers and accumulators, and the bit-field ops
// (SIGNBITS, EXPADJ, ONES, PACK, BITMUX, VIT_MAX, EXTRACT, DEPOSIT, BXOR,
// ALIGN).
#include <bit>

#include "dsp_arith.h"
#include "exec.h"

namespace orgsim::isa {

using namespace dsp;

namespace {

uint64_t width_mask(unsigned size) { return size == 64 ? ~0ull : (uint64_t(1) << size) - 1; }

// Arithmetic shift right of a `size`-bit value (16, 32 or 40; for 40 `val`
// may be sign-extended beyond bit 39). Sets AN, AZ and, below 40 bits,
// clears V. Returns the result sign-extended past `size`.
uint64_t ashiftrt(Astat& a, uint64_t val, unsigned cnt, unsigned size) {
  if (cnt > size) cnt = size;
  const bool neg = (val & kMask40) >> (size - 1) & 1;
  uint64_t r = val >> cnt;
  if (neg) r |= ~0ull << (size - cnt);
  a.an = (r >> (size - 1)) != 0;
  a.az = r == 0;
  if (size != 40) set_v(a, false);
  return r;
}

// Logical shift right; flags as ashiftrt.
uint64_t lshiftrt(Astat& a, uint64_t val, unsigned cnt, unsigned size) {
  if (cnt > size) cnt = size;
  const uint64_t r = (val >> cnt) & width_mask(size);
  a.an = (r >> (size - 1)) & 1;
  a.az = r == 0;
  if (size != 40) set_v(a, false);
  return r;
}

// Shift left of a `size`-bit value by `cnt` (0..32) with optional
// saturation. V is the loss of significant bits (when `overflow`); callers
// add their own sign-change check where the instruction has one.
uint64_t lshift(Astat& a, uint64_t val, unsigned cnt, unsigned size, bool saturate, bool overflow) {
  // Negative counts (encodings the assembler never emits) act modulo 64, as
  // in the GNU sim.
  cnt &= 63;
  const unsigned real_cnt = cnt > size ? size : cnt;
  uint64_t r = val << real_cnt;
  // The bits pushed out above `size` must all be copies of the new sign bit.
  const uint64_t out = (val << cnt) >> size;
  const uint64_t all_ones = (uint64_t(1) << (cnt & 31)) - 1;
  bool lost = !(out == 0 || (out == all_ones && ((r >> (size - 1)) & 1)));
  const bool was_neg = (val >> (size - 1)) & 1;
  if (size == 16) {
    r &= 0xFFFF;
    if (saturate && (lost || was_neg != ((r >> 15) & 1))) {
      r = was_neg ? 0x8000 : 0x7FFF;
      lost = true;
    }
  } else if (size == 32) {
    r &= 0xFFFFFFFFu;
    if (saturate && (lost || was_neg != ((r >> 31) & 1) || (!was_neg && r == 0 && val != 0))) {
      r = was_neg ? 0x80000000u : 0x7FFFFFFFu;
      lost = true;
    }
  } else {
    r &= kMask40;
  }
  a.an = (r >> (size - 1)) & 1;
  a.az = r == 0;
  if (size != 40) set_v_sticky(a, overflow && lost);
  return r;
}

// Rotate left by `shift` (-32..31) through CC: a (width+1)-bit rotation of
// CC:val. Returns the result; *cc receives the bit rotated into CC.
uint64_t rotate(uint64_t val, int shift, unsigned width, unsigned* cc) {
  if (shift == 0) return val;
  const unsigned n = unsigned(shift < 0 ? shift + int(width) + 1 : shift);  // 1..width
  uint64_t r = (val << n) | (n == 1 ? 0 : val >> (width + 1 - n)) | uint64_t(*cc) << (n - 1);
  *cc = (val >> (width - n)) & 1;
  return r & width_mask(width);
}

void sign_change_overflow(Astat& a, uint32_t before, uint32_t after, unsigned size) {
  if (((before >> (size - 1)) ^ (after >> (size - 1))) & 1) set_v_sticky(a, true);
}

// The vector shifts evaluate each half's flags separately and OR them.
struct FlagSnapshot {
  uint8_t az, an, v, v_copy, vs;
  explicit FlagSnapshot(const Astat& a) : az(a.az), an(a.an), v(a.v), v_copy(a.v_copy), vs(a.vs) {}
  void merge_into(Astat& a) const {
    a.az |= az;
    a.an |= an;
    a.v |= v;
    a.v_copy |= v_copy;
    a.vs |= vs;
  }
};

// Number of redundant sign bits of the low `size` bits of v (40: minus 8,
// as SIGNBITS of an accumulator counts relative to bit 31).
int signbits(uint64_t v, unsigned size) {
  const unsigned sign = (v >> (size - 1)) & 1;
  int count = 0;
  for (int b = int(size) - 2; b >= 0 && ((v >> b) & 1) == sign; --b) ++count;
  return size == 40 ? count - 8 : count;
}

// Parity of the bitwise AND of two 40-bit values.
unsigned and_parity(uint64_t a, uint64_t b) { return std::popcount(a & b & kMask40) & 1; }

uint32_t set_lo(uint32_t r, uint32_t lo) { return (r & 0xFFFF0000u) | (lo & 0xFFFF); }

// A saturating half-register shift whose magnitude n is above 16 (a
// negative count): the value moves 32 - n places left, saturating when the
// sign changes.
uint32_t half_shift_left_sat_by_right(Astat& a, uint32_t in, unsigned n) {
  const uint32_t shifted = (in << (32 - n)) & 0xFFFF;
  uint32_t r;
  if ((shifted & 0x8000) != (in & 0x8000)) {
    r = (in & 0x8000) ? 0x8000 : 0x7FFF;
    set_v_sticky(a, true);
  } else {
    r = shifted;
    set_v(a, false);
  }
  a.az = r == 0;
  a.an = (r >> 15) & 1;
  return r;
}

void write_half(Cpu& cpu, unsigned d, bool high, uint32_t v) {
  if (high) {
    cpu.set_dreg_hi(d, uint16_t(v));
  } else {
    cpu.set_dreg_lo(d, uint16_t(v));
  }
}

struct ShiftFields {
  unsigned sopcde, sop, HLs, dst0, src0, src1;
};

// Shift magnitudes in registers are the sign-extended low 6 bits of Rs.L.
int reg_shift(Cpu& cpu, unsigned src0) { return sext(cpu.dreg(src0) & 0x3F, 6); }

// Rd.H/L = ASHIFT/LSHIFT Rs.H/L BY Rt.L [(S)] (sopcde 0).
void shift_half_by_reg(Cpu& cpu, const ShiftFields& f) {
  Astat& a = cpu.s.astat;
  const int shft = reg_shift(cpu, f.src0);
  uint32_t val = (cpu.dreg(f.src1) >> ((f.HLs & 1) ? 16 : 0)) & 0xFFFF;
  if (f.sop == 2) {  // LSHIFT: magnitudes of 16 and more clear the half
    const unsigned n = unsigned(shft < 0 ? -shft : shft);
    val = n >= 16 ? 0 : (shft < 0 ? val >> n : (val << n) & 0xFFFF);
    a.az = val == 0;
    a.an = val >> 15;
    set_v(a, false);
  } else if (shft <= 0) {
    val = uint32_t(ashiftrt(a, val, unsigned(-shft), 16)) & 0xFFFF;
  } else {
    const uint32_t before = val;
    val = uint32_t(lshift(a, val, unsigned(shft), 16, f.sop == 1, true));
    sign_change_overflow(a, before, val, 16);
  }
  write_half(cpu, f.dst0, f.HLs & 2, val);
}

// Rd = ASHIFT/LSHIFT Rs BY Rt.L (V[,S]) (sopcde 1).
void shift_vector_by_reg(Cpu& cpu, const ShiftFields& f) {
  Astat& a = cpu.s.astat;
  const int shft = reg_shift(cpu, f.src0);
  const uint32_t src = cpu.dreg(f.src1);
  uint32_t lanes[2] = {src & 0xFFFF, src >> 16};
  const uint32_t before[2] = {lanes[0], lanes[1]};
  FlagSnapshot first(a);
  for (unsigned n = 0; n < 2; ++n) {
    if (n == 1) first = FlagSnapshot(a);
    if (f.sop == 2) {
      lanes[n] = uint32_t(shft <= 0 ? lshiftrt(a, lanes[n], unsigned(-shft), 16)
                                    : lshift(a, lanes[n], unsigned(shft), 16, false, false));
    } else if (shft <= 0) {
      lanes[n] = uint32_t(ashiftrt(a, lanes[n], unsigned(-shft), 16)) & 0xFFFF;
    } else {
      lanes[n] = uint32_t(lshift(a, lanes[n], unsigned(shft), 16, f.sop == 1, true));
    }
  }
  if (f.sop != 2 && shft > 0) {
    if (((before[0] ^ lanes[0]) | (before[1] ^ lanes[1])) & 0x8000) set_v_sticky(a, true);
  }
  first.merge_into(a);
  cpu.set_dreg(f.dst0, lanes[1] << 16 | lanes[0]);
}

// Rd = ASHIFT/LSHIFT Rs BY Rt.L [(S)] (sopcde 2, sop 0-2).
void shift32_by_reg(Cpu& cpu, const ShiftFields& f) {
  Astat& a = cpu.s.astat;
  const int shft = reg_shift(cpu, f.src0);
  const uint32_t v = cpu.dreg(f.src1);
  uint32_t r;
  if (shft < 0) {
    r = uint32_t(f.sop == 2 ? lshiftrt(a, v, unsigned(-shft), 32)
                            : ashiftrt(a, v, unsigned(-shft), 32));
  } else {
    r = uint32_t(lshift(a, v, unsigned(shft), 32, f.sop == 1, true));
    sign_change_overflow(a, v, r, 32);
  }
  cpu.set_dreg(f.dst0, r);
}

// An = ROT/ASHIFT/LSHIFT An BY Rt.L (sopcde 3).
void shift_acc_by_reg(Cpu& cpu, const ShiftFields& f) {
  CpuState& s = cpu.s;
  const unsigned n = f.HLs;
  if (f.sop == 2) {
    const int shift = sext(cpu.dreg(f.src0) & 0x3F, 6);
    unsigned cc = s.astat.cc;
    set_acc_bits(s, n, rotate(acc_raw(s, n), shift, 40, &cc));
    if (shift) s.astat.cc = uint8_t(cc);
    return;
  }
  const int shft = reg_shift(cpu, f.src0);
  uint64_t r;
  if (f.sop == 0) {
    const uint64_t acc = uint64_t(s.acc(n));
    r = shft <= 0 ? ashiftrt(s.astat, acc, unsigned(-shft), 40)
                  : lshift(s.astat, acc, unsigned(shft), 40, false, false);
  } else {
    const uint64_t acc = acc_raw(s, n);
    r = shft <= 0 ? lshiftrt(s.astat, acc, unsigned(-shft), 40)
                  : lshift(s.astat, acc, unsigned(shft), 40, false, false);
  }
  set_acc_bits(s, n, r);
  if (n == 0) {
    s.astat.av0 = 0;
  } else {
    s.astat.av1 = 0;
  }
}

// Rd.L = EXPADJ (...) (sopcde 7): the smaller of a SIGNBITS count and Rt.L.
void expadj(Cpu& cpu, const ShiftFields& f) {
  const uint32_t v = cpu.dreg(f.src1);
  const uint16_t limit = uint16_t(cpu.dreg(f.src0));
  uint16_t r;
  switch (f.sop) {
    case 0: {
      const uint16_t sb = uint16_t(signbits(v, 32));
      r = (sb & 0x1F) < (limit & 0x1F) ? sb : limit;
      break;
    }
    case 1: {
      const uint16_t hi = uint16_t(signbits(v >> 16, 16)), lo = uint16_t(signbits(v, 16));
      const uint16_t best = (hi & 0xF) < (lo & 0xF) ? hi : lo;
      r = (best & 0xF) < (limit & 0xF) ? best : limit;
      break;
    }
    default: {
      const uint16_t sb = uint16_t(signbits(f.sop == 2 ? v : v >> 16, 16));
      r = (sb & 0xF) < (limit & 0xF) ? sb : limit;
      break;
    }
  }
  cpu.set_dreg_lo(f.dst0, r);
}

// BITMUX (Rs, Rt, A0) (ASR/ASL) (sopcde 8).
void bitmux(Cpu& cpu, const ShiftFields& f) {
  if (f.src0 == f.src1) cpu.illegal_combination();
  CpuState& s = cpu.s;
  const uint64_t acc = acc_raw(s, 0);
  const uint32_t s0 = cpu.dreg(f.src0), s1 = cpu.dreg(f.src1);
  if (f.sop == 0) {
    set_acc_bits(s, 0, acc >> 2 | uint64_t(s0 & 1) << 38 | uint64_t(s1 & 1) << 39);
    cpu.set_dreg(f.src0, s0 >> 1);
    cpu.set_dreg(f.src1, s1 >> 1);
  } else {
    set_acc_bits(s, 0, acc << 2 | (s0 >> 31) | ((s1 >> 30) & 2));
    cpu.set_dreg(f.src0, s0 << 1);
    cpu.set_dreg(f.src1, s1 << 1);
  }
}

// VIT_MAX (sopcde 9): select the larger of each pair of halves and record
// the decision bits in A0.
void vit_max(Cpu& cpu, const ShiftFields& f) {
  CpuState& s = cpu.s;
  const bool asr = f.sop & 1;
  const auto high_wins = [](uint32_t v) {
    return ((int32_t(int16_t(v >> 16)) - int16_t(v)) & 0x8000) == 0;
  };
  if (f.sop < 2) {  // Rd.L = VIT_MAX (Rs) (ASL/ASR)
    const uint32_t v = cpu.dreg(f.src1);
    uint64_t acc = acc_raw(s, 0);
    acc = asr ? (acc & 0xFEFFFFFFFFull) >> 1 : acc << 1;
    const bool hw = high_wins(v);
    if (hw) acc |= asr ? 0x80000000u : 1;
    set_acc_bits(s, 0, acc);
    cpu.set_dreg_lo(f.dst0, uint16_t(hw ? v >> 16 : v));
    return;
  }
  // Rd = VIT_MAX (Rs, Rt) (ASL/ASR)
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  int64_t acc = s.acc(0);
  acc = asr ? acc >> 2 : int64_t(uint64_t(acc) << 2);
  const bool hw0 = high_wins(a), hw1 = high_wins(b);
  if (hw0) acc |= asr ? 0x40000000 : 2;
  if (hw1) acc |= asr ? 0x80000000ll : 1;
  set_acc_bits(s, 0, uint64_t(acc));
  const uint32_t out0 = (hw0 ? a >> 16 : a) & 0xFFFF, out1 = (hw1 ? b >> 16 : b) & 0xFFFF;
  cpu.set_dreg(f.dst0, out1 << 16 | out0);
}

// EXTRACT/DEPOSIT (sopcde 10). Rt.L holds the field: length in bits 4..0,
// position in bits 12..8; DEPOSIT takes the field itself from Rt.H.
void bitfield(Cpu& cpu, const ShiftFields& f) {
  const uint32_t ctl = cpu.dreg(f.src0), src = cpu.dreg(f.src1);
  const unsigned len = ctl & 0x1F, pos = (ctl >> 8) & 0x1F;
  uint32_t r;
  if (f.sop < 2) {  // EXTRACT (Z/X)
    const uint32_t mask = (uint32_t(1) << len) - 1;
    r = (src >> pos) & mask;
    if (f.sop == 1 && len && ((r >> (len - 1)) & 1)) r |= ~mask;
  } else {  // DEPOSIT [(X)]
    const unsigned flen = len < 16 ? len : 16;
    uint32_t mask = (uint32_t(1) << flen) - 1;
    uint32_t fg = (ctl >> 16) & mask;
    if (f.sop == 3) {  // sign-extend the field over everything above it
      mask = ~0u;
      // Longer fields than the 16 bits Rt.H holds deposit zeros (as the GNU sim).
      fg = len > 16 ? 0 : uint32_t(int32_t(int16_t(uint16_t(fg << (16 - len)))) >> (16 - len));
    }
    r = (src & ~(mask << pos)) | (fg << pos);
  }
  Astat& a = cpu.s.astat;
  set_nz32(a, r);
  set_ac0(a, false);
  set_v(a, false);
  cpu.set_dreg(f.dst0, r);
}

// The BXOR family (sopcde 11/12): parities of A0 AND Rs / A0 AND A1.
void bxor(Cpu& cpu, const ShiftFields& f) {
  CpuState& s = cpu.s;
  const uint64_t a0 = acc_raw(s, 0);
  if (f.sopcde == 11) {
    // Rd.L = CC = BXORSHIFT (A0, Rs) / BXOR (A0, Rs)
    const uint64_t acc = f.sop == 0 ? a0 << 1 : a0;
    s.astat.cc = uint8_t(and_parity(acc, cpu.dreg(f.src0)));
    cpu.set_dreg(f.dst0, set_lo(cpu.dreg(f.dst0), s.astat.cc));
    if (f.sop == 0) set_acc_bits(s, 0, acc);
    return;
  }
  const unsigned p = and_parity(a0, acc_raw(s, 1)) ^ s.astat.cc;
  if (f.sop == 0) {  // A0 = BXORSHIFT (A0, A1, CC)
    set_acc_bits(s, 0, a0 << 1 | p);
  } else {  // Rd.L = CC = BXOR (A0, A1, CC)
    s.astat.cc = uint8_t(p);
    cpu.set_dreg(f.dst0, set_lo(cpu.dreg(f.dst0), p));
  }
}

// dsp32shift: shifts by register and the bit-field operations.
void exec_shift(Cpu& cpu, const ShiftFields& f) {
  const unsigned sop = f.sop, op = f.sopcde;
  if (op == 0 && sop != 3) return shift_half_by_reg(cpu, f);
  if (op == 3 && sop != 3 && f.HLs < 2) return shift_acc_by_reg(cpu, f);
  if (f.HLs != 0 || op == 0 || op == 3) cpu.illegal_instruction();
  const uint32_t a = cpu.dreg(f.src0), b = cpu.dreg(f.src1);
  switch (op) {
    case 1:
      if (sop == 3) break;
      return shift_vector_by_reg(cpu, f);
    case 2:
      if (sop == 3) {  // Rd = ROT Rs BY Rt.L
        const int shift = sext(a & 0x3F, 6);
        unsigned cc = cpu.s.astat.cc;
        cpu.set_dreg(f.dst0, uint32_t(rotate(b, shift, 32, &cc)));
        if (shift) cpu.s.astat.cc = uint8_t(cc);
        return;
      }
      return shift32_by_reg(cpu, f);
    case 4: {  // Rd = PACK (Rs.H/L, Rt.H/L)
      const uint32_t lo = (sop & 1) ? a >> 16 : a, hi = (sop & 2) ? b >> 16 : b;
      cpu.set_dreg(f.dst0, hi << 16 | (lo & 0xFFFF));
      return;
    }
    case 5:  // Rd.L = SIGNBITS Rs / Rs.L / Rs.H
      if (sop == 3) break;
      cpu.set_dreg_lo(f.dst0,
                      uint16_t(sop == 0 ? signbits(b, 32) : signbits(sop == 1 ? b : b >> 16, 16)));
      return;
    case 6:
      if (sop < 2) {  // Rd.L = SIGNBITS An
        cpu.set_dreg_lo(f.dst0, uint16_t(signbits(acc_raw(cpu.s, sop), 40)));
        return;
      }
      if (sop == 3) {  // Rd.L = ONES Rs
        cpu.set_dreg_lo(f.dst0, uint16_t(std::popcount(b)));
        return;
      }
      break;
    case 7: return expadj(cpu, f);
    case 8:
      if (sop >= 2) break;
      return bitmux(cpu, f);
    case 9: return vit_max(cpu, f);
    case 10: return bitfield(cpu, f);
    case 11:
    case 12:
      if (sop >= 2) break;
      return bxor(cpu, f);
    case 13: {  // Rd = ALIGN8/16/24 (Rs, Rt)
      if (sop == 3) break;
      const unsigned sh = (sop + 1) * 8;
      cpu.set_dreg(f.dst0, b << (32 - sh) | a >> sh);
      return;
    }
    default: break;
  }
  cpu.illegal_instruction();
}

// --- shifts by immediate ------------------------------------------------------------

// Rd.H/L = Rs.H/L >>> / << / >> imm [(S)] (sopcde 0).
void shift_half_imm(Cpu& cpu, const ShiftFields& f, unsigned immag, unsigned newimmag, bool bit8) {
  Astat& a = cpu.s.astat;
  const uint32_t in = (cpu.dreg(f.src1) >> ((f.HLs & 1) ? 16 : 0)) & 0xFFFF;
  uint32_t r;
  if (f.sop == 0) {
    // >>> by 17..31 encodes a left shift by 32 - n.
    if (newimmag > 16) {
      r = uint32_t(lshift(a, in, 16 - (newimmag & 0xF), 16, false, true));
      sign_change_overflow(a, in, r, 16);
    } else {
      r = uint32_t(ashiftrt(a, in, newimmag, 16));
    }
  } else if (f.sop == 1 && !bit8) {
    r = uint32_t(lshift(a, in, immag, 16, true, true));
  } else if (f.sop == 1) {
    if (newimmag > 16) {
      r = half_shift_left_sat_by_right(a, in, newimmag);
    } else {
      r = uint32_t(ashiftrt(a, in, newimmag, 16));
    }
  } else if (f.sop == 2 && bit8) {
    r = uint32_t(lshiftrt(a, in, newimmag, 16));
  } else if (f.sop == 2) {
    r = uint32_t(lshift(a, in, immag, 16, false, true));
  } else {
    cpu.illegal_instruction();
  }
  write_half(cpu, f.dst0, f.HLs & 2, r);
}

// An = An >>> / << / >> imm, An = ROT An BY imm (sopcde 3).
void shift_acc_imm(Cpu& cpu, const ShiftFields& f, unsigned immag, unsigned newimmag, bool bit8) {
  CpuState& s = cpu.s;
  const unsigned n = f.HLs;
  if (f.sop == 2) {
    const int shift = sext(immag, 6);
    unsigned cc = s.astat.cc;
    set_acc_bits(s, n, rotate(acc_raw(s, n), shift, 40, &cc));
    if (shift) s.astat.cc = uint8_t(cc);
    return;
  }
  uint64_t r;
  if (f.sop == 0 && bit8) {  // arithmetic right by 1..32
    r = uint64_t(s.acc(n) >> newimmag);
  } else {
    const uint64_t acc = acc_raw(s, n);
    if (f.sop == 0) {
      r = acc << immag;
    } else if (newimmag <= 32) {
      r = acc >> newimmag;
    } else {  // >> by 33..63 encodes a left shift
      r = acc << (32 - (newimmag & 0x1F));
    }
  }
  set_acc_bits(s, n, r);
  s.astat.an = (r >> 39) & 1;
  s.astat.az = (r & kMask40) == 0;
  if (n == 0) {
    s.astat.av0 = 0;
  } else {
    s.astat.av1 = 0;
  }
}

// Rd = Rs <</>>/>>> imm (V[,S]) on both halves (sopcde 1).
void shift_vector_imm(Cpu& cpu, const ShiftFields& f, unsigned immag, unsigned newimmag,
                      bool bit8) {
  Astat& a = cpu.s.astat;
  const uint32_t src = cpu.dreg(f.src1);
  uint32_t lanes[2] = {src >> 16, src & 0xFFFF};  // high half first, as the flags merge
  FlagSnapshot first(a);
  bool sign_check = false;
  for (unsigned k = 0; k < 2; ++k) {
    if (k == 1) first = FlagSnapshot(a);
    uint32_t& v = lanes[k];
    if (f.sop == 1 && !bit8) {  // << (V,S), or >>> for negative counts
      const int count = sext(immag, 5);
      v = uint32_t(count >= 0 ? lshift(a, v, unsigned(count), 16, true, true)
                              : ashiftrt(a, v, unsigned(-count), 16)) &
          0xFFFF;
    } else if (f.sop == 2 && bit8) {  // >> (V)
      v = uint32_t(lshiftrt(a, v, unsigned(sext(newimmag, 5)), 16));
    } else if (f.sop == 2) {  // << (V)
      v = uint32_t(lshift(a, v, unsigned(sext(immag, 5)), 16, false, true));
    } else if (f.sop != 3) {  // >>> (V) or, with bit 8, (V,S); 17..31 encode left shifts
      if (newimmag > 16) {
        v = uint32_t(lshift(a, v, 16 - (newimmag & 0xF), 16, false, true));
        sign_check = true;
      } else {
        v = uint32_t(ashiftrt(a, v, newimmag, 16)) & 0xFFFF;
      }
    } else {
      cpu.illegal_instruction();
    }
  }
  if (sign_check && (((src >> 16) ^ lanes[0]) | ((src & 0xFFFF) ^ lanes[1])) & 0x8000)
    set_v_sticky(a, true);
  first.merge_into(a);
  cpu.set_dreg(f.dst0, lanes[0] << 16 | lanes[1]);
}

// Rd = Rs << / >> / >>> imm, ROT (sopcde 2).
void shift32_imm(Cpu& cpu, const ShiftFields& f, unsigned immag, unsigned newimmag) {
  Astat& a = cpu.s.astat;
  const uint32_t v = cpu.dreg(f.src1);
  uint32_t r;
  switch (f.sop) {
    case 0: {  // >>>, or << for negative counts
      const int count = sext(newimmag, 6);
      r = uint32_t(count < 0 ? lshift(a, v, unsigned(-count), 32, false, true)
                             : ashiftrt(a, v, unsigned(count), 32));
      break;
    }
    case 1: {  // << (S), or >>> for negative counts
      const int count = sext(immag, 6);
      r = uint32_t(count < 0 ? ashiftrt(a, v, unsigned(-count), 32)
                             : lshift(a, v, unsigned(count), 32, true, true));
      break;
    }
    case 2: {  // >>, or << for negative counts
      const int count = sext(newimmag, 6);
      r = uint32_t(count < 0 ? lshift(a, v, unsigned(-count), 32, false, true)
                             : lshiftrt(a, v, unsigned(count), 32));
      break;
    }
    default: {
      const int shift = sext(immag, 6);
      unsigned cc = a.cc;
      r = uint32_t(rotate(v, shift, 32, &cc));
      if (shift) a.cc = uint8_t(cc);
      break;
    }
  }
  cpu.set_dreg(f.dst0, r);
}

ShiftFields shift_fields(const Insn& insn) {
  return {field(insn.iw0, 0, 5), field(insn.iw1, 14, 2), field(insn.iw1, 12, 2),
          field(insn.iw1, 9, 3), field(insn.iw1, 3, 3),  field(insn.iw1, 0, 3)};
}

// The fast engine's form of shift32_imm (fast_forms.cc): a = Rd, b = Rs,
// imm = the signed count the sop reads (immag for sop 1, newimmag else).
template <bool kDirect, unsigned kSop>
void fast_shift32_imm(Cpu& cpu, const FastInsn& x) {
  Astat& a = cpu.s.astat;
  const uint32_t v = cpu.s.dpreg[x.b];
  const int count = int32_t(x.imm);
  uint32_t r;
  if constexpr (kSop == 0) {
    r = uint32_t(count < 0 ? lshift(a, v, unsigned(-count), 32, false, true)
                           : ashiftrt(a, v, unsigned(count), 32));
  } else if constexpr (kSop == 1) {
    r = uint32_t(count < 0 ? ashiftrt(a, v, unsigned(-count), 32)
                           : lshift(a, v, unsigned(count), 32, true, true));
  } else if constexpr (kSop == 2) {
    r = uint32_t(count < 0 ? lshift(a, v, unsigned(-count), 32, false, true)
                           : lshiftrt(a, v, unsigned(count), 32));
  } else {
    unsigned cc = a.cc;
    r = uint32_t(rotate(v, count, 32, &cc));
    if (count) a.cc = uint8_t(cc);
  }
  cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], r);
}

// The fast engine's forms of shift_half_imm, one per branch of it: a = Rd,
// b = Rs, c = 1 for Rs.H, d = 1 for Rd.H, imm = the magnitude the branch
// uses (immag or newimmag).
enum HalfShift : unsigned {
  kHalfAshiftLeft,           // sop 0, >>> by 17..31: a left shift by 32 - n
  kHalfAshiftRight,          // sop 0, sop 1 with bit 8 and a magnitude up to 16
  kHalfShiftLeftSat,         // sop 1, << (S)
  kHalfShiftLeftSatByRight,  // sop 1 with bit 8, magnitude above 16
  kHalfLshiftRight,          // sop 2 with bit 8
  kHalfLshiftLeft,           // sop 2, <<
};

template <bool kDirect, HalfShift kForm>
void fast_shift_half_imm(Cpu& cpu, const FastInsn& x) {
  Astat& a = cpu.s.astat;
  const uint32_t in = (cpu.s.dpreg[x.b] >> (x.c ? 16 : 0)) & 0xFFFF;
  const unsigned n = x.imm;
  uint32_t r;
  if constexpr (kForm == kHalfAshiftLeft) {
    r = uint32_t(lshift(a, in, 16 - (n & 0xF), 16, false, true));
    sign_change_overflow(a, in, r, 16);
  } else if constexpr (kForm == kHalfAshiftRight) {
    r = uint32_t(ashiftrt(a, in, n, 16));
  } else if constexpr (kForm == kHalfShiftLeftSat) {
    r = uint32_t(lshift(a, in, n, 16, true, true));
  } else if constexpr (kForm == kHalfShiftLeftSatByRight) {
    r = half_shift_left_sat_by_right(a, in, n);
  } else if constexpr (kForm == kHalfLshiftRight) {
    r = uint32_t(lshiftrt(a, in, n, 16));
  } else {
    r = uint32_t(lshift(a, in, n, 16, false, true));
  }
  cpu.write_dreg_half<kDirect>(x.a, x.d, uint16_t(r));
}

template <bool kDirect>
FastFn shift_half_imm_fn(HalfShift form) {
  static constexpr FastFn kForms[6] = {fast_shift_half_imm<kDirect, kHalfAshiftLeft>,
                                       fast_shift_half_imm<kDirect, kHalfAshiftRight>,
                                       fast_shift_half_imm<kDirect, kHalfShiftLeftSat>,
                                       fast_shift_half_imm<kDirect, kHalfShiftLeftSatByRight>,
                                       fast_shift_half_imm<kDirect, kHalfLshiftRight>,
                                       fast_shift_half_imm<kDirect, kHalfLshiftLeft>};
  return kForms[form];
}

}  // namespace

FastFn select_dsp32shiftimm_fast(const Insn& insn, bool direct, FastInsn& x) {
  const ShiftFields f = shift_fields(insn);
  if (f.sopcde == 0) {
    // exec_dsp32shiftimm's path to shift_half_imm (sop 3 is illegal there).
    const unsigned immag = field(insn.iw1, 3, 6);
    const unsigned newimmag = (64 - immag) & 0x3F;
    const bool bit8 = field(insn.iw1, 8, 1);
    HalfShift form;
    if (f.sop == 0) {
      form = newimmag > 16 ? kHalfAshiftLeft : kHalfAshiftRight;
    } else if (f.sop == 1 && !bit8) {
      form = kHalfShiftLeftSat;
    } else if (f.sop == 1) {
      form = newimmag > 16 ? kHalfShiftLeftSatByRight : kHalfAshiftRight;
    } else if (f.sop == 2) {
      form = bit8 ? kHalfLshiftRight : kHalfLshiftLeft;
    } else {
      return nullptr;
    }
    const bool uses_immag = form == kHalfShiftLeftSat || form == kHalfLshiftLeft;
    x.a = uint8_t(f.dst0);
    x.b = uint8_t(f.src1);
    x.c = uint8_t(f.HLs & 1);
    x.d = uint8_t((f.HLs & 2) ? 1 : 0);
    x.imm = uses_immag ? immag : newimmag;
    return direct ? shift_half_imm_fn<true>(form) : shift_half_imm_fn<false>(form);
  }
  // exec_dsp32shiftimm's path to shift32_imm.
  if (f.sopcde != 2 || f.HLs != 0) return nullptr;
  const unsigned immag = field(insn.iw1, 3, 6);
  const unsigned newimmag = (64 - immag) & 0x3F;
  x.a = uint8_t(f.dst0);
  x.b = uint8_t(f.src1);
  x.imm = uint32_t(sext(f.sop & 1 ? immag : newimmag, 6));  // ROT (sop 3) reads immag too
  static constexpr FastFn kDirectForms[4] = {fast_shift32_imm<true, 0>, fast_shift32_imm<true, 1>,
                                             fast_shift32_imm<true, 2>, fast_shift32_imm<true, 3>};
  static constexpr FastFn kQueuedForms[4] = {fast_shift32_imm<false, 0>, fast_shift32_imm<false, 1>,
                                             fast_shift32_imm<false, 2>,
                                             fast_shift32_imm<false, 3>};
  return (direct ? kDirectForms : kQueuedForms)[f.sop];
}

void exec_dsp32shift(Cpu& cpu, const Insn& insn) { exec_shift(cpu, shift_fields(insn)); }

void exec_dsp32shiftimm(Cpu& cpu, const Insn& insn) {
  const ShiftFields f = shift_fields(insn);
  const unsigned immag = field(insn.iw1, 3, 6);
  const unsigned newimmag = (64 - immag) & 0x3F;  // the magnitude of a right shift
  const bool bit8 = field(insn.iw1, 8, 1);
  if (f.sopcde == 0) return shift_half_imm(cpu, f, immag, newimmag, bit8);
  if (f.sopcde == 3 && f.HLs < 2 && (f.sop == 2 || f.sop == 0 || f.sop == 1))
    return shift_acc_imm(cpu, f, immag, newimmag, bit8);
  if (f.HLs != 0) cpu.illegal_instruction();
  if (f.sopcde == 1) return shift_vector_imm(cpu, f, immag, newimmag, bit8);
  if (f.sopcde == 2) return shift32_imm(cpu, f, immag, newimmag);
  cpu.illegal_instruction();
}

}  // namespace orgsim::isa
