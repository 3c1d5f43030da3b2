// dsp32mac (multiply-accumulate into A0/A1, optionally extracting to a
// register) and dsp32mult (multiply straight into a register).
#include "exec.h"
#include "mac_arith.h"

namespace orgsim::isa {

namespace {

// Fields shared by both groups (include/opcode/bfin.h, DSP32Mac_*).
struct MacFields {
  unsigned op1, w1, P, MM, mmod;
  unsigned src1, src0, dst, h10, h00, op0, w0, h11, h01;

  explicit MacFields(const Insn& insn)
      : op1(field(insn.iw0, 0, 2)),
        w1(field(insn.iw0, 2, 1)),
        P(field(insn.iw0, 3, 1)),
        MM(field(insn.iw0, 4, 1)),
        mmod(field(insn.iw0, 5, 4)),
        src1(field(insn.iw1, 0, 3)),
        src0(field(insn.iw1, 3, 3)),
        dst(field(insn.iw1, 6, 3)),
        h10(field(insn.iw1, 9, 1)),
        h00(field(insn.iw1, 10, 1)),
        op0(field(insn.iw1, 11, 2)),
        w0(field(insn.iw1, 13, 1)),
        h11(field(insn.iw1, 14, 1)),
        h01(field(insn.iw1, 15, 1)) {}
};

uint16_t half(uint32_t r, unsigned high) { return uint16_t(high ? r >> 16 : r); }

uint64_t acc40(const CpuState& s, unsigned n) { return uint64_t(s.ax[n] & 0xFF) << 32 | s.aw[n]; }

// Legal modes per form, as bit masks over mmod.
constexpr unsigned kMacModesPair = 0x131B;
constexpr unsigned kMacModesHalf = 0x1B5F;
constexpr unsigned kMultModesPair = 0x313;
constexpr unsigned kMultModesHalf = 0x1B57;

void set_v(Cpu& cpu, bool v) {
  cpu.s.astat.v = v;
  cpu.s.astat.v_copy = v;
  if (v) cpu.s.astat.vs = 1;
}

// The fast engine's dsp32mult (fast_forms.cc): a = Rd, b = Rs0, c = Rs1,
// d = mmod | MM << 4, imm = h01 | h11 << 1 | h00 << 2 | h10 << 3. The checks
// of exec_dsp32mult were made when it was chosen.
template <bool kDirect, bool kPair, bool kW1, bool kW0>
void fast_mult(Cpu& cpu, const FastInsn& x) {
  const unsigned mmod = x.d & 15;
  const bool mm = x.d >> 4;
  const bool biased = cpu.s.astat.rnd_mod;
  const uint32_t s0 = cpu.s.dpreg[x.b], s1 = cpu.s.dpreg[x.c];
  bool v = false;
  if constexpr (kW1) {
    const mac::Product p = mac::multiply(half(s0, x.imm & 1), half(s1, x.imm & 2), mmod, mm);
    const uint32_t res = mac::extract(p.value, mmod, mm, kPair, biased, v);
    v |= p.saturated;
    if constexpr (kPair) {
      cpu.write_reg<kDirect>(cpu.s.dpreg[(x.a + 1) & 7], res);
    } else {
      cpu.write_dreg_half<kDirect>(x.a, true, uint16_t(res));
    }
  }
  if constexpr (kW0) {
    const mac::Product p = mac::multiply(half(s0, x.imm & 4), half(s1, x.imm & 8), mmod, false);
    const uint32_t res = mac::extract(p.value, mmod, false, kPair, biased, v);
    v |= p.saturated;
    if constexpr (kPair) {
      cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], res);
    } else {
      cpu.write_dreg_half<kDirect>(x.a, false, uint16_t(res));
    }
  }
  set_v(cpu, v);
}

template <bool kDirect, bool kPair>
FastFn fast_mult_fn(bool w1, bool w0) {
  return w1 ? (w0 ? fast_mult<kDirect, kPair, true, true> : fast_mult<kDirect, kPair, true, false>)
            : fast_mult<kDirect, kPair, false, true>;
}

}  // namespace

FastFn select_dsp32mult_fast(const Insn& insn, bool direct, FastInsn& x) {
  const MacFields f(insn);
  // exec_dsp32mult's checks: an encoding that fails one keeps the routine.
  if (!f.w1 && !f.w0) return nullptr;
  if (!mac::in_set(f.mmod, f.P ? kMultModesPair : kMultModesHalf)) return nullptr;
  if (f.op1 != 0 || f.op0 != 0) return nullptr;
  if (f.P && ((f.dst & 1) || !mac::pair_move_mode(f.mmod))) return nullptr;
  if (!f.P && !mac::half_move_mode(f.mmod)) return nullptr;
  x.a = uint8_t(f.dst);
  x.b = uint8_t(f.src0);
  x.c = uint8_t(f.src1);
  x.d = uint8_t(f.mmod | f.MM << 4);
  x.imm = f.h01 | f.h11 << 1 | f.h00 << 2 | f.h10 << 3;
  if (direct)
    return f.P ? fast_mult_fn<true, true>(f.w1, f.w0) : fast_mult_fn<true, false>(f.w1, f.w0);
  return f.P ? fast_mult_fn<false, true>(f.w1, f.w0) : fast_mult_fn<false, false>(f.w1, f.w0);
}

bool is_mnop(const Insn& insn) {
  return (insn.iw0 & 0xF7FF) == 0xC003 && (insn.iw1 & 0xFE00) == 0x1800;
}

void exec_dsp32mac(Cpu& cpu, const Insn& insn) {
  // MNOP: no unit in use and the h10/h00 bits clear (dst/src are ignored).
  if (is_mnop(insn)) return;
  const MacFields f(insn);
  const bool mac1 = f.w1 || f.op1 != 3;
  const bool mac0 = f.w0 || f.op0 != 3;
  if (!mac1 && !mac0) cpu.illegal_instruction();
  if ((f.w1 || f.w0) && f.mmod == mac::kW32) cpu.illegal_instruction();
  if (!mac::in_set(f.mmod, f.P ? kMacModesPair : kMacModesHalf)) cpu.illegal_instruction();
  // Even without a register destination the extraction is sized by P.
  if (f.P && !mac::extracts_fullword(f.mmod)) cpu.illegal_instruction();

  // Both units are computed before anything is written: each reads only its
  // own accumulator, and an exception must leave the state untouched.
  const bool biased = cpu.s.astat.rnd_mod;
  const uint32_t s0 = cpu.dreg(f.src0), s1 = cpu.dreg(f.src1);
  mac::MacResult r1{}, r0{};
  if (mac1) {
    r1 = mac::mac(acc40(cpu.s, 1), half(s0, f.h01), half(s1, f.h11), f.op1, f.mmod, f.MM, f.P,
                  biased);
  }
  if (mac0) {
    r0 = mac::mac(acc40(cpu.s, 0), half(s0, f.h00), half(s1, f.h10), f.op0, f.mmod, false, f.P,
                  biased);
  }

  auto update_acc = [&cpu](unsigned n, const mac::MacResult& r) {
    // Queued like register writes, so a fault in another slot of the bundle
    // leaves the accumulator as it was.
    cpu.set_reg(n ? REG_A1X : REG_A0X, uint32_t(r.acc >> 32));
    cpu.set_reg(n ? REG_A1W : REG_A0W, uint32_t(r.acc));
    if (n) {
      cpu.s.astat.av1 = r.av;
      if (r.av) cpu.s.astat.av1s = 1;
    } else {
      cpu.s.astat.av0 = r.av;
      if (r.av) cpu.s.astat.av0s = 1;
    }
  };
  if (mac1 && f.op1 != 3) update_acc(1, r1);
  if (mac0 && f.op0 != 3) update_acc(0, r0);

  if (f.w1) {
    if (f.P) {
      cpu.set_reg(REG_R0 + f.dst + 1, r1.result);  // the sim's R7+1 is P0
    } else {
      cpu.set_dreg_hi(f.dst, uint16_t(r1.result));
    }
  }
  if (f.w0) {
    if (f.P) {
      cpu.set_dreg(f.dst, r0.result);
    } else {
      cpu.set_dreg_lo(f.dst, uint16_t(r0.result));
    }
  }

  if (f.P || f.w0 || f.w1) set_v(cpu, (f.w1 && r1.v) || (f.w0 && r0.v));

  // Only the pure moves from an accumulator (op == 3) set AZ/AN.
  const bool move1 = f.w1 && f.op1 == 3;
  const bool move0 = f.w0 && f.op0 == 3;
  if (move1 || move0) {
    cpu.s.astat.az = (move1 && r1.result == 0) || (move0 && r0.result == 0);
    cpu.s.astat.an = (move1 && r1.n) || (move0 && r0.n);
  }
}

void exec_dsp32mult(Cpu& cpu, const Insn& insn) {
  const MacFields f(insn);
  if (!f.w1 && !f.w0) cpu.illegal_instruction();
  if (!mac::in_set(f.mmod, f.P ? kMultModesPair : kMultModesHalf)) cpu.illegal_instruction();
  if (f.op1 != 0 || f.op0 != 0) cpu.illegal_instruction();
  if (f.P && ((f.dst & 1) || !mac::pair_move_mode(f.mmod))) cpu.illegal_instruction();
  if (!f.P && !mac::half_move_mode(f.mmod)) cpu.illegal_instruction();

  const bool biased = cpu.s.astat.rnd_mod;
  const uint32_t s0 = cpu.dreg(f.src0), s1 = cpu.dreg(f.src1);
  bool v = false;
  if (f.w1) {
    const mac::Product p = mac::multiply(half(s0, f.h01), half(s1, f.h11), f.mmod, f.MM);
    const uint32_t res = mac::extract(p.value, f.mmod, f.MM, f.P, biased, v);
    v |= p.saturated;
    if (f.P) {
      cpu.set_dreg(f.dst + 1, res);
    } else {
      cpu.set_dreg_hi(f.dst, uint16_t(res));
    }
  }
  if (f.w0) {
    const mac::Product p = mac::multiply(half(s0, f.h00), half(s1, f.h10), f.mmod, false);
    const uint32_t res = mac::extract(p.value, f.mmod, false, f.P, biased, v);
    v |= p.saturated;
    if (f.P) {
      cpu.set_dreg(f.dst, res);
    } else {
      cpu.set_dreg_lo(f.dst, uint16_t(res));
    }
  }
  set_v(cpu, v);
}

}  // namespace orgsim::isa
