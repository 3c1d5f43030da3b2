// Loads, stores and DAG (I-register) updates: LDSTpmod, dagMODim, dagMODik,
// dspLDST, LDST, LDSTiiFP, LDSTii and LDSTidxI.
//
// Register writes are queued until the end of the bundle, so every address
// below is computed from the values the bundle started with, and a load plus
// a post-modify queue two writes. Alignment faults come from cpu.load*/store*.
//
// Parallel issue: the I-register forms (dspLDST) may sit in either 16-bit
// slot; the pointer forms and the DAG modifies only in the first one.
#include "exec.h"

namespace orgsim::isa {

namespace {

[[noreturn]] void illegal_or_combination(Cpu& cpu) {
  if (cpu.in_parallel()) cpu.illegal_combination();
  cpu.illegal_instruction();
}

void first_slot_only(Cpu& cpu) {
  if (cpu.in_parallel() && cpu.slot() == 2) cpu.illegal_combination();
}

// Circular-buffer update of I[n] (Programming Reference, "Circular Buffer
// Addressing"). The DAG works on 32-bit values and picks I+M or I+M-/+L from
// the carries out of I+M and B+L, which is not plain modular arithmetic when
// a buffer or the index lies across the top of the address space; this is
// what the hardware (and the GNU simulator) does. With L = 0 both give I+M.
uint32_t dag_add(const CpuState& s, unsigned n, int32_t m) {
  const uint64_t i = s.i[n], b = s.b[n], l = s.l[n];
  const uint64_t im = i + uint32_t(m);
  const uint32_t im32 = uint32_t(im);
  const bool im_carry = (im >> 32) & 1;
  if (m < 0) {
    const bool no_borrow = ((i >> 31) & 1) || im_carry;
    const bool below = im32 < b;
    return below == no_borrow ? uint32_t(im + l) : im32;
  }
  const uint64_t lb = l + b;
  const bool same_carry = im_carry == bool((lb >> 32) & 1);
  const bool below_end = im32 < uint32_t(lb);
  return same_carry != below_end ? uint32_t(im - l) : im32;
}

// I[n] -= M. Not dag_add(-M): the hardware adds the two's complement of M
// and decides the wrap from that sum's carry (M = 0 counts as "no borrow").
uint32_t dag_sub(const CpuState& s, unsigned n, int32_t m) {
  const uint64_t i = s.i[n], b = s.b[n], l = s.l[n];
  const uint64_t im = i + uint32_t(0u - uint32_t(m));
  const uint32_t im32 = uint32_t(im);
  const bool im_carry = (im >> 32) & 1;
  if (m < 0) {
    const uint64_t lb = l + b;
    const bool same_carry = (((i >> 31) & 1) && im_carry) == bool((lb >> 32) & 1);
    const bool below_end = im32 < uint32_t(lb);
    return same_carry != below_end ? uint32_t(im - l) : im32;
  }
  const bool no_borrow = m == 0 || im_carry;
  const bool below = im32 < b;
  return below == no_borrow ? uint32_t(im + l) : im32;
}

// Bit-reversed addition (BREV): the carry runs from the MSB towards the LSB.
uint32_t add_brev(uint32_t x, uint32_t y) {
  uint32_t r = 0;
  unsigned carry = 0;
  for (int b = 31; b >= 0; --b) {
    const unsigned sum = ((x >> b) & 1) + ((y >> b) & 1) + carry;
    r |= uint32_t(sum & 1) << b;
    carry = sum >> 1;
  }
  return r;
}

uint32_t sext16(uint16_t v) { return uint32_t(int32_t(int16_t(v))); }
uint32_t sext8(uint8_t v) { return uint32_t(int32_t(int8_t(v))); }

}  // namespace

void exec_LDSTpmod(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned ptr = field(iw0, 0, 3), idx = field(iw0, 3, 3), reg = field(iw0, 6, 3);
  const unsigned aop = field(iw0, 9, 2), W = field(iw0, 11, 1);
  first_slot_only(cpu);
  const uint32_t addr = cpu.preg(ptr);
  if (W == 0) {
    switch (aop) {
      case 0: cpu.set_dreg(reg, cpu.load32(addr)); break;     // R = [P ++ P]
      case 1: cpu.set_dreg_lo(reg, cpu.load16(addr)); break;  // R.L = W[P ++ P]
      case 2: cpu.set_dreg_hi(reg, cpu.load16(addr)); break;  // R.H = W[P ++ P]
      default: cpu.set_dreg(reg, cpu.load16(addr)); break;    // R = W[P ++ P] (Z)
    }
  } else {
    switch (aop) {
      case 0: cpu.store32(addr, cpu.dreg(reg)); break;                  // [P ++ P] = R
      case 1: cpu.store16(addr, uint16_t(cpu.dreg(reg))); break;        // W[P ++ P] = R.L
      case 2: cpu.store16(addr, uint16_t(cpu.dreg(reg) >> 16)); break;  // W[P ++ P] = R.H
      default: cpu.set_dreg(reg, sext16(cpu.load16(addr))); break;      // R = W[P ++ P] (X)
    }
  }
  // With idx == ptr the encoding means the plain [P] form: no post-modify.
  if (ptr != idx) cpu.set_preg(ptr, addr + cpu.preg(idx));
}

void exec_dagMODim(Cpu& cpu, const Insn& insn) {
  const unsigned i = field(insn.iw0, 0, 2), m = field(insn.iw0, 2, 2);
  const unsigned op = field(insn.iw0, 4, 1), br = field(insn.iw0, 7, 1);
  first_slot_only(cpu);
  const uint32_t mval = cpu.s.m[m];
  if (op == 0 && br == 1) {
    cpu.set_ireg(i, add_brev(cpu.s.i[i], mval));  // I += M (BREV): no circular wrap
  } else if (op == 0) {
    cpu.set_ireg(i, dag_add(cpu.s, i, int32_t(mval)));
  } else if (br == 0) {
    cpu.set_ireg(i, dag_sub(cpu.s, i, int32_t(mval)));
  } else {
    illegal_or_combination(cpu);
  }
}

void exec_dagMODik(Cpu& cpu, const Insn& insn) {
  const unsigned i = field(insn.iw0, 0, 2), op = field(insn.iw0, 2, 2);
  first_slot_only(cpu);
  const int32_t step = op & 2 ? 4 : 2;
  cpu.set_ireg(i, op & 1 ? dag_sub(cpu.s, i, step) : dag_add(cpu.s, i, step));
}

void exec_dspLDST(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned reg = field(iw0, 0, 3), i = field(iw0, 3, 2), m = field(iw0, 5, 2);
  const unsigned aop = field(iw0, 7, 2), W = field(iw0, 9, 1);
  // aop 0/1/2: [I++], [I--], [I]; m selects 32 bits, low half or high half.
  // aop 3: [I ++ M], 32 bits only.
  if (aop != 3 && m == 3) illegal_or_combination(cpu);
  const bool word = aop == 3 || m == 0;
  const int32_t size = word ? 4 : 2;
  uint32_t addr = cpu.s.i[i];
  switch (aop) {
    case 0: cpu.set_ireg(i, dag_add(cpu.s, i, size)); break;
    case 1: cpu.set_ireg(i, dag_sub(cpu.s, i, size)); break;
    case 3: cpu.set_ireg(i, dag_add(cpu.s, i, int32_t(cpu.s.m[m]))); break;
    default: break;
  }
  if (W == 0) {
    if (word) {
      if (cpu.align_exception_disabled()) addr &= ~3u;
      cpu.set_dreg(reg, cpu.load32(addr));
    } else if (m == 1) {
      cpu.set_dreg_lo(reg, cpu.load16(addr));
    } else {
      cpu.set_dreg_hi(reg, cpu.load16(addr));
    }
  } else {
    const uint32_t v = cpu.dreg(reg);
    if (word) {
      cpu.store32(addr, v);
    } else {
      cpu.store16(addr, uint16_t(m == 1 ? v : v >> 16));
    }
  }
}

void exec_LDST(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned reg = field(iw0, 0, 3), ptr = field(iw0, 3, 3), Z = field(iw0, 6, 1);
  const unsigned aop = field(iw0, 7, 2), W = field(iw0, 9, 1), sz = field(iw0, 10, 2);
  if (aop == 3 || (cpu.in_parallel() && cpu.slot() == 2)) illegal_or_combination(cpu);
  // aop: 0 [P++], 1 [P--], 2 [P]; sz: 0 32-bit, 1 16-bit, 2 8-bit.
  const uint32_t addr = cpu.preg(ptr);
  if (W == 0) {
    switch (sz << 1 | Z) {
      case 0: cpu.set_dreg(reg, cpu.load32(addr)); break;
      case 1:  // P = [P++/--]: the load and the post-modify would collide
        if (aop < 2 && ptr == reg) cpu.illegal_combination();
        cpu.set_preg(reg, cpu.load32(addr));
        break;
      case 2: cpu.set_dreg(reg, cpu.load16(addr)); break;
      case 3: cpu.set_dreg(reg, sext16(cpu.load16(addr))); break;
      case 4: cpu.set_dreg(reg, cpu.load8(addr)); break;
      case 5: cpu.set_dreg(reg, sext8(cpu.load8(addr))); break;
      default: illegal_or_combination(cpu);
    }
  } else {
    switch (sz << 1 | Z) {
      case 0: cpu.store32(addr, cpu.dreg(reg)); break;
      case 1: cpu.store32(addr, cpu.preg(reg)); break;
      case 2: cpu.store16(addr, uint16_t(cpu.dreg(reg))); break;
      case 4: cpu.store8(addr, uint8_t(cpu.dreg(reg))); break;
      default: illegal_or_combination(cpu);
    }
  }
  const uint32_t step = 4u >> sz;
  if (aop == 0) cpu.set_preg(ptr, addr + step);
  if (aop == 1) cpu.set_preg(ptr, addr - step);
}

void exec_LDSTiiFP(Cpu& cpu, const Insn& insn) {
  // reg is a 4-bit Dreg/Preg number (R0-R7, P0-P5, SP, FP).
  const unsigned reg = field(insn.iw0, 0, 4), offset = field(insn.iw0, 4, 5);
  const unsigned W = field(insn.iw0, 9, 1);
  if (cpu.in_parallel() && cpu.slot() == 2) illegal_or_combination(cpu);
  // The offset is negative: an implied sign bit above the 5-bit field, in words.
  const uint32_t addr = cpu.s.fp() + uint32_t((int32_t(offset) - 32) * 4);
  if (W == 0) {
    cpu.set_reg(reg, cpu.load32(addr));
  } else {
    cpu.store32(addr, cpu.reg(reg));
  }
}

void exec_LDSTii(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned reg = field(iw0, 0, 3), ptr = field(iw0, 3, 3), offset = field(iw0, 6, 4);
  const unsigned op = field(iw0, 10, 2), W = field(iw0, 12, 1);
  // op: 0 R 32-bit, 1 R 16-bit (Z), 2 R 16-bit (X), 3 P 32-bit.
  const uint32_t addr = cpu.preg(ptr) + offset * (op == 0 || op == 3 ? 4 : 2);
  first_slot_only(cpu);
  if (W == 0) {
    switch (op) {
      case 0: cpu.set_dreg(reg, cpu.load32(addr)); break;
      case 1: cpu.set_dreg(reg, cpu.load16(addr)); break;
      case 2: cpu.set_dreg(reg, sext16(cpu.load16(addr))); break;
      default: cpu.set_preg(reg, cpu.load32(addr)); break;
    }
  } else {
    switch (op) {
      case 0: cpu.store32(addr, cpu.dreg(reg)); break;
      case 1: cpu.store16(addr, uint16_t(cpu.dreg(reg))); break;
      case 2: cpu.illegal_instruction();  // no sign-extending store (decodes as LDSTiiFP anyway)
      default: cpu.store32(addr, cpu.preg(reg)); break;
    }
  }
}

void exec_LDSTidxI(Cpu& cpu, const Insn& insn) {
  const uint16_t iw0 = insn.iw0;
  const unsigned reg = field(iw0, 0, 3), ptr = field(iw0, 3, 3), sz = field(iw0, 6, 2);
  const unsigned Z = field(iw0, 8, 1), W = field(iw0, 9, 1);
  if (sz == 3) cpu.illegal_instruction();
  // The 16-bit signed offset counts in units of the access size.
  const uint32_t addr = cpu.preg(ptr) + (sext16(insn.iw1) << (2 - sz));
  if (W == 0) {
    switch (sz << 1 | Z) {
      case 0: cpu.set_dreg(reg, cpu.load32(addr)); break;
      case 1: cpu.set_preg(reg, cpu.load32(addr)); break;
      case 2: cpu.set_dreg(reg, cpu.load16(addr)); break;
      case 3: cpu.set_dreg(reg, sext16(cpu.load16(addr))); break;
      case 4: cpu.set_dreg(reg, cpu.load8(addr)); break;
      default: cpu.set_dreg(reg, sext8(cpu.load8(addr))); break;
    }
  } else {
    switch (sz << 1 | Z) {
      case 0: cpu.store32(addr, cpu.dreg(reg)); break;
      case 1: cpu.store32(addr, cpu.preg(reg)); break;
      case 2: cpu.store16(addr, uint16_t(cpu.dreg(reg))); break;
      case 4: cpu.store8(addr, uint8_t(cpu.dreg(reg))); break;
      default: cpu.illegal_instruction();
    }
  }
}

}  // namespace orgsim::isa
