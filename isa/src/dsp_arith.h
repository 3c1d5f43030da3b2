// Saturation, flag and byte-lane helpers shared by the dsp32alu and
// dsp32shift/dsp32shiftimm semantics (sem_dsp_alu.cc, sem_dsp_shift.cc).
// The arithmetic follows the BF53x hardware as modelled by the GNU sim,
// including its corner cases (which flags a (S)/(ASR)/(ASL) form updates).
#pragma once

#include <cstdint>

#include "orgsim/isa/state.h"

namespace orgsim::isa::dsp {

constexpr uint64_t kMask40 = 0xFFFFFFFFFFull;
constexpr int64_t kMax40 = (int64_t(1) << 39) - 1;
constexpr int64_t kMin40 = -(int64_t(1) << 39);

// --- ASTAT writes ------------------------------------------------------------
// AC0 and V are mirrored in their *_COPY bits on every write.
inline void set_ac0(Astat& a, bool c) { a.ac0 = a.ac0_copy = c; }
inline void set_v(Astat& a, bool v) { a.v = a.v_copy = v; }
// V with its sticky VS.
inline void set_v_sticky(Astat& a, bool v) {
  a.v = a.v_copy = v;
  if (v) a.vs = 1;
}
inline void set_av(Astat& a, unsigned n, bool v) {
  if (n == 0) {
    a.av0 = v;
    if (v) a.av0s = 1;
  } else {
    a.av1 = v;
    if (v) a.av1s = 1;
  }
}
inline void set_nz32(Astat& a, uint32_t v) {
  a.az = v == 0;
  a.an = v >> 31;
}
// AZ/AN of a 2x16 result: either half zero / either half negative.
inline void set_nz2x16(Astat& a, uint32_t v) {
  a.az = (v & 0xFFFF) == 0 || (v >> 16) == 0;
  a.an = ((v >> 15) & 1) || (v >> 31);
}

// --- saturation --------------------------------------------------------------
inline uint32_t sat_s16(int64_t v, uint32_t* ovf = nullptr) {
  if (v < -0x8000) {
    if (ovf) *ovf = 1;
    return 0x8000;
  }
  if (v > 0x7FFF) {
    if (ovf) *ovf = 1;
    return 0x7FFF;
  }
  return uint32_t(v) & 0xFFFF;
}
inline uint32_t sat_s32(int64_t v, uint32_t* ovf = nullptr) {
  if (v < -0x80000000ll) {
    if (ovf) *ovf = 1;
    return 0x80000000u;
  }
  if (v > 0x7FFFFFFFll) {
    if (ovf) *ovf = 1;
    return 0x7FFFFFFFu;
  }
  return uint32_t(v);
}
inline uint32_t sat_u16(uint64_t v) { return v > 0xFFFF ? 0xFFFF : uint32_t(v); }
inline int64_t sat_s40(int64_t v, bool* ovf = nullptr) {
  const bool o = v < kMin40 || v > kMax40;
  if (ovf) *ovf = o;
  return v < kMin40 ? kMin40 : v > kMax40 ? kMax40 : v;
}

// --- 16-bit add/subtract -------------------------------------------------------
// Flags of one or more 16-bit lanes, OR-accumulated the way the vector
// instructions merge them.
struct Lane16 {
  uint32_t carry = 0, ovf = 0, zero = 0, neg = 0;
};

enum Scale : unsigned { kScaleNone = 0, kScaleAsr = 2, kScaleAsl = 3 };

// a + b on 16-bit lanes with optional saturation and the (ASR)/(ASL) scaling
// of the quad add/subtract forms. Returns the 16-bit result.
inline uint32_t add16(uint32_t a, uint32_t b, bool sat, unsigned scale, Lane16& f) {
  a &= 0xFFFF;
  b &= 0xFFFF;
  const unsigned sa = a >> 15, sb = b >> 15;
  int64_t v = int64_t(int16_t(a)) + int16_t(b);
  if (scale == kScaleAsr) {
    // Each operand pre-shifted arithmetically, the dropped LSBs carried in.
    v = (a >> 1) + (a & 0x8000) + (b >> 1) + (b & 0x8000) + (((a & 1) + (b & 1)) >> 1);
    if (v & 0x8000) v |= -int64_t(0x8000);
  } else if (scale == kScaleAsl) {
    v *= 2;
  }
  const unsigned sn = (v >> 15) & 1;
  uint32_t ovf = (sa ^ sn) & (sb ^ sn);
  if (v > 0xFFFF) ovf = 1;
  if (sat) v = sat_s16(v);
  f.neg |= (v >> 15) & 1;
  f.ovf |= ovf;
  f.zero |= (v & 0xFFFF) == 0;
  f.carry |= uint16_t(~a) < b;
  return uint32_t(v) & 0xFFFF;
}

// a - b on 16-bit lanes; see add16.
inline uint32_t sub16(uint32_t a, uint32_t b, bool sat, unsigned scale, Lane16& f) {
  a &= 0xFFFF;
  b &= 0xFFFF;
  const unsigned sa = a >> 15, sb = b >> 15;
  int64_t v = int64_t(int16_t(a)) - int16_t(b);
  unsigned sn = (v >> 15) & 1;
  uint32_t ovf = (sa ^ sb) & (sn ^ sa);
  if (scale == kScaleAsr) {
    if (sat) {
      v = int64_t((a >> 1) + (a & 0x8000)) - int64_t((b >> 1) + (b & 0x8000)) +
          (int64_t(a & 1) - int64_t(b & 1));
    } else {
      // The 17-bit difference shifted right: bit 15 is the true sign.
      v = (v & 0xFFFF) >> 1;
      if ((!sa && !sb && sn) || (sa && !sb && !sn) || (sa && sb && sn) || (sa && !sb && sn))
        v |= 0x8000;
    }
    if (v & 0x8000) v |= -int64_t(0x8000);
    sn = (v >> 15) & 1;
    ovf = (sa ^ sb) & (sn ^ sa);
  } else if (scale == kScaleAsl) {
    v *= 2;
    if (v > 0x7FFF || v < -0xFFFF) ovf = 1;
  }
  if (sat) v = sat_s16(v);
  f.neg |= (v >> 15) & 1;
  f.zero |= (v & 0xFFFF) == 0;
  f.ovf |= ovf;
  f.carry |= b <= a;
  return uint32_t(v) & 0xFFFF;
}

// --- 32-bit add/subtract -------------------------------------------------------
// Sets AN, AZ, V/VS and (with `carry`) AC0; returns the (saturated) sum.
inline uint32_t add32(Astat& f, uint32_t a, uint32_t b, bool carry, bool sat) {
  uint32_t v = a + b;
  const bool ovf = ((a ^ v) & (b ^ v)) >> 31;
  if (sat && ovf) v = (v >> 31) ? 0x7FFFFFFFu : 0x80000000u;
  f.an = v >> 31;
  set_v_sticky(f, ovf);
  f.az = v == 0;
  if (carry) set_ac0(f, ~a < b);
  return v;
}

// a - b. The `parallel` form (the second half of R = R + R, R = R - R) only
// ever raises the flags the first half computed.
inline uint32_t sub32(Astat& f, uint32_t a, uint32_t b, bool carry, bool sat, bool parallel) {
  uint32_t v = a - b;
  const bool ovf = ((a ^ b) & (v ^ a)) >> 31;
  if (sat && ovf) v = (v >> 31) ? 0x7FFFFFFFu : 0x80000000u;
  const bool neg = v >> 31;
  if (!parallel || neg) f.an = neg;
  if (ovf) f.vs = 1;
  if (!parallel || ovf) set_v(f, ovf);
  if (!parallel || v == 0) f.az = v == 0;
  if (carry && (!parallel || b <= a)) set_ac0(f, b <= a);
  return v;
}

// --- accumulators ----------------------------------------------------------------
// The 40 bits of An zero-extended.
inline uint64_t acc_raw(const CpuState& s, unsigned n) {
  return uint64_t(s.ax[n] & 0xFF) << 32 | s.aw[n];
}
// Stores the low 40 bits of v in An.
inline void set_acc_bits(CpuState& s, unsigned n, uint64_t v) { s.set_acc(n, int64_t(v)); }

// Rounds bits 15..0 away to nearest, ties to even (the ALU's RND16), keeping
// the value's scale: returns v >> 16 arithmetically.
inline int64_t rnd16(int64_t v) {
  const uint64_t frac = uint64_t(v) & 0xFFFF;
  if (frac > 0x8000 || (frac == 0x8000 && (v & 0x10000))) v += 0x8000;
  return v >> 16;
}

// --- byte lanes (BYTEOPxP, SAA, BYTEUNPACK) ---------------------------------------
// Bytes [aln, aln+4) of the 64-bit pair hi:lo.
inline uint32_t align_bytes(uint32_t lo, uint32_t hi, unsigned aln) {
  aln &= 3;
  return aln == 0 ? lo : (lo >> (8 * aln)) | (hi << (32 - 8 * aln));
}
inline uint32_t byte_of(uint32_t v, unsigned n) { return (v >> (8 * n)) & 0xFF; }

}  // namespace orgsim::isa::dsp
