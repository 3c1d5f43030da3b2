// Arithmetic of the two multiplier/accumulator units (dsp32mac, dsp32mult):
// 16x16 products, 40-bit accumulation with the per-mode saturation, and the
// extraction of 16- or 32-bit results with rounding. Pure functions; the
// semantic routines in sem_dsp_mac.cc decide what gets written.
//
// Values travel as 64-bit two's-complement words: a signed-mode accumulator is
// sign-extended from bit 39, an unsigned-mode one zero-extended.
#pragma once

#include <cstdint>

namespace orgsim::isa::mac {

// The mmod field (M_* in include/opcode/bfin.h).
enum Mode : unsigned {
  kFrac = 0,   // signed fraction (default)
  kS2RND = 1,  // signed fraction, scaled by 2 on extraction
  kT = 2,      // signed fraction, truncated extraction
  kW32 = 3,    // signed fraction, 32-bit accumulator saturation
  kFU = 4,     // unsigned fraction
  kTFU = 6,    // unsigned fraction, truncated
  kIS = 8,     // signed integer
  kISS2 = 9,   // signed integer, scaled by 2 on extraction
  kIH = 11,    // signed integer, high half extracted
  kIU = 12,    // unsigned integer
};

constexpr bool in_set(unsigned mode, unsigned mask) { return (mask >> mode) & 1; }

// Modes whose operands and accumulator are two's complement.
constexpr bool is_signed(unsigned mode) {
  return in_set(mode, 1u << kFrac | 1u << kIS | 1u << kT | 1u << kS2RND | 1u << kISS2 | 1u << kIH |
                          1u << kW32);
}
// Modes a 32-bit (register pair) result can be extracted in.
constexpr bool extracts_fullword(unsigned mode) {
  return in_set(mode, 1u << kFrac | 1u << kIS | 1u << kIU | 1u << kFU | 1u << kS2RND | 1u << kISS2);
}
// Modes accepted by the multiply-to-register forms (is_macmod_pmove/hmove).
constexpr bool pair_move_mode(unsigned mode) {
  return in_set(mode, 1u << kFrac | 1u << kIS | 1u << kFU | 1u << kS2RND | 1u << kISS2 | 1u << kIU);
}
constexpr bool half_move_mode(unsigned mode) {
  return in_set(mode, 1u << kFrac | 1u << kIS | 1u << kFU | 1u << kIU | 1u << kT | 1u << kTFU |
                          1u << kS2RND | 1u << kISS2 | 1u << kIH);
}

constexpr uint64_t sext_from(uint64_t v, unsigned bits) {
  return uint64_t(int64_t(v << (64 - bits)) >> (64 - bits));
}
constexpr int64_t as_signed(uint64_t v) { return int64_t(v); }

struct Product {
  uint64_t value;
  bool saturated;  // fractional -1 * -1
};

// One multiplier. `mixed` (the MM option, MAC1 only) makes the first operand
// signed and the second unsigned, and disables the fractional shift.
constexpr Product multiply(uint16_t a, uint16_t b, unsigned mode, bool mixed) {
  const bool sign_a = mixed || is_signed(mode);
  const bool sign_b = !mixed && is_signed(mode);
  const uint32_t x = sign_a ? uint32_t(int32_t(int16_t(a))) : a;
  const uint32_t y = sign_b ? uint32_t(int32_t(int16_t(b))) : b;
  uint32_t p = x * y;
  bool sat = false;
  if (!mixed && in_set(mode, 1u << kFrac | 1u << kT | 1u << kS2RND | 1u << kW32)) {
    if (p == 0x40000000u) {
      // 0x8000 * 0x8000 is +1.0, which a 1.31 product cannot hold.
      p = mode == kW32 ? 0x7FFFFFFFu : 0x80000000u;
      sat = true;
    } else {
      p <<= 1;
    }
  }
  uint64_t v = p;
  if ((is_signed(mode) || mixed) && !sat) v = sext_from(v, 32);
  return {v, sat};
}

// Rounds away the low 16 bits: half-way cases go up when `biased`, to even
// otherwise (ASTAT.RND_MOD).
constexpr uint64_t round16(uint64_t v, bool biased) {
  const uint64_t low = v & 0xFFFF;
  if (low > 0x8000 || (low == 0x8000 && (biased || (v & 0x10000)))) v += 0x8000;
  return uint64_t(as_signed(v) >> 16);
}
constexpr uint64_t trunc16(uint64_t v) { return uint64_t(as_signed(v) >> 16); }

constexpr uint32_t sat_s16(uint64_t v, bool& ov) {
  if (as_signed(v) < -0x8000) return ov = true, 0x8000;
  if (as_signed(v) > 0x7FFF) return ov = true, 0x7FFF;
  return uint32_t(v & 0xFFFF);
}
constexpr uint32_t sat_u16(uint64_t v, bool& ov) {
  if (v > 0xFFFF) return ov = true, 0xFFFF;
  return uint32_t(v);
}
constexpr uint32_t sat_s32(uint64_t v, bool& ov) {
  if (as_signed(v) < -0x80000000ll) return ov = true, 0x80000000u;
  if (as_signed(v) > 0x7FFFFFFFll) return ov = true, 0x7FFFFFFFu;
  return uint32_t(v);
}
constexpr uint32_t sat_u32(uint64_t v, bool& ov) {
  if (v > 0xFFFFFFFFull) return ov = true, 0xFFFFFFFFu;
  return uint32_t(v);
}

// Extracts a register result from a product or accumulator value. Only
// called with modes legal for the width (extracts_fullword for 32 bits).
constexpr uint32_t extract(uint64_t v, unsigned mode, bool mixed, bool fullword, bool biased,
                           bool& ov) {
  if (fullword) {
    switch (mode) {
      case kIU:
      case kFU: return mixed ? sat_s32(v, ov) : sat_u32(v, ov);
      case kS2RND:
      case kISS2: return sat_s32(v << 1, ov);
      default:  // kFrac, kIS
        return sat_s32(v, ov);
    }
  }
  switch (mode) {
    case kIS: return sat_s16(v, ov);
    case kFU: return mixed ? sat_s16(round16(v, biased), ov) : sat_u16(round16(v, biased), ov);
    case kIU: return mixed ? sat_s16(v, ov) : sat_u16(v, ov);
    case kT: return sat_s16(trunc16(v), ov);
    case kTFU: return mixed ? sat_s16(trunc16(v), ov) : sat_u16(trunc16(v), ov);
    case kS2RND: return sat_s16(round16(v << 1, biased), ov);
    case kISS2: return sat_s16(v << 1, ov);
    default:  // kFrac, kW32, kIH
      return sat_s16(round16(v, biased), ov);
  }
}

constexpr uint64_t kAccMax = 0x7FFFFFFFFFull;        // 2^39 - 1
constexpr uint64_t kAccMin = 0xFFFFFF8000000000ull;  // -2^39
constexpr uint64_t kAccUMax = 0xFFFFFFFFFFull;       // 2^40 - 1

// Saturates an accumulation result to what the accumulator keeps in `mode`.
// `old_sign` is bit 39 of the accumulator before the operation: W32 mode
// picks the saturation bound from it.
constexpr uint64_t saturate_acc(uint64_t acc, unsigned mode, bool mixed, bool old_sign,
                                bool product_sat, bool& sat) {
  auto clamp_s40 = [&sat](uint64_t a) {
    if (as_signed(a) < as_signed(kAccMin)) return sat = true, kAccMin;
    if (as_signed(a) > as_signed(kAccMax)) return sat = true, kAccMax;
    return a;
  };
  auto clamp_u40 = [&sat](uint64_t a) {
    if (as_signed(a) < 0) return sat = true, uint64_t(0);
    if (as_signed(a) > as_signed(kAccUMax)) return sat = true, kAccUMax;
    return a;
  };
  switch (mode) {
    case kTFU:
    case kFU: return mixed ? clamp_s40(acc) : clamp_u40(acc);
    case kIU:
      if (mixed) {
        acc &= kAccUMax;
      } else {
        acc = clamp_u40(acc);
      }
      return sext_from(acc, 40);
    case kIH:
      if (as_signed(acc) < -0x80000000ll) return sat = true, 0xFFFFFFFF80000000ull;
      if (as_signed(acc) > 0x7FFFFFFFll) return sat = true, 0x7FFFFFFFull;
      return acc;
    case kW32: {
      const uint64_t top = acc >> 31;
      const bool fits = top == 0 || top == 0x1FFFFFFFFull;
      if (!fits) {
        acc = old_sign ? 0x80000000u : 0x7FFFFFFFu;
        sat = true;
      }
      if (product_sat) sat = true;
      return sext_from(acc, 32);
    }
    default:  // kFrac, kT, kIS, kISS2, kS2RND
      return clamp_s40(acc);
  }
}

// The outcome of one MAC unit for one instruction.
struct MacResult {
  uint64_t acc;     // new accumulator value (meaningful when op != 3)
  uint32_t result;  // extracted 16- or 32-bit value
  bool av;          // the accumulator saturated
  bool v;           // the extracted result overflowed
  bool n;           // the accumulator or the result is negative
};

// One MAC unit: `op` 0 (=), 1 (+=), 2 (-=) or 3 (no accumulation, only the
// extraction of the accumulator). `acc40` is the raw 40-bit accumulator.
constexpr MacResult mac(uint64_t acc40, uint16_t a, uint16_t b, unsigned op, unsigned mode,
                        bool mixed, bool fullword, bool biased) {
  uint64_t acc = (is_signed(mode) || mixed) ? sext_from(acc40, 40) : acc40 & kAccUMax;
  MacResult r{acc, 0, false, false, false};
  if (op != 3) {
    const bool old_sign = (acc >> 39) & 1;
    const Product p = multiply(a, b, mode, mixed);
    const uint64_t sum = op == 0 ? p.value : op == 1 ? acc + p.value : acc - p.value;
    acc = saturate_acc(sum, mode, mixed, old_sign, p.saturated, r.av);
    r.acc = acc;
    r.n = (acc >> 39) & 1;
    if (r.av) {
      // The overflow of the result is judged on the unsaturated sum.
      if (fullword) {
        r.v = true;
      } else {
        extract(sum, mode, mixed, false, biased, r.v);
      }
    }
  }
  r.result = extract(acc, mode, mixed, fullword, biased, r.v);
  if (r.result >> (fullword ? 31 : 15) & 1) r.n = true;
  return r;
}

}  // namespace orgsim::isa::mac
