// Flag updates of the 16-bit ALU instructions (ASTAT AZ, AN, AC0, V, VS),
// shared by their group routines (sem_alu16.cc) and the fast engine's
// per-form handlers (fast_forms.cc), so both compute exactly the same flags.
#pragma once

#include <cstdint>

#include "orgsim/isa/state.h"

namespace orgsim::isa::alu {

// AC0 and V are mirrored in ASTAT bits 2 and 3 by every flag update (a plain
// ASTAT write sets the copies independently).
inline void set_ac0(Astat& a, bool v) { a.ac0 = a.ac0_copy = v; }
inline void set_v(Astat& a, bool v) { a.v = a.v_copy = v; }

inline void set_nz(Astat& a, uint32_t r) {
  a.az = r == 0;
  a.an = r >> 31;
}

// Logical results clear the carry and the overflow.
inline uint32_t logical(Astat& a, uint32_t r) {
  set_nz(a, r);
  set_ac0(a, false);
  set_v(a, false);
  return r;
}

inline void set_overflow(Astat& a, bool ovf) {
  set_v(a, ovf);
  if (ovf) a.vs = 1;
}

inline uint32_t add32(Astat& a, uint32_t x, uint32_t y) {
  const uint32_t r = x + y;
  set_nz(a, r);
  set_overflow(a, ((x ^ r) & (y ^ r)) >> 31);
  set_ac0(a, ~x < y);
  return r;
}

inline uint32_t sub32(Astat& a, uint32_t x, uint32_t y) {
  const uint32_t r = x - y;
  set_nz(a, r);
  set_overflow(a, ((x ^ y) & (x ^ r)) >> 31);
  set_ac0(a, y <= x);
  return r;
}

// The register-count shifts saturate the count at the register width; every
// shift clears V and leaves VS alone.
inline uint32_t ashift_right(Astat& a, uint32_t x, uint32_t count) {
  const uint32_t r = uint32_t(int32_t(x) >> (count > 31 ? 31 : count));
  set_nz(a, r);
  set_v(a, false);
  return r;
}

inline uint32_t lshift_right(Astat& a, uint32_t x, uint32_t count) {
  const uint32_t r = count > 31 ? 0 : x >> count;
  set_nz(a, r);
  set_v(a, false);
  return r;
}

inline uint32_t lshift_left(Astat& a, uint32_t x, uint32_t count) {
  const uint32_t r = count > 31 ? 0 : x << count;
  set_nz(a, r);
  set_v(a, false);
  return r;
}

inline uint32_t negate(Astat& a, uint32_t x) {
  const uint32_t r = 0u - x;
  set_nz(a, r);
  set_overflow(a, x == 0x80000000u);
  set_ac0(a, x == 0);
  return r;
}

}  // namespace orgsim::isa::alu
