// 16-bit ALU, compare and immediate-load groups: CC moves and compares,
// ALU2op/PTR2op/LOGI2op/COMP3op, the imm7 forms and LDIMMhalf.
//
// None of these may sit in a slot of a parallel bundle; each raises the
// illegal-combination exception there (EXCAUSE 0x22) before anything else.
#include "alu_flags.h"
#include "exec.h"

namespace orgsim::isa {

namespace {

using namespace alu;

// (a + b) << n: V is set when the add or any of the shifted-out steps
// overflows; AC0 is not touched.
uint32_t add_shift(Astat& a, uint32_t x, uint32_t y, unsigned n) {
  uint32_t r = x + y;
  bool ovf = ((x ^ r) & (y ^ r)) >> 31;
  for (unsigned k = 0; k < n; ++k) {
    if (((r >> 31) ^ (r >> 30)) & 1) ovf = true;
    r <<= 1;
  }
  set_nz(a, r);
  set_overflow(a, ovf);
  return r;
}

// DIVS/DIVQ: one step of the non-restoring division of the 32-bit dividend
// (partial remainder in the high half, quotient bits shifted in at the
// bottom) by a 16-bit divisor. AQ carries the quotient sign between steps.
uint32_t div_step(Astat& a, uint32_t pquo, uint16_t divisor, bool initial) {
  uint16_t r = uint16_t(pquo >> 16);
  if (!initial) r = a.aq ? uint16_t(r + divisor) : uint16_t(r - divisor);
  const bool aq = ((r ^ divisor) >> 15) & 1;
  a.aq = aq;
  const uint32_t quotient_bit = initial ? aq : !aq;
  return (((pquo << 1) | quotient_bit) & 0x1FFFF) | uint32_t(r) << 17;
}

[[noreturn]] void illegal_or_combination(Cpu& cpu) {
  if (cpu.in_parallel()) cpu.illegal_combination();
  cpu.illegal_instruction();
}

void no_parallel(Cpu& cpu) {
  if (cpu.in_parallel()) cpu.illegal_combination();
}

}  // namespace

void exec_CCmv(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned src = field(iw0, 0, 3), dst = field(iw0, 3, 3);
  const unsigned s = field(iw0, 6, 1), d = field(iw0, 7, 1), T = field(iw0, 8, 1);
  no_parallel(cpu);
  if (bool(cpu.s.astat.cc) == bool(T)) cpu.set_reg(d << 3 | dst, cpu.reg(s << 3 | src));
}

void exec_CCflag(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned x = field(iw0, 0, 3), y = field(iw0, 3, 3), G = field(iw0, 6, 1);
  const unsigned opc = field(iw0, 7, 3), I = field(iw0, 10, 1);
  Astat& a = cpu.s.astat;

  if (opc > 4) {
    // CC = A0 ==/</<= A1: the 40-bit accumulators, signed.
    if (x != 0 || y != 0 || I != 0 || G != 0) illegal_or_combination(cpu);
    no_parallel(cpu);
    const int64_t acc0 = cpu.s.acc(0), acc1 = cpu.s.acc(1), diff = acc0 - acc1;
    a.cc = opc == 5 ? acc0 == acc1 : opc == 6 ? acc0 < acc1 : acc0 <= acc1;
    a.az = diff == 0;
    a.an = diff < 0;
    set_ac0(a, uint64_t(acc1) <= uint64_t(acc0));
    return;
  }

  const bool is_signed = opc < 3;
  const uint32_t lhs = G ? cpu.preg(x) : cpu.dreg(x);
  const uint32_t rhs = I ? (is_signed ? uint32_t(sext(y, 3)) : y) : G ? cpu.preg(y) : cpu.dreg(y);
  const uint32_t diff = lhs - rhs;
  const bool ovf = ((lhs ^ rhs) & (lhs ^ diff)) >> 31;
  const bool az = diff == 0;
  const bool ac0 = rhs <= lhs;
  const bool an = is_signed ? bool(diff >> 31) != ovf : rhs > lhs;
  no_parallel(cpu);
  switch (opc) {
    case 0: a.cc = az; break;
    case 1: a.cc = an; break;
    case 2: a.cc = an || az; break;
    case 3: a.cc = !ac0; break;
    default: a.cc = !ac0 || az; break;
  }
  // Pointer compares only set CC.
  if (!G) {
    a.az = az;
    a.an = an;
    set_ac0(a, ac0);
  }
}

void exec_CC2dreg(Cpu& cpu, const Insn& insn) {
  const unsigned reg = field(insn.iw0, 0, 3), op = field(insn.iw0, 3, 2);
  Astat& a = cpu.s.astat;
  if (op == 0) {
    no_parallel(cpu);
    cpu.set_dreg(reg, a.cc);
  } else if (op == 1) {
    no_parallel(cpu);
    a.cc = cpu.dreg(reg) != 0;
  } else if (op == 3 && reg == 0) {
    no_parallel(cpu);
    a.cc = !a.cc;
  } else {
    illegal_or_combination(cpu);
  }
}

void exec_CC2stat(Cpu& cpu, const Insn& insn) {
  const unsigned cbit = field(insn.iw0, 0, 5), op = field(insn.iw0, 5, 2);
  const unsigned D = field(insn.iw0, 7, 1);
  no_parallel(cpu);
  if (cbit == ASTAT_CC) cpu.illegal_instruction();  // CC = CC
  Astat& a = cpu.s.astat;
  // Through the ASTAT register, whose reserved bits also keep what was written.
  const uint32_t astat = cpu.reg(REG_ASTAT);
  const bool bit = (astat >> cbit) & 1;
  // D selects the direction: ASTAT[cbit] op= CC, or CC op= ASTAT[cbit].
  const bool src = D ? bool(a.cc) : bit;
  bool r = D ? bit : bool(a.cc);
  switch (op) {
    case 0: r = src; break;
    case 1: r = r || src; break;
    case 2: r = r && src; break;
    default: r = r != src; break;
  }
  if (D) {
    // A whole-ASTAT write: only the named bit changes (not its AC0/V copy).
    cpu.set_reg(REG_ASTAT, (astat & ~(1u << cbit)) | uint32_t(r) << cbit);
  } else {
    a.cc = r;
  }
}

void exec_ALU2op(Cpu& cpu, const Insn& insn) {
  const unsigned dst = field(insn.iw0, 0, 3), src = field(insn.iw0, 3, 3);
  const unsigned opc = field(insn.iw0, 6, 4);
  no_parallel(cpu);
  Astat& a = cpu.s.astat;
  const uint32_t d = cpu.dreg(dst), s = cpu.dreg(src);
  uint32_t r;
  switch (opc) {
    case 0: r = ashift_right(a, d, s); break;  // Rd >>>= Rs
    case 1:                                    // Rd >>= Rs
      // Counts past 31 give zero without touching the flags.
      r = s <= 31 ? lshift_right(a, d, s) : 0;
      break;
    case 2: r = lshift_left(a, d, s); break;  // Rd <<= Rs
    case 3: r = d * s; break;                 // Rd *= Rs (no flags)
    case 4: r = add_shift(a, d, s, 1); break;
    case 5: r = add_shift(a, d, s, 2); break;
    case 8: r = div_step(a, d, uint16_t(s), false); break;          // DIVQ
    case 9: r = div_step(a, d, uint16_t(s), true); break;           // DIVS
    case 10: r = logical(a, uint32_t(int32_t(int16_t(s)))); break;  // Rs.L (X)
    case 11: r = logical(a, uint16_t(s)); break;                    // Rs.L (Z)
    case 12: r = logical(a, uint32_t(int32_t(int8_t(s)))); break;   // Rs.B (X)
    case 13: r = logical(a, uint8_t(s)); break;                     // Rs.B (Z)
    case 14: r = negate(a, s); break;
    case 15: r = logical(a, ~s); break;
    default: cpu.illegal_instruction();
  }
  cpu.set_dreg(dst, r);
}

void exec_PTR2op(Cpu& cpu, const Insn& insn) {
  const unsigned dst = field(insn.iw0, 0, 3), src = field(insn.iw0, 3, 3);
  const unsigned opc = field(insn.iw0, 6, 3);
  no_parallel(cpu);
  const uint32_t d = cpu.preg(dst), s = cpu.preg(src);
  uint32_t r;
  switch (opc) {
    case 0: r = d - s; break;
    case 1: r = s << 2; break;
    case 3: r = s >> 2; break;
    case 4: r = s >> 1; break;
    case 5: {  // Pd += Ps (BREV): the carry runs from the MSB towards the LSB.
      r = 0;
      unsigned carry = 0;
      for (int b = 31; b >= 0; --b) {
        const unsigned sum = ((d >> b) & 1) + ((s >> b) & 1) + carry;
        r |= uint32_t(sum & 1) << b;
        carry = sum >> 1;
      }
      break;
    }
    case 6: r = (d + s) << 1; break;
    case 7: r = (d + s) << 2; break;
    default: cpu.illegal_instruction();
  }
  cpu.set_preg(dst, r);
}

void exec_LOGI2op(Cpu& cpu, const Insn& insn) {
  const unsigned dst = field(insn.iw0, 0, 3), uimm = field(insn.iw0, 3, 5);
  const unsigned opc = field(insn.iw0, 8, 3);
  no_parallel(cpu);
  Astat& a = cpu.s.astat;
  const uint32_t d = cpu.dreg(dst);
  uint32_t r;
  switch (opc) {
    case 0: a.cc = !((d >> uimm) & 1); return;         // CC = !BITTST
    case 1: a.cc = (d >> uimm) & 1; return;            // CC = BITTST
    case 2: r = logical(a, d | 1u << uimm); break;     // BITSET
    case 3: r = logical(a, d ^ 1u << uimm); break;     // BITTGL
    case 4: r = logical(a, d & ~(1u << uimm)); break;  // BITCLR
    case 5: r = ashift_right(a, d, uimm); break;
    case 6: r = lshift_right(a, d, uimm); break;
    default: r = lshift_left(a, d, uimm); break;
  }
  cpu.set_dreg(dst, r);
}

void exec_COMP3op(Cpu& cpu, const Insn& insn) {
  const unsigned src0 = field(insn.iw0, 0, 3), src1 = field(insn.iw0, 3, 3);
  const unsigned dst = field(insn.iw0, 6, 3), opc = field(insn.iw0, 9, 3);
  no_parallel(cpu);
  Astat& a = cpu.s.astat;
  const uint32_t x = cpu.dreg(src0), y = cpu.dreg(src1);
  switch (opc) {
    case 0: cpu.set_dreg(dst, add32(a, x, y)); break;
    case 1: cpu.set_dreg(dst, sub32(a, x, y)); break;
    case 2: cpu.set_dreg(dst, logical(a, x & y)); break;
    case 3: cpu.set_dreg(dst, logical(a, x | y)); break;
    case 4: cpu.set_dreg(dst, logical(a, x ^ y)); break;
    default:  // Pd = Ps0 + (Ps1 << 0/1/2), no flags
      cpu.set_preg(dst, cpu.preg(src0) + (cpu.preg(src1) << (opc - 5)));
      break;
  }
}

void exec_COMPI2opD(Cpu& cpu, const Insn& insn) {
  const unsigned dst = field(insn.iw0, 0, 3), op = field(insn.iw0, 10, 1);
  const uint32_t imm = uint32_t(sfield(insn.iw0, 3, 7));
  no_parallel(cpu);
  cpu.set_dreg(dst, op == 0 ? imm : add32(cpu.s.astat, cpu.dreg(dst), imm));
}

void exec_COMPI2opP(Cpu& cpu, const Insn& insn) {
  const unsigned dst = field(insn.iw0, 0, 3), op = field(insn.iw0, 10, 1);
  const uint32_t imm = uint32_t(sfield(insn.iw0, 3, 7));
  no_parallel(cpu);
  cpu.set_preg(dst, op == 0 ? imm : cpu.preg(dst) + imm);
}

void exec_LDIMMhalf(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0, hword = insn.iw1;
  const unsigned reg = field(iw0, 0, 3), grp = field(iw0, 3, 2);
  const unsigned S = field(iw0, 5, 1), H = field(iw0, 6, 1), Z = field(iw0, 7, 1);
  const unsigned allreg = grp << 3 | reg;
  no_parallel(cpu);
  uint32_t v;
  if (H == 0 && S == 1 && Z == 0) {
    v = uint32_t(int32_t(int16_t(hword)));  // reg = imm16 (X)
  } else if (H == 0 && S == 0 && Z == 1) {
    v = hword;  // reg = imm16 (Z)
  } else if (H == 0 && S == 0 && Z == 0) {
    v = (cpu.reg(allreg) & 0xFFFF0000u) | hword;  // reg.L = imm16
  } else if (H == 1 && S == 0 && Z == 0) {
    v = (cpu.reg(allreg) & 0xFFFFu) | uint32_t(hword) << 16;  // reg.H = imm16
  } else {
    cpu.illegal_instruction();
  }
  cpu.set_reg(allreg, v);
}

}  // namespace orgsim::isa
