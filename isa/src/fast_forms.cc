// The fast engine's per-form handlers (docs/performance.md, "Fast engine").
//
// select_fast() runs once per decoded slot: it looks at the encoding group's
// fields, and when the instruction is one of the forms below and is legal in
// its slot of the bundle, it picks the handler made for that form (template
// parameters fix the options, FastInsn carries the register numbers and
// immediates). Everything else runs its group routine (sem_*.cc) unchanged,
// so illegal encodings, rare options and the exceptions they raise behave
// exactly as they do on the reference engine.
//
// Every handler computes what its group routine computes, in the same
// order: all operands are read before any register is written and every
// memory access that can fault comes before the first register write. With
// kDirect (a one-slot bundle) the writes go straight into the registers;
// otherwise they are queued as the group routines queue them.
#include <cstddef>

#include "alu_flags.h"
#include "exec.h"

namespace orgsim::isa {

namespace {

using namespace alu;

// The registers of groups 0-3 (R, P, I, M, B, L) are consecutive words of
// CpuState, so (group << 3 | reg) is their word index; RETS has one too.
static_assert(offsetof(CpuState, dpreg) == 0 && offsetof(CpuState, i) == 64 &&
              offsetof(CpuState, m) == 80 && offsetof(CpuState, b) == 96 &&
              offsetof(CpuState, l) == 112);
static_assert(offsetof(CpuState, rets) % 4 == 0 && offsetof(CpuState, rets) / 4 < 256);
constexpr uint8_t kRetsWord = offsetof(CpuState, rets) / 4;

inline uint32_t& word(CpuState& s, unsigned index) {
  return reinterpret_cast<uint32_t*>(reinterpret_cast<char*>(&s))[index];
}

uint32_t sext16(uint16_t v) { return uint32_t(int32_t(int16_t(v))); }
uint32_t sext8(uint8_t v) { return uint32_t(int32_t(int8_t(v))); }

// --- loads and stores --------------------------------------------------------

enum Width : uint8_t { W32, U16, S16, U8, S8 };

template <Width kW>
uint32_t load(Cpu& cpu, uint32_t addr) {
  if constexpr (kW == W32) return cpu.load32(addr);
  if constexpr (kW == U16) return cpu.load16(addr);
  if constexpr (kW == S16) return sext16(cpu.load16(addr));
  if constexpr (kW == U8) return cpu.load8(addr);
  if constexpr (kW == S8) return sext8(cpu.load8(addr));
}

template <Width kW>
void store(Cpu& cpu, uint32_t addr, uint32_t v) {
  if constexpr (kW == W32) cpu.store32(addr, v);
  if constexpr (kW == U16) cpu.store16(addr, uint16_t(v));
  if constexpr (kW == U8) cpu.store8(addr, uint8_t(v));
}

// reg = [ptr + imm] / [ptr] with an optional post-modify of ptr by imm
// (kMod): a = destination word, b = pointer word.
template <bool kDirect, Width kW, bool kMod>
void load_ptr(Cpu& cpu, const FastInsn& x) {
  const uint32_t base = word(cpu.s, x.b);
  const uint32_t addr = kMod ? base : base + x.imm;
  const uint32_t v = load<kW>(cpu, addr);
  cpu.write_reg<kDirect>(word(cpu.s, x.a), v);
  if constexpr (kMod) cpu.write_reg<kDirect>(word(cpu.s, x.b), base + x.imm);
}

template <bool kDirect, Width kW, bool kMod>
void store_ptr(Cpu& cpu, const FastInsn& x) {
  const uint32_t base = word(cpu.s, x.b);
  const uint32_t addr = kMod ? base : base + x.imm;
  store<kW>(cpu, addr, word(cpu.s, x.a));
  if constexpr (kMod) cpu.write_reg<kDirect>(word(cpu.s, x.b), base + x.imm);
}

// LDSTpmod: [P ++ Pidx]; a = data register, b = pointer word, c = index
// word. kOp: W << 2 | aop.
template <bool kDirect, unsigned kOp, bool kMod>
void ldst_pmod(Cpu& cpu, const FastInsn& x) {
  const uint32_t addr = word(cpu.s, x.b), step = word(cpu.s, x.c);
  switch (kOp) {
    case 0: cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], cpu.load32(addr)); break;
    case 1: cpu.write_dreg_half<kDirect>(x.a, false, cpu.load16(addr)); break;
    case 2: cpu.write_dreg_half<kDirect>(x.a, true, cpu.load16(addr)); break;
    case 3: cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], cpu.load16(addr)); break;
    case 4: cpu.store32(addr, cpu.s.dpreg[x.a]); break;
    case 5: cpu.store16(addr, uint16_t(cpu.s.dpreg[x.a])); break;
    case 6: cpu.store16(addr, uint16_t(cpu.s.dpreg[x.a] >> 16)); break;
    default: cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], sext16(cpu.load16(addr))); break;
  }
  if constexpr (kMod) cpu.write_reg<kDirect>(word(cpu.s, x.b), addr + step);
}

// dspLDST: [I++], [I--], [I], [I ++ M]; a = Dreg, b = I, c = M.
// kPart: 0 the whole register, 1 the low half, 2 the high half.
template <bool kDirect, unsigned kAop, unsigned kPart, bool kStore>
void dsp_ldst(Cpu& cpu, const FastInsn& x) {
  constexpr int32_t kSize = kPart == 0 ? 4 : 2;
  uint32_t addr = cpu.s.i[x.b];
  uint32_t next = 0;
  if constexpr (kAop == 0) next = cpu.dag_add(x.b, kSize);
  if constexpr (kAop == 1) next = cpu.dag_sub(x.b, kSize);
  if constexpr (kAop == 3) next = cpu.dag_add(x.b, int32_t(cpu.s.m[x.c]));
  if constexpr (kStore) {
    const uint32_t v = cpu.s.dpreg[x.a];
    if constexpr (kPart == 0) {
      cpu.store32(addr, v);
    } else {
      cpu.store16(addr, uint16_t(kPart == 1 ? v : v >> 16));
    }
    if constexpr (kAop != 2) cpu.write_reg<kDirect>(cpu.s.i[x.b], next);
  } else {
    uint32_t v;
    if constexpr (kPart == 0) {
      if (cpu.align_exception_disabled()) addr &= ~3u;
      v = cpu.load32(addr);
    } else {
      v = cpu.load16(addr);
    }
    if constexpr (kAop != 2) cpu.write_reg<kDirect>(cpu.s.i[x.b], next);
    if constexpr (kPart == 0) {
      cpu.write_reg<kDirect>(cpu.s.dpreg[x.a], v);
    } else {
      cpu.write_dreg_half<kDirect>(x.a, kPart == 2, uint16_t(v));
    }
  }
}

// dagMODik / dagMODim: I +/-= 2, 4 or M; b = I, c = M.
template <bool kDirect, bool kSub, bool kByM>
void dag_modify(Cpu& cpu, const FastInsn& x) {
  const int32_t m = kByM ? int32_t(cpu.s.m[x.c]) : int32_t(x.imm);
  cpu.write_reg<kDirect>(cpu.s.i[x.b], kSub ? cpu.dag_sub(x.b, m) : cpu.dag_add(x.b, m));
}

// --- 16-bit ALU (never in a parallel bundle: always direct) ------------------

// CC = x op y / x op imm3; a, b = operand words (D or P), imm = the constant.
template <unsigned kOpc, bool kPtr, bool kImm>
void cc_compare(Cpu& cpu, const FastInsn& x) {
  constexpr bool kSigned = kOpc < 3;
  Astat& a = cpu.s.astat;
  const uint32_t lhs = cpu.s.dpreg[x.a];
  const uint32_t rhs = kImm ? x.imm : cpu.s.dpreg[x.b];
  const uint32_t diff = lhs - rhs;
  const bool ovf = ((lhs ^ rhs) & (lhs ^ diff)) >> 31;
  const bool az = diff == 0;
  const bool ac0 = rhs <= lhs;
  const bool an = kSigned ? bool(diff >> 31) != ovf : rhs > lhs;
  switch (kOpc) {
    case 0: a.cc = az; break;
    case 1: a.cc = an; break;
    case 2: a.cc = an || az; break;
    case 3: a.cc = !ac0; break;
    default: a.cc = !ac0 || az; break;
  }
  if constexpr (!kPtr) {
    a.az = az;
    a.an = an;
    set_ac0(a, ac0);
  }
}

// COMP3op: a = destination, b = src0, c = src1.
template <unsigned kOpc>
void comp3op(Cpu& cpu, const FastInsn& x) {
  Astat& a = cpu.s.astat;
  uint32_t* r = cpu.s.dpreg;
  const uint32_t y = r[x.b], z = r[x.c];
  switch (kOpc) {
    case 0: r[x.a] = add32(a, y, z); break;
    case 1: r[x.a] = sub32(a, y, z); break;
    case 2: r[x.a] = logical(a, y & z); break;
    case 3: r[x.a] = logical(a, y | z); break;
    case 4: r[x.a] = logical(a, y ^ z); break;
    default: r[x.a] = y + (z << (kOpc >= 5 ? kOpc - 5 : 0)); break;  // P form: P words
  }
}

// Rd = imm7 / Rd += imm7 (flags), Pd = imm7 / Pd += imm7; a = register word.
void set_imm(Cpu& cpu, const FastInsn& x) { word(cpu.s, x.a) = x.imm; }
void add_imm_dreg(Cpu& cpu, const FastInsn& x) {
  cpu.s.dpreg[x.a] = add32(cpu.s.astat, cpu.s.dpreg[x.a], x.imm);
}
void add_imm_preg(Cpu& cpu, const FastInsn& x) { cpu.s.dpreg[x.a] += x.imm; }

// LDIMMhalf reg.L = imm16 / reg.H = imm16 (groups 0-3).
template <bool kHigh>
void set_half_imm(Cpu& cpu, const FastInsn& x) {
  uint32_t& r = word(cpu.s, x.a);
  r = kHigh ? (r & 0xFFFFu) | x.imm << 16 : (r & 0xFFFF0000u) | x.imm;
}

// Register moves within groups 0-3 (and RETS pushes/pops): a = to, b = from.
void move_word(Cpu& cpu, const FastInsn& x) { word(cpu.s, x.a) = word(cpu.s, x.b); }

// ALU2op: a = Rd, b = Rs.
template <unsigned kOpc>
void alu2op(Cpu& cpu, const FastInsn& x) {
  Astat& a = cpu.s.astat;
  const uint32_t d = cpu.s.dpreg[x.a], s = cpu.s.dpreg[x.b];
  uint32_t r;
  switch (kOpc) {
    case 0: r = ashift_right(a, d, s); break;
    case 1: r = s <= 31 ? lshift_right(a, d, s) : 0; break;
    case 2: r = lshift_left(a, d, s); break;
    case 3: r = d * s; break;
    case 10: r = logical(a, sext16(uint16_t(s))); break;
    case 11: r = logical(a, uint16_t(s)); break;
    case 12: r = logical(a, sext8(uint8_t(s))); break;
    case 13: r = logical(a, uint8_t(s)); break;
    case 14: r = negate(a, s); break;
    default: r = logical(a, ~s); break;
  }
  cpu.s.dpreg[x.a] = r;
}

// PTR2op: a = Pd word, b = Ps word.
template <unsigned kOpc>
void ptr2op(Cpu& cpu, const FastInsn& x) {
  const uint32_t d = cpu.s.dpreg[x.a], s = cpu.s.dpreg[x.b];
  uint32_t r;
  switch (kOpc) {
    case 0: r = d - s; break;
    case 1: r = s << 2; break;
    case 3: r = s >> 2; break;
    case 4: r = s >> 1; break;
    case 6: r = (d + s) << 1; break;
    default: r = (d + s) << 2; break;
  }
  cpu.s.dpreg[x.a] = r;
}

// LOGI2op: a = Rd, imm = uimm5.
template <unsigned kOpc>
void logi2op(Cpu& cpu, const FastInsn& x) {
  Astat& a = cpu.s.astat;
  const uint32_t d = cpu.s.dpreg[x.a], u = x.imm;
  switch (kOpc) {
    case 0: a.cc = !((d >> u) & 1); return;
    case 1: a.cc = (d >> u) & 1; return;
    case 2: cpu.s.dpreg[x.a] = logical(a, d | 1u << u); return;
    case 3: cpu.s.dpreg[x.a] = logical(a, d ^ 1u << u); return;
    case 4: cpu.s.dpreg[x.a] = logical(a, d & ~(1u << u)); return;
    case 5: cpu.s.dpreg[x.a] = ashift_right(a, d, u); return;
    case 6: cpu.s.dpreg[x.a] = lshift_right(a, d, u); return;
    default: cpu.s.dpreg[x.a] = lshift_left(a, d, u); return;
  }
}

// CC2dreg: a = Rd.
void dreg_from_cc(Cpu& cpu, const FastInsn& x) { cpu.s.dpreg[x.a] = cpu.s.astat.cc; }
void cc_from_dreg(Cpu& cpu, const FastInsn& x) { cpu.s.astat.cc = cpu.s.dpreg[x.a] != 0; }
void cc_negate(Cpu& cpu, const FastInsn&) { cpu.s.astat.cc = !cpu.s.astat.cc; }

// --- program flow ------------------------------------------------------------

void nop(Cpu&, const FastInsn&) {}

// IF [!]CC JUMP imm: the target is fixed at decode time; a = the CC value
// that takes it.
void cond_branch(Cpu& cpu, const FastInsn& x) {
  if (bool(cpu.s.astat.cc) == bool(x.a)) cpu.branch(x.imm);
}
void jump_imm(Cpu& cpu, const FastInsn& x) { cpu.branch(x.imm); }
void call_imm(Cpu& cpu, const FastInsn& x) {
  cpu.s.rets = cpu.loop_next_pc();
  cpu.branch(x.imm);
}
void rts(Cpu& cpu, const FastInsn&) {
  const uint32_t target = cpu.s.rets;
  cpu.check_branch_target(target);
  cpu.branch(target);
}
// JUMP/CALL (Preg) and (PC + Preg): a = P word, imm = base (0 or the PC).
template <bool kCall>
void branch_preg(Cpu& cpu, const FastInsn& x) {
  const uint32_t target = x.imm + cpu.s.dpreg[x.a];
  cpu.check_branch_target(target);
  if constexpr (kCall) cpu.s.rets = cpu.loop_next_pc();
  cpu.branch(target);
}

// [--SP] = reg and reg = [SP++] for groups 0-3 and RETS: a = register word.
void push_word(Cpu& cpu, const FastInsn& x) {
  const uint32_t sp = cpu.s.sp() - 4;
  cpu.store32(sp, word(cpu.s, x.a));
  cpu.s.sp() = sp;
}
void pop_word(Cpu& cpu, const FastInsn& x) {
  const uint32_t sp = cpu.s.sp();
  const uint32_t v = cpu.load32(sp);
  word(cpu.s, x.a) = v;
  cpu.s.sp() = sp + 4;
}

// --- selection ---------------------------------------------------------------

FastInsn make(FastFn fn, const Insn& insn, unsigned a = 0, unsigned b = 0, unsigned c = 0,
              uint32_t imm = 0) {
  FastInsn x;
  x.fn = fn;
  x.insn = insn;
  x.a = uint8_t(a);
  x.b = uint8_t(b);
  x.c = uint8_t(c);
  x.imm = imm;
  return x;
}

template <bool kDirect>
FastFn ldst_load(unsigned kind, bool mod) {
  // kind: sz << 1 | Z of LDST (0 R32, 1 P32, 2 U16, 3 S16, 4 U8, 5 S8).
  static constexpr FastFn kMod[6] = {load_ptr<kDirect, W32, true>, load_ptr<kDirect, W32, true>,
                                     load_ptr<kDirect, U16, true>, load_ptr<kDirect, S16, true>,
                                     load_ptr<kDirect, U8, true>,  load_ptr<kDirect, S8, true>};
  static constexpr FastFn kPlain[6] = {load_ptr<kDirect, W32, false>, load_ptr<kDirect, W32, false>,
                                       load_ptr<kDirect, U16, false>, load_ptr<kDirect, S16, false>,
                                       load_ptr<kDirect, U8, false>,  load_ptr<kDirect, S8, false>};
  return mod ? kMod[kind] : kPlain[kind];
}

template <bool kDirect>
FastFn ldst_store(unsigned kind, bool mod) {
  // kind: 0 R32, 1 P32, 2 R16, 4 R8 (3 and 5 do not exist).
  switch (kind) {
    case 0:
    case 1: return mod ? store_ptr<kDirect, W32, true> : store_ptr<kDirect, W32, false>;
    case 2: return mod ? store_ptr<kDirect, U16, true> : store_ptr<kDirect, U16, false>;
    case 4: return mod ? store_ptr<kDirect, U8, true> : store_ptr<kDirect, U8, false>;
    default: return nullptr;
  }
}

template <bool kDirect>
FastFn pmod_fn(unsigned op, bool mod) {
  static constexpr FastFn kMod[8] = {ldst_pmod<kDirect, 0, true>, ldst_pmod<kDirect, 1, true>,
                                     ldst_pmod<kDirect, 2, true>, ldst_pmod<kDirect, 3, true>,
                                     ldst_pmod<kDirect, 4, true>, ldst_pmod<kDirect, 5, true>,
                                     ldst_pmod<kDirect, 6, true>, ldst_pmod<kDirect, 7, true>};
  static constexpr FastFn kPlain[8] = {ldst_pmod<kDirect, 0, false>, ldst_pmod<kDirect, 1, false>,
                                       ldst_pmod<kDirect, 2, false>, ldst_pmod<kDirect, 3, false>,
                                       ldst_pmod<kDirect, 4, false>, ldst_pmod<kDirect, 5, false>,
                                       ldst_pmod<kDirect, 6, false>, ldst_pmod<kDirect, 7, false>};
  return mod ? kMod[op] : kPlain[op];
}

template <bool kDirect, bool kStore>
FastFn dsp_ldst_fn(unsigned aop, unsigned part) {
#define ORGSIM_DSP_LDST_ROW(aop)                                          \
  {                                                                       \
    dsp_ldst<kDirect, aop, 0, kStore>, dsp_ldst<kDirect, aop, 1, kStore>, \
        dsp_ldst<kDirect, aop, 2, kStore>                                 \
  }
  static constexpr FastFn kTable[4][3] = {ORGSIM_DSP_LDST_ROW(0), ORGSIM_DSP_LDST_ROW(1),
                                          ORGSIM_DSP_LDST_ROW(2), ORGSIM_DSP_LDST_ROW(3)};
#undef ORGSIM_DSP_LDST_ROW
  return kTable[aop][part];
}

// The forms a slot of a parallel bundle may hold (loads, stores, DAG
// modifies) come in a direct and a queued flavour; the rest only ever run
// alone.
template <bool kDirect>
FastFn select_memory(const Insn& insn, bool parallel, unsigned slot, FastInsn& x) {
  const uint16_t iw0 = insn.iw0;
  const bool second_dag = parallel && slot == 2;
  switch (insn.group) {
    case Group::LDST: {
      const unsigned reg = field(iw0, 0, 3), ptr = field(iw0, 3, 3), Z = field(iw0, 6, 1);
      const unsigned aop = field(iw0, 7, 2), W = field(iw0, 9, 1), sz = field(iw0, 10, 2);
      const unsigned kind = sz << 1 | Z;
      if (aop == 3 || second_dag || kind > 5) return nullptr;
      if (W == 0 && kind == 1 && aop < 2 && ptr == reg) return nullptr;
      const uint32_t step = 4u >> sz;
      x.a = uint8_t(kind == 1 ? 8 + reg : reg);
      x.b = uint8_t(8 + ptr);
      x.imm = aop == 0 ? step : aop == 1 ? 0u - step : 0;
      return W == 0 ? ldst_load<kDirect>(kind, aop < 2) : ldst_store<kDirect>(kind, aop < 2);
    }
    case Group::LDSTii: {
      const unsigned reg = field(iw0, 0, 3), ptr = field(iw0, 3, 3), offset = field(iw0, 6, 4);
      const unsigned op = field(iw0, 10, 2), W = field(iw0, 12, 1);
      if (second_dag) return nullptr;
      x.a = uint8_t(op == 3 ? 8 + reg : reg);
      x.b = uint8_t(8 + ptr);
      x.imm = offset * (op == 0 || op == 3 ? 4 : 2);
      if (W == 0) {
        static constexpr FastFn kLoads[4] = {
            load_ptr<kDirect, W32, false>, load_ptr<kDirect, U16, false>,
            load_ptr<kDirect, S16, false>, load_ptr<kDirect, W32, false>};
        return kLoads[op];
      }
      if (op == 2) return nullptr;
      return op == 1 ? store_ptr<kDirect, U16, false> : store_ptr<kDirect, W32, false>;
    }
    case Group::LDSTiiFP: {
      const unsigned reg = field(iw0, 0, 4), offset = field(iw0, 4, 5), W = field(iw0, 9, 1);
      if (second_dag) return nullptr;
      x.a = uint8_t(reg);
      x.b = REG_FP;
      x.imm = uint32_t((int32_t(offset) - 32) * 4);
      return W == 0 ? load_ptr<kDirect, W32, false> : store_ptr<kDirect, W32, false>;
    }
    case Group::LDSTpmod: {
      const unsigned ptr = field(iw0, 0, 3), idx = field(iw0, 3, 3), reg = field(iw0, 6, 3);
      const unsigned aop = field(iw0, 9, 2), W = field(iw0, 11, 1);
      if (second_dag) return nullptr;
      x.a = uint8_t(reg);
      x.b = uint8_t(8 + ptr);
      x.c = uint8_t(8 + idx);
      return pmod_fn<kDirect>(W << 2 | aop, ptr != idx);
    }
    case Group::dspLDST: {
      const unsigned reg = field(iw0, 0, 3), i = field(iw0, 3, 2), m = field(iw0, 5, 2);
      const unsigned aop = field(iw0, 7, 2), W = field(iw0, 9, 1);
      if (aop != 3 && m == 3) return nullptr;
      const unsigned part = aop == 3 || m == 0 ? 0 : m;
      x.a = uint8_t(reg);
      x.b = uint8_t(i);
      x.c = uint8_t(m);
      return W == 0 ? dsp_ldst_fn<kDirect, false>(aop, part)
                    : dsp_ldst_fn<kDirect, true>(aop, part);
    }
    case Group::dagMODik: {
      const unsigned i = field(iw0, 0, 2), op = field(iw0, 2, 2);
      if (second_dag) return nullptr;
      x.b = uint8_t(i);
      x.imm = op & 2 ? 4 : 2;
      return op & 1 ? dag_modify<kDirect, true, false> : dag_modify<kDirect, false, false>;
    }
    case Group::dagMODim: {
      const unsigned i = field(iw0, 0, 2), m = field(iw0, 2, 2);
      const unsigned op = field(iw0, 4, 1), br = field(iw0, 7, 1);
      if (second_dag || br) return nullptr;
      x.b = uint8_t(i);
      x.c = uint8_t(m);
      return op ? dag_modify<kDirect, true, true> : dag_modify<kDirect, false, true>;
    }
    default: return nullptr;
  }
}

template <unsigned kOpc>
FastFn cc_compare_fn(bool ptr, bool imm) {
  return ptr ? (imm ? cc_compare<kOpc, true, true> : cc_compare<kOpc, true, false>)
             : (imm ? cc_compare<kOpc, false, true> : cc_compare<kOpc, false, false>);
}

// Forms that never issue in a parallel bundle.
FastFn select_alone(const Insn& insn, uint32_t pc, FastInsn& x) {
  const uint16_t iw0 = insn.iw0;
  switch (insn.group) {
    case Group::CCflag: {
      const unsigned rx = field(iw0, 0, 3), ry = field(iw0, 3, 3), G = field(iw0, 6, 1);
      const unsigned opc = field(iw0, 7, 3), I = field(iw0, 10, 1);
      if (opc > 4) return nullptr;
      x.a = uint8_t(G ? 8 + rx : rx);
      x.b = uint8_t(G ? 8 + ry : ry);
      x.imm = I ? (opc < 3 ? uint32_t(sext(ry, 3)) : ry) : 0;
      static constexpr FastFn (*kByOpc[5])(bool, bool) = {
          cc_compare_fn<0>, cc_compare_fn<1>, cc_compare_fn<2>, cc_compare_fn<3>, cc_compare_fn<4>};
      return kByOpc[opc](G, I);
    }
    case Group::COMP3op: {
      const unsigned src0 = field(iw0, 0, 3), src1 = field(iw0, 3, 3);
      const unsigned dst = field(iw0, 6, 3), opc = field(iw0, 9, 3);
      const unsigned bank = opc >= 5 ? 8 : 0;
      x.a = uint8_t(bank + dst);
      x.b = uint8_t(bank + src0);
      x.c = uint8_t(bank + src1);
      static constexpr FastFn kOps[8] = {comp3op<0>, comp3op<1>, comp3op<2>, comp3op<3>,
                                         comp3op<4>, comp3op<5>, comp3op<6>, comp3op<7>};
      return kOps[opc];
    }
    case Group::COMPI2opD:
    case Group::COMPI2opP: {
      const bool ptr = insn.group == Group::COMPI2opP;
      x.a = uint8_t((ptr ? 8 : 0) + field(iw0, 0, 3));
      x.imm = uint32_t(sfield(iw0, 3, 7));
      if (field(iw0, 10, 1) == 0) return set_imm;
      return ptr ? add_imm_preg : add_imm_dreg;
    }
    case Group::LDIMMhalf: {
      const unsigned reg = field(iw0, 0, 3), grp = field(iw0, 3, 2);
      const unsigned S = field(iw0, 5, 1), H = field(iw0, 6, 1), Z = field(iw0, 7, 1);
      x.a = uint8_t(grp << 3 | reg);
      x.imm = insn.iw1;
      if (H == 0 && S == 1 && Z == 0) {
        x.imm = sext16(insn.iw1);
        return set_imm;
      }
      if (H == 0 && S == 0 && Z == 1) return set_imm;
      if (H == 0 && S == 0 && Z == 0) return set_half_imm<false>;
      if (H == 1 && S == 0 && Z == 0) return set_half_imm<true>;
      return nullptr;
    }
    case Group::REGMV: {
      const unsigned gd = field(iw0, 9, 3), gs = field(iw0, 6, 3);
      if (gs >= 4 || gd >= 4) return nullptr;
      x.a = uint8_t(gd << 3 | field(iw0, 3, 3));
      x.b = uint8_t(gs << 3 | field(iw0, 0, 3));
      return move_word;
    }
    case Group::ALU2op: {
      const unsigned opc = field(iw0, 6, 4);
      x.a = uint8_t(field(iw0, 0, 3));
      x.b = uint8_t(field(iw0, 3, 3));
      static constexpr FastFn kOps[16] = {alu2op<0>,  alu2op<1>,  alu2op<2>,  alu2op<3>,
                                          nullptr,    nullptr,    nullptr,    nullptr,
                                          nullptr,    nullptr,    alu2op<10>, alu2op<11>,
                                          alu2op<12>, alu2op<13>, alu2op<14>, alu2op<15>};
      return kOps[opc];
    }
    case Group::PTR2op: {
      const unsigned opc = field(iw0, 6, 3);
      x.a = uint8_t(8 + field(iw0, 0, 3));
      x.b = uint8_t(8 + field(iw0, 3, 3));
      static constexpr FastFn kOps[8] = {ptr2op<0>, ptr2op<1>, nullptr,   ptr2op<3>,
                                         ptr2op<4>, nullptr,   ptr2op<6>, ptr2op<7>};
      return kOps[opc];
    }
    case Group::LOGI2op: {
      x.a = uint8_t(field(iw0, 0, 3));
      x.imm = field(iw0, 3, 5);
      static constexpr FastFn kOps[8] = {logi2op<0>, logi2op<1>, logi2op<2>, logi2op<3>,
                                         logi2op<4>, logi2op<5>, logi2op<6>, logi2op<7>};
      return kOps[field(iw0, 8, 3)];
    }
    case Group::CC2dreg: {
      const unsigned reg = field(iw0, 0, 3), op = field(iw0, 3, 2);
      x.a = uint8_t(reg);
      if (op == 0) return dreg_from_cc;
      if (op == 1) return cc_from_dreg;
      if (op == 3 && reg == 0) return cc_negate;
      return nullptr;
    }
    case Group::BRCC:
      x.a = uint8_t(field(iw0, 11, 1));
      x.imm = pc + uint32_t(sfield(iw0, 0, 10) * 2);
      return cond_branch;
    case Group::UJUMP: x.imm = pc + uint32_t(sfield(iw0, 0, 12) * 2); return jump_imm;
    case Group::CALLa: {
      const uint32_t offset = uint32_t(field(iw0, 0, 8)) << 16 | insn.iw1;
      x.imm = pc + uint32_t(sext(offset, 24) * 2);
      return field(iw0, 8, 1) ? call_imm : jump_imm;
    }
    case Group::ProgCtrl: {
      const unsigned prgfunc = field(iw0, 4, 4), poprnd = field(iw0, 0, 4);
      if (prgfunc == 0 && poprnd == 0) return nop;
      if (prgfunc == 1 && poprnd == 0) return rts;
      if (prgfunc >= 5 && prgfunc <= 8 && poprnd < 8) {
        x.a = uint8_t(8 + poprnd);
        x.imm = prgfunc == 7 || prgfunc == 8 ? pc : 0;
        return prgfunc == 6 || prgfunc == 7 ? branch_preg<true> : branch_preg<false>;
      }
      return nullptr;
    }
    case Group::PushPopReg: {
      const unsigned W = field(iw0, 6, 1), grp = field(iw0, 3, 3), reg = field(iw0, 0, 3);
      const unsigned allreg = grp << 3 | reg;
      const bool plain = grp < 4 && (W == 1 || grp >= 2);
      if (!plain && allreg != REG_RETS) return nullptr;
      x.a = allreg == REG_RETS ? kRetsWord : uint8_t(allreg);
      return W ? push_word : pop_word;
    }
    default: return nullptr;
  }
}

}  // namespace

FastInsn select_fast(const Insn& insn, bool parallel, unsigned slot, uint32_t pc) {
  FastInsn x = make(kGroupFallback[unsigned(insn.group)], insn);
  FastFn fn = parallel ? select_memory<false>(insn, parallel, slot, x)
                       : select_memory<true>(insn, parallel, slot, x);
  if (!fn && !parallel) fn = select_alone(insn, pc, x);
  if (!fn && insn.group == Group::dsp32shiftimm) fn = select_dsp32shiftimm_fast(insn, !parallel, x);
  if (!fn && insn.group == Group::dsp32mult) fn = select_dsp32mult_fast(insn, !parallel, x);
  if (!fn && insn.group == Group::dsp32alu) fn = select_dsp32alu_fast(insn, !parallel, x);
  // MNOP and NOP do nothing in any slot (their routines check nothing).
  if (!fn && insn.group == Group::dsp32mac && is_mnop(insn)) fn = nop;
  if (!fn && insn.group == Group::ProgCtrl && insn.iw0 == 0x0000) fn = nop;
  if (fn) {
    x.fn = fn;
  } else {
    x = make(kGroupFallback[unsigned(insn.group)], insn);
  }
  return x;
}

}  // namespace orgsim::isa
