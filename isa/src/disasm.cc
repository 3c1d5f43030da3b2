// Blackfin disassembler producing GNU objdump's text (binutils 2.40).
//
// Every encoding group has one function that reads the group's named fields
// and appends the instruction's text to a Slot, or returns false when objdump
// calls that field combination illegal. The slot and bundle rules (what may
// sit in a parallel bundle, MNOP, ILLEGAL, where objdump ends a line with a
// comment instead of ';') live in disassemble().
#include "orgsim/isa/disasm.h"

#include <array>
#include <cinttypes>
#include <cstdio>
#include <initializer_list>
#include <string_view>

#include "exec.h"
#include "orgsim/bf537.h"

namespace orgsim::isa {

namespace {

// ---- register names -------------------------------------------------------

constexpr const char* kDreg[8] = {"R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7"};
constexpr const char* kDregL[8] = {"R0.L", "R1.L", "R2.L", "R3.L", "R4.L", "R5.L", "R6.L", "R7.L"};
constexpr const char* kDregH[8] = {"R0.H", "R1.H", "R2.H", "R3.H", "R4.H", "R5.H", "R6.H", "R7.H"};
constexpr const char* kDregB[8] = {"R0.B", "R1.B", "R2.B", "R3.B", "R4.B", "R5.B", "R6.B", "R7.B"};
constexpr const char* kPreg[8] = {"P0", "P1", "P2", "P3", "P4", "P5", "SP", "FP"};
constexpr const char* kIreg[4] = {"I0", "I1", "I2", "I3"};
constexpr const char* kMreg[4] = {"M0", "M1", "M2", "M3"};

// (grp << 3 | reg) with grp 0-3: data, pointer, I/M, B/L registers; whole,
// low half and high half.
constexpr const char* kReg32[32] = {
    "R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7", "P0", "P1", "P2", "P3", "P4", "P5", "SP", "FP",
    "I0", "I1", "I2", "I3", "M0", "M1", "M2", "M3", "B0", "B1", "B2", "B3", "L0", "L1", "L2", "L3"};
constexpr const char* kReg32L[32] = {
    "R0.L", "R1.L", "R2.L", "R3.L", "R4.L", "R5.L", "R6.L", "R7.L", "P0.L", "P1.L", "P2.L",
    "P3.L", "P4.L", "P5.L", "SP.L", "FP.L", "I0.L", "I1.L", "I2.L", "I3.L", "M0.L", "M1.L",
    "M2.L", "M3.L", "B0.L", "B1.L", "B2.L", "B3.L", "L0.L", "L1.L", "L2.L", "L3.L"};
constexpr const char* kReg32H[32] = {
    "R0.H", "R1.H", "R2.H", "R3.H", "R4.H", "R5.H", "R6.H", "R7.H", "P0.H", "P1.H", "P2.H",
    "P3.H", "P4.H", "P5.H", "SP.H", "FP.H", "I0.H", "I1.H", "I2.H", "I3.H", "M0.H", "M1.H",
    "M2.H", "M3.H", "B0.H", "B1.H", "B2.H", "B3.H", "L0.H", "L1.H", "L2.H", "L3.H"};

// The full register map (grp 0-7, reg 0-7); nullptr marks reserved encodings.
constexpr const char* kAllReg[64] = {
    "R0",    "R1",      "R2",     "R3",    "R4",    "R5",    "R6",     "R7",       //
    "P0",    "P1",      "P2",     "P3",    "P4",    "P5",    "SP",     "FP",       //
    "I0",    "I1",      "I2",     "I3",    "M0",    "M1",    "M2",     "M3",       //
    "B0",    "B1",      "B2",     "B3",    "L0",    "L1",    "L2",     "L3",       //
    "A0.X",  "A0.W",    "A1.X",   "A1.W",  nullptr, nullptr, "ASTAT",  "RETS",     //
    nullptr, nullptr,   nullptr,  nullptr, nullptr, nullptr, nullptr,  nullptr,    //
    "LC0",   "LT0",     "LB0",    "LC1",   "LT1",   "LB1",   "CYCLES", "CYCLES2",  //
    "USP",   "SEQSTAT", "SYSCFG", "RETI",  "RETX",  "RETN",  "RETE",   "EMUDAT"};

// objdump prints this where an instruction names a reserved register.
constexpr const char* kIllegalReg = "...... Illegal register .......";

const char* allreg(unsigned grp, unsigned reg) {
  const char* name = kAllReg[(grp << 3 | reg) & 63];
  return name ? name : kIllegalReg;
}

// ASTAT bits by bit number; nullptr for bits without a name.
constexpr const char* kStatBit[32] = {
    "AZ",      "AN",    "AC0_COPY", "V_COPY", nullptr, nullptr, "AQ",    nullptr,  //
    "RND_MOD", nullptr, nullptr,    nullptr,  "AC0",   "AC1",   nullptr, nullptr,  //
    "AV0",     "AV0S",  "AV1",      "AV1S",   nullptr, nullptr, nullptr, nullptr,  //
    "V",       "VS",    nullptr,    nullptr,  nullptr, nullptr, nullptr, nullptr};

// ---- immediates, in objdump's styles -----------------------------------------

// Lower-case hex digits without prefix.
std::string hexdigits(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%" PRIx64, v);
  return buf;
}
// Unsigned constant: "0x1f".
std::string uhex(uint64_t v) { return "0x" + hexdigits(v); }
// Signed constant: "0x1f", "-0x4".
std::string shex(int64_t v) { return v < 0 ? "-0x" + hexdigits(uint64_t(-v)) : uhex(uint64_t(v)); }
// Decimal, right-aligned in `width` columns (objdump's comments use 3).
std::string dec(int64_t v, int width = 0) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%*" PRId64, width, v);
  return buf;
}
// A pc-relative target: the field sign-extended, scaled, added to pc, as a
// 32-bit address in hex digits (the text in front already says "0x").
std::string target(uint32_t pc, uint32_t offset, unsigned bits, unsigned scale) {
  return hexdigits(uint32_t(pc + uint32_t(sext(offset, bits)) * (1u << scale)));
}

// ---- output ---------------------------------------------------------------------

struct Slot {
  Slot(DisasmState& state, uint32_t slot_pc, bool in_parallel)
      : st(state), pc(slot_pc), parallel(in_parallel) {}
  DisasmState& st;
  uint32_t pc;
  bool parallel;         // slot 1 or 2 of a bundle: most groups are illegal there
  bool comment = false;  // the text already ends in ";\t\t/* ... */"
  std::string text;
};

template <class... Parts>
bool emit(Slot& s, const Parts&... parts) {
  (s.text.append(std::string_view(parts)), ...);
  return true;
}

// Appends `pattern` with $0..$9 replaced by args[0..9].
bool emitf(Slot& s, std::string_view pattern, std::initializer_list<std::string_view> args) {
  for (size_t k = 0; k < pattern.size(); ++k) {
    const char c = pattern[k];
    if (c == '$' && k + 1 < pattern.size() && unsigned(pattern[k + 1] - '0') < args.size()) {
      s.text.append(args.begin()[pattern[++k] - '0']);
    } else {
      s.text.push_back(c);
    }
  }
  return true;
}

// ---- 16-bit groups ----------------------------------------------------------------

bool dis_ProgCtrl(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned prgfunc = field(iw0, 4, 4), poprnd = field(iw0, 0, 4);
  if (prgfunc == 0 && poprnd == 0) return emit(s, "NOP");
  if (s.parallel) return false;
  static constexpr const char* kReturn[5] = {"RTS", "RTI", "RTX", "RTN", "RTE"};
  static constexpr const char* kSync[6] = {"IDLE", nullptr, nullptr, "CSYNC", "SSYNC", "EMUEXCPT"};
  switch (prgfunc) {
    case 1: return poprnd < 5 && emit(s, kReturn[poprnd]);
    case 2: return poprnd < 6 && kSync[poprnd] && emit(s, kSync[poprnd]);
    case 3: return poprnd < 8 && emit(s, "CLI ", kDreg[poprnd]);
    case 4: return poprnd < 8 && emit(s, "STI ", kDreg[poprnd]);
    case 5: return poprnd < 8 && emit(s, "JUMP (", kPreg[poprnd], ")");
    case 6: return poprnd < 8 && emit(s, "CALL (", kPreg[poprnd], ")");
    case 7: return poprnd < 8 && emit(s, "CALL (PC + ", kPreg[poprnd], ")");
    case 8: return poprnd < 8 && emit(s, "JUMP (PC + ", kPreg[poprnd], ")");
    case 9: return emit(s, "RAISE ", uhex(poprnd));
    case 10: return emit(s, "EXCPT ", uhex(poprnd));
    case 11: return poprnd <= 5 && emit(s, "TESTSET (", kPreg[poprnd], ")");
    default: return false;
  }
}

bool dis_CaCTRL(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned a = field(iw0, 5, 1), op = field(iw0, 3, 2), reg = field(iw0, 0, 3);
  static constexpr const char* kOp[4] = {"PREFETCH[", "FLUSHINV[", "FLUSH[", "IFLUSH["};
  if (s.parallel) return false;
  return emit(s, kOp[op], kPreg[reg], a ? "++]" : "]");
}

bool dis_PushPopReg(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned W = field(iw0, 6, 1), grp = field(iw0, 3, 3), reg = field(iw0, 0, 3);
  const char* name = kAllReg[grp << 3 | reg];
  if (s.parallel || !name) return false;
  // Data and pointer registers are popped with the LDST post-increment form;
  // SP cannot be pushed.
  if (W == 0) return grp >= 2 && emit(s, name, " = [SP++]");
  return !(grp == 1 && reg == 6) && emit(s, "[--SP] = ", name);
}

bool dis_PushPopMultiple(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned d = field(iw0, 8, 1), p = field(iw0, 7, 1), W = field(iw0, 6, 1);
  const unsigned dr = field(iw0, 3, 3), pr = field(iw0, 0, 3);
  if (s.parallel || pr > 5) return false;
  std::string list;
  if (d && p) {
    list = "(R7:" + dec(dr) + ", P5:" + dec(pr) + ")";
  } else if (d && pr == 0) {
    list = "(R7:" + dec(dr) + ")";
  } else if (p && dr == 0) {
    list = "(P5:" + dec(pr) + ")";
  } else {
    return false;
  }
  return W ? emit(s, "[--SP] = ", list) : emit(s, list, " = [SP++]");
}

bool dis_CCmv(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned T = field(iw0, 8, 1), d = field(iw0, 7, 1), sg = field(iw0, 6, 1);
  const unsigned dst = field(iw0, 3, 3), src = field(iw0, 0, 3);
  if (s.parallel) return false;
  return emit(s, T ? "IF CC " : "IF !CC ", d ? kPreg[dst] : kDreg[dst], " = ",
              sg ? kPreg[src] : kDreg[src]);
}

bool dis_CCflag(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned I = field(iw0, 10, 1), opc = field(iw0, 7, 3), G = field(iw0, 6, 1);
  const unsigned y = field(iw0, 3, 3), x = field(iw0, 0, 3);
  static constexpr const char* kCmp[8] = {" == ", " < ",  " <= ", " < ",
                                          " <= ", " == ", " < ",  " <= "};
  if (s.parallel) return false;
  if (opc >= 5) {  // accumulator compares
    return I == 0 && G == 0 && x == 0 && y == 0 && emit(s, "CC = A0", kCmp[opc], "A1");
  }
  const char* const* regs = G ? kPreg : kDreg;
  const bool unsigned_cmp = opc >= 3;
  const std::string rhs = !I ? std::string(regs[y]) : unsigned_cmp ? uhex(y) : shex(sext(y, 3));
  return emit(s, "CC = ", regs[x], kCmp[opc], rhs, unsigned_cmp ? " (IU)" : "");
}

bool dis_CC2dreg(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned op = field(iw0, 3, 2), reg = field(iw0, 0, 3);
  if (s.parallel) return false;
  switch (op) {
    case 0: return emit(s, kDreg[reg], " = CC");
    case 1: return emit(s, "CC = ", kDreg[reg]);
    case 3: return reg == 0 && emit(s, "CC = !CC");
    default: return false;
  }
}

bool dis_CC2stat(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned D = field(iw0, 7, 1), op = field(iw0, 5, 2), cbit = field(iw0, 0, 5);
  static constexpr const char* kOp[4] = {"", "|", "&", "^"};
  if (s.parallel || cbit == 5) return false;  // bit 5 is CC itself
  const std::string bit =
      kStatBit[cbit] ? kStatBit[cbit] : "ASTAT[" + dec(cbit) + " /* unused bit */]";
  return D ? emit(s, bit, " ", kOp[op], "= CC") : emit(s, "CC ", kOp[op], "= ", bit);
}

bool dis_BRCC(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned T = field(iw0, 11, 1), B = field(iw0, 10, 1), offset = field(iw0, 0, 10);
  if (s.parallel) return false;
  return emit(s, T ? "IF CC JUMP 0x" : "IF !CC JUMP 0x", target(s.pc, offset, 10, 1),
              B ? " (BP)" : "");
}

bool dis_UJUMP(Slot& s, uint16_t iw0, uint16_t) {
  if (s.parallel) return false;
  return emit(s, "JUMP.S 0x", target(s.pc, field(iw0, 0, 12), 12, 1));
}

// Which register-to-register moves exist (objdump's reading of the manual).
bool regmv_valid(unsigned gd, unsigned dst, unsigned gs, unsigned src) {
  const auto acc = [](unsigned g, unsigned r) { return g == 4 && r < 4; };
  const auto usp = [](unsigned g, unsigned r) { return g == 7 && r == 0; };
  const auto emudat = [](unsigned g, unsigned r) { return g == 7 && r == 7; };
  if (!kAllReg[gs << 3 | src] || !kAllReg[gd << 3 | dst]) return false;
  if (gs < 2 || gd < 2) return true;  // a data or pointer register
  if (acc(gs, src) || (acc(gd, dst) && gs < 4)) return true;
  if (emudat(gd, dst) || (emudat(gs, src) && !acc(gd, dst))) return true;
  if (gs < 4 && gd < 4) return true;  // between DAG registers
  return usp(gs, src) && gd >= 4;     // USP to system registers
}

bool dis_REGMV(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned gd = field(iw0, 9, 3), gs = field(iw0, 6, 3);
  const unsigned dst = field(iw0, 3, 3), src = field(iw0, 0, 3);
  return regmv_valid(gd, dst, gs, src) && emit(s, allreg(gd, dst), " = ", allreg(gs, src));
}

bool dis_ALU2op(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned opc = field(iw0, 6, 4), src = field(iw0, 3, 3), dst = field(iw0, 0, 3);
  // $0 = dst, $1 = src, $2 = src.L, $3 = src.B
  static constexpr const char* kText[16] = {"$0 >>>= $1",
                                            "$0 >>= $1",
                                            "$0 <<= $1",
                                            "$0 *= $1",
                                            "$0 = ($0 + $1) << 0x1",
                                            "$0 = ($0 + $1) << 0x2",
                                            nullptr,
                                            nullptr,
                                            "DIVQ ($0, $1)",
                                            "DIVS ($0, $1)",
                                            "$0 = $2 (X)",
                                            "$0 = $2 (Z)",
                                            "$0 = $3 (X)",
                                            "$0 = $3 (Z)",
                                            "$0 = -$1",
                                            "$0 =~ $1"};
  return kText[opc] && emitf(s, kText[opc], {kDreg[dst], kDreg[src], kDregL[src], kDregB[src]});
}

bool dis_PTR2op(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned opc = field(iw0, 6, 3), src = field(iw0, 3, 3), dst = field(iw0, 0, 3);
  static constexpr const char* kText[8] = {"$0 -= $1",
                                           "$0 = $1 << 0x2",
                                           nullptr,
                                           "$0 = $1 >> 0x2",
                                           "$0 = $1 >> 0x1",
                                           "$0 += $1 (BREV)",
                                           "$0 = ($0 + $1) << 0x1",
                                           "$0 = ($0 + $1) << 0x2"};
  return kText[opc] && emitf(s, kText[opc], {kPreg[dst], kPreg[src]});
}

bool dis_LOGI2op(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned opc = field(iw0, 8, 3), src = field(iw0, 3, 5), dst = field(iw0, 0, 3);
  static constexpr const char* kText[8] = {
      "CC = !BITTST ($0, $1)", "CC = BITTST ($0, $1)", "BITSET ($0, $1)", "BITTGL ($0, $1)",
      "BITCLR ($0, $1)",       "$0 >>>= $1",           "$0 >>= $1",       "$0 <<= $1"};
  if (s.parallel) return false;
  emitf(s, kText[opc], {kDreg[dst], uhex(src)});
  if (opc <= 4) {
    emit(s, ";\t\t/* bit", dec(src, 3), " */");
    s.comment = true;
  }
  return true;
}

bool dis_COMP3op(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned opc = field(iw0, 9, 3), dst = field(iw0, 6, 3);
  const unsigned src1 = field(iw0, 3, 3), src0 = field(iw0, 0, 3);
  // $0-$2 = dst, src0, src1 as data registers; $3-$5 as pointer registers.
  static constexpr const char* kText[8] = {
      "$0 = $1 + $2", "$0 = $1 - $2", "$0 = $1 & $2",          "$0 = $1 | $2",
      "$0 = $1 ^ $2", "$3 = $4 + $5", "$3 = $4 + ($5 << 0x1)", "$3 = $4 + ($5 << 0x2)"};
  const char* text = opc == 5 && src0 == src1 ? "$3 = $4 << 0x1" : kText[opc];
  return emitf(s, text,
               {kDreg[dst], kDreg[src0], kDreg[src1], kPreg[dst], kPreg[src0], kPreg[src1]});
}

// COMPI2opD (grp 0) and COMPI2opP (grp 1): reg = imm7 (X) and reg += imm7.
bool compi2op(Slot& s, uint16_t iw0, unsigned grp) {
  const unsigned op = field(iw0, 10, 1), src = field(iw0, 3, 7), dst = field(iw0, 0, 3);
  const int32_t imm = sext(src, 7);
  const char* name = kReg32[grp << 3 | dst];
  if (s.parallel) return false;
  s.comment = true;
  if (op == 1) return emit(s, name, " += ", shex(imm), ";\t\t/* (", dec(imm, 3), ") */");
  uint32_t& value = s.st.reg[grp << 3 | dst];
  value = uint32_t(imm);
  return emit(s, name, " = ", shex(imm), " (X);\t\t/*\t\t", name, "=", uhex(value), "(",
              dec(int32_t(value), 3), ") */");
}
bool dis_COMPI2opD(Slot& s, uint16_t iw0, uint16_t) { return compi2op(s, iw0, 0); }
bool dis_COMPI2opP(Slot& s, uint16_t iw0, uint16_t) { return compi2op(s, iw0, 1); }

bool dis_LDSTpmod(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned W = field(iw0, 11, 1), aop = field(iw0, 9, 2), reg = field(iw0, 6, 3);
  const unsigned idx = field(iw0, 3, 3), ptr = field(iw0, 0, 3);
  const char* half = aop == 1 ? kDregL[reg] : kDregH[reg];
  if (idx == ptr && (aop == 1 || aop == 2)) {  // no modify when the index is the pointer
    const std::string addr = std::string("W[") + kPreg[ptr] + "]";
    return W ? emit(s, addr, " = ", half) : emit(s, half, " = ", addr);
  }
  const std::string addr =
      std::string(aop == 0 ? "[" : "W[") + kPreg[ptr] + " ++ " + kPreg[idx] + "]";
  if (aop == 3) return emit(s, kDreg[reg], " = ", addr, W ? " (X)" : " (Z)");
  const char* data = aop == 0 ? kDreg[reg] : half;
  return W ? emit(s, addr, " = ", data) : emit(s, data, " = ", addr);
}

bool dis_dagMODim(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned br = field(iw0, 7, 1), op = field(iw0, 4, 1);
  const unsigned m = field(iw0, 2, 2), i = field(iw0, 0, 2);
  if (op == 0) return emit(s, kIreg[i], " += ", kMreg[m], br ? " (BREV)" : "");
  return br == 0 && emit(s, kIreg[i], " -= ", kMreg[m]);
}

bool dis_dagMODik(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned op = field(iw0, 2, 2), i = field(iw0, 0, 2);
  const char* amount = op < 2 ? "2" : "4";
  emit(s, kIreg[i], op & 1 ? " -= 0x" : " += 0x", amount);
  if (!s.parallel) {
    emit(s, ";\t\t/* (  ", amount, ") */");
    s.comment = true;
  }
  return true;
}

bool dis_dspLDST(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned W = field(iw0, 9, 1), aop = field(iw0, 7, 2), m = field(iw0, 5, 2);
  const unsigned i = field(iw0, 3, 2), reg = field(iw0, 0, 3);
  static constexpr const char* kMode[3] = {"++]", "--]", "]"};
  std::string addr;
  const char* data = kDreg[reg];
  if (aop == 3) {
    addr = std::string("[") + kIreg[i] + " ++ " + kMreg[m] + "]";
  } else {
    if (m == 3) return false;
    addr = std::string(m ? "W[" : "[") + kIreg[i] + kMode[aop];
    if (m) data = m == 1 ? kDregL[reg] : kDregH[reg];
  }
  return W ? emit(s, addr, " = ", data) : emit(s, data, " = ", addr);
}

constexpr const char* kSizePrefix[3] = {"[", "W[", "B["};

bool dis_LDST(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned sz = field(iw0, 10, 2), W = field(iw0, 9, 1), aop = field(iw0, 7, 2);
  const unsigned Z = field(iw0, 6, 1), ptr = field(iw0, 3, 3), reg = field(iw0, 0, 3);
  static constexpr const char* kMode[3] = {"++]", "--]", "]"};
  if (aop == 3 || sz == 3) return false;
  const std::string addr = std::string(kSizePrefix[sz]) + kPreg[ptr] + kMode[aop];
  if (sz == 0) {
    const char* data = Z ? kPreg[reg] : kDreg[reg];
    if (W) return emit(s, addr, " = ", data);
    // A pointer load may not also modify the same pointer.
    return !(Z && aop < 2 && reg == ptr) && emit(s, data, " = ", addr);
  }
  if (W) return !Z && emit(s, addr, " = ", kDreg[reg]);
  return emit(s, kDreg[reg], " = ", addr, Z ? " (X)" : " (Z)");
}

bool dis_LDSTiiFP(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned W = field(iw0, 9, 1), offset = field(iw0, 4, 5), reg = field(iw0, 0, 4);
  // The offset is a negative word count with its sign bit implied.
  const std::string addr = "[FP " + shex(int64_t(sext(offset | 0x20, 6)) * 4) + "]";
  const char* data = reg < 8 ? kDreg[reg] : kPreg[reg - 8];
  return W ? emit(s, addr, " = ", data) : emit(s, data, " = ", addr);
}

bool dis_LDSTii(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned W = field(iw0, 12, 1), op = field(iw0, 10, 2), offset = field(iw0, 6, 4);
  const unsigned ptr = field(iw0, 3, 3), reg = field(iw0, 0, 3);
  const bool half = op == 1 || op == 2;
  const std::string addr =
      std::string(half ? "W[" : "[") + kPreg[ptr] + " + " + uhex(offset * (half ? 2 : 4)) + "]";
  const char* data = op == 3 ? kPreg[reg] : kDreg[reg];
  if (W) return op != 2 && emit(s, addr, " = ", data);
  return emit(s, data, " = ", addr, op == 1 ? " (Z)" : op == 2 ? " (X)" : "");
}

bool dis_pseudoDEBUG(Slot& s, uint16_t iw0, uint16_t) {
  const unsigned fn = field(iw0, 6, 2), grp = field(iw0, 3, 3), reg = field(iw0, 0, 3);
  static constexpr const char* kFn3[8] = {"DBG A0", "DBG A1",  nullptr, "ABORT",
                                          "HLT",    "DBGHALT", nullptr, "DBG"};
  if (s.parallel) return false;
  switch (fn) {
    case 0: return emit(s, "DBG ", allreg(grp, reg));
    case 1: return emit(s, "PRNT ", allreg(grp, reg));
    case 2: return grp == 0 && emit(s, "OUTC ", kDreg[reg]);
    default:
      if (reg == 6) return emit(s, "DBGCMPLX (", kDreg[grp], ")");
      return kFn3[reg] && emit(s, kFn3[reg]);
  }
}

bool dis_pseudoOChar(Slot& s, uint16_t iw0, uint16_t) {
  return !s.parallel && emit(s, "OUTC ", uhex(field(iw0, 0, 8)));
}

// ---- 32-bit groups ----------------------------------------------------------------

bool dis_LoopSetup(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned rop = field(iw0, 5, 2), c = field(iw0, 4, 1), soffset = field(iw0, 0, 4);
  const unsigned reg = field(iw1, 12, 4), eoffset = field(iw1, 0, 10);
  if (s.parallel || reg > 7 || rop == 2) return false;
  // objdump sign-extends the start offset too.
  emit(s, "LSETUP(0x", target(s.pc, soffset, 4, 1), ", 0x", target(s.pc, eoffset, 10, 1), ") ",
       c ? "LC1" : "LC0");
  if (rop >= 1) emit(s, " = ", kPreg[reg], rop == 3 ? " >> 0x1" : "");
  return true;
}

bool dis_LDIMMhalf(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned Z = field(iw0, 7, 1), H = field(iw0, 6, 1), S = field(iw0, 5, 1);
  const unsigned grp = field(iw0, 3, 2), reg = field(iw0, 0, 3), hword = iw1;
  const unsigned r = grp << 3 | reg;
  if (s.parallel) return false;
  uint32_t& value = s.st.reg[r];
  if (!H && S && !Z) {
    value = uint32_t(sext(hword, 16));
    emit(s, kReg32[r], " = ", shex(sext(hword, 16)), " (X)");
  } else if (!H && !S && Z) {
    value = hword;
    emit(s, kReg32[r], " = ", uhex(hword), " (Z)");
  } else if (!H && !S && !Z) {
    value = (value & 0xFFFF0000u) | hword;
    emit(s, kReg32L[r], " = ", uhex(hword));
  } else if (H && !S && !Z) {
    value = (value & 0xFFFFu) | hword << 16;
    emit(s, kReg32H[r], " = ", uhex(hword));
  } else {
    return false;
  }
  // The comment shows the register's value as tracked over earlier loads.
  const std::string value_dec = "(" + dec(int32_t(value), 3) + ")";
  if (S || Z) {
    emit(s, ";\t\t/*\t\t", kReg32[r], "=0x", hexdigits(value), value_dec, " */");
  } else {
    const bool pointer_below_mmr = grp == 1 && value < BF537_SYSMMR_BASE;
    emit(s, ";\t\t/* (", dec(sext(hword, 16), 3), ")\t", kReg32[r], "=0x", hexdigits(value),
         pointer_below_mmr ? "" : value_dec, " */");
  }
  s.comment = true;
  return true;
}

bool dis_CALLa(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned S = field(iw0, 8, 1), msw = field(iw0, 0, 8);
  if (s.parallel) return false;
  return emit(s, S ? "CALL 0x" : "JUMP.L 0x", target(s.pc, msw << 16 | iw1, 24, 1));
}

bool dis_LDSTidxI(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned W = field(iw0, 9, 1), Z = field(iw0, 8, 1), sz = field(iw0, 6, 2);
  const unsigned ptr = field(iw0, 3, 3), reg = field(iw0, 0, 3);
  if (sz == 3) return false;
  const int64_t offset = int64_t(sext(iw1, 16)) * (sz == 0 ? 4 : sz == 1 ? 2 : 1);
  const std::string addr = std::string(kSizePrefix[sz]) + kPreg[ptr] + " + " + shex(offset) + "]";
  if (sz == 0) {
    const char* data = Z ? kPreg[reg] : kDreg[reg];
    return W ? emit(s, addr, " = ", data) : emit(s, data, " = ", addr);
  }
  if (W) return !Z && emit(s, addr, " = ", kDreg[reg]);
  return emit(s, kDreg[reg], " = ", addr, Z ? " (X)" : " (Z)");
}

bool dis_linkage(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned R = field(iw0, 0, 1), framesize = iw1;
  if (s.parallel) return false;
  if (R) return emit(s, "UNLINK");
  s.comment = true;
  return emit(s, "LINK ", uhex(framesize * 4), ";\t\t/* (", dec(framesize * 4), ") */");
}

// Multiplier option names by mmod; nullptr where objdump has none.
constexpr const char* kMacMode[16] = {nullptr, "S2RND", "T",     "W32",  "FU",    nullptr,
                                      "TFU",   nullptr, "IS",    "ISS2", nullptr, "IH",
                                      "IU",    nullptr, nullptr, nullptr};
constexpr unsigned kModeW32 = 3;

// " (M)", " (IS)", " (M, IS)" or nothing.
void emit_mac_options(Slot& s, unsigned mmod, bool mm) {
  if (mmod == 0) {
    if (mm) emit(s, " (M)");
    return;
  }
  emit(s, mm ? " (M, " : " (", kMacMode[mmod] ? kMacMode[mmod] : "?", ")");
}

void emit_product(Slot& s, unsigned h0, unsigned h1, unsigned src0, unsigned src1) {
  emit(s, h0 ? kDregH[src0] : kDregL[src0], " * ", h1 ? kDregH[src1] : kDregL[src1]);
}

struct MacFields {
  unsigned mmod, MM, P, w1, op1, h01, h11, w0, op0, h00, h10, dst, src0, src1;
  explicit MacFields(uint16_t iw0, uint16_t iw1)
      : mmod(field(iw0, 5, 4)),
        MM(field(iw0, 4, 1)),
        P(field(iw0, 3, 1)),
        w1(field(iw0, 2, 1)),
        op1(field(iw0, 0, 2)),
        h01(field(iw1, 15, 1)),
        h11(field(iw1, 14, 1)),
        w0(field(iw1, 13, 1)),
        op0(field(iw1, 11, 2)),
        h00(field(iw1, 10, 1)),
        h10(field(iw1, 9, 1)),
        dst(field(iw1, 6, 3)),
        src0(field(iw1, 3, 3)),
        src1(field(iw1, 0, 3)) {}
  // Destination of MAC1 / MAC0: a half register, or with P a register of a pair.
  const char* dst1() const { return P ? kDreg[(dst + 1) & 7] : kDregH[dst]; }
  const char* dst0() const { return P ? kDreg[dst] : kDregL[dst]; }
};

bool dis_dsp32mac(Slot& s, uint16_t iw0, uint16_t iw1) {
  const MacFields f(iw0, iw1);
  static constexpr const char* kAccOp[3] = {" = ", " += ", " -= "};
  const bool mac1 = f.w1 || f.op1 != 3, mac0 = f.w0 || f.op0 != 3;
  if (!mac1 && !mac0) return false;
  if (f.op1 == 3 && f.MM) return false;
  if ((f.w1 || f.w0) && f.mmod == kModeW32) return false;
  if (!((f.P ? 0x131bu : 0x1b5fu) >> f.mmod & 1)) return false;  // options allowed per form
  bool mm = f.MM;
  if (mac1) {
    if (f.w1) emit(s, f.dst1());
    if (f.op1 == 3) {
      emit(s, " = A1");
    } else {
      emit(s, f.w1 ? " = (A1" : "A1", kAccOp[f.op1]);
      emit_product(s, f.h01, f.h11, f.src0, f.src1);
      if (f.w1) emit(s, ")");
    }
    if (mac0) emit(s, mm ? " (M), " : ", ");
  }
  if (mac0) {
    mm = false;  // MM only concerns MAC1, and was shown with it
    if (f.w0) emit(s, f.dst0());
    if (f.op0 == 3) {
      emit(s, " = A0");
    } else {
      emit(s, f.w0 ? " = (A0" : "A0", kAccOp[f.op0]);
      emit_product(s, f.h00, f.h10, f.src0, f.src1);
      if (f.w0) emit(s, ")");
    }
  }
  emit_mac_options(s, f.mmod, mm);
  return true;
}

bool dis_dsp32mult(Slot& s, uint16_t iw0, uint16_t iw1) {
  const MacFields f(iw0, iw1);
  if (!f.w1 && !f.w0) return false;
  if (!((f.P ? 0x313u : 0x1b57u) >> f.mmod & 1)) return false;
  bool mm = f.MM;
  if (f.w1) {
    emit(s, f.dst1(), " = ");
    emit_product(s, f.h01, f.h11, f.src0, f.src1);
    if (f.w0) {
      emit(s, mm ? " (M), " : ", ");
      mm = false;
    }
  }
  if (f.w0) {
    emit(s, f.dst0(), " = ");
    emit_product(s, f.h00, f.h10, f.src0, f.src1);
  }
  emit_mac_options(s, f.mmod, mm);
  return true;
}

// Option suffixes of dsp32alu.
const char* amod0(unsigned sbit, unsigned x) {
  static constexpr const char* k[4] = {"", " (S)", " (CO)", " (SCO)"};
  return k[sbit | x << 1];
}
const char* amod1(unsigned sbit, unsigned x) { return x ? "" : sbit ? " (S)" : " (NS)"; }
std::string amod0amod2(unsigned sbit, unsigned x, unsigned aop) {
  static constexpr const char* kSat[4] = {"", "S, ", "CO, ", "SCO, "};
  if (aop == 0) return amod0(sbit, x);
  if (aop == 1) return "";
  return std::string(" (") + kSat[sbit | x << 1] + (aop == 2 ? "ASR)" : "ASL)");
}
const char* aligndir(unsigned sbit) { return sbit ? " (R)" : ""; }

bool dis_dsp32alu(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned HL = field(iw0, 5, 1), aopcde = field(iw0, 0, 5);
  const unsigned aop = field(iw1, 14, 2), sbit = field(iw1, 13, 1), x = field(iw1, 12, 1);
  const unsigned dst0 = field(iw1, 9, 3), dst1 = field(iw1, 6, 3);
  const unsigned src0 = field(iw1, 3, 3), src1 = field(iw1, 0, 3);
  const char *D0 = kDreg[dst0], *D1 = kDreg[dst1], *S0 = kDreg[src0], *S1 = kDreg[src1];
  const char* D0half = HL ? kDregH[dst0] : kDregL[dst0];
  const char* accHL = HL ? "A1" : "A0";
  const char* accAop = aop & 1 ? "A1" : "A0";
  // Byte operations name register pairs as "R1:0".
  const auto pair = [](unsigned r) { return std::string(kDreg[(r + 1) & 7]) + ":" + dec(r); };
  const std::string pairs = pair(src0) + ", " + pair(src1);
  const char* R_ = sbit ? ", R)" : ")";

  switch (aopcde) {
    case 0: {
      static constexpr const char* kOp[4] = {" +|+ ", " +|- ", " -|+ ", " -|- "};
      return emit(s, D0, " = ", S0, kOp[aop], S1, amod0(sbit, x));
    }
    case 1:
      return emit(s, D1, " = ", S0, HL ? " +|- " : " +|+ ", S1, ", ", D0, " = ", S0,
                  HL ? " -|+ " : " -|- ", S1, amod0amod2(sbit, x, aop));
    case 2:
    case 3:
      return emit(s, D0half, " = ", aop & 2 ? kDregH[src0] : kDregL[src0],
                  aopcde == 2 ? " + " : " - ", aop & 1 ? kDregH[src1] : kDregL[src1],
                  amod1(sbit, x));
    case 4:
      if (aop == 3) return false;
      if (aop == 2) emit(s, D1, " = ", S0, " + ", S1, ", ");
      return emit(s, D0, " = ", S0, aop == 0 ? " + " : " - ", S1, amod1(sbit, x));
    case 5:  // RND12 adds/subtracts are aop 0/1 with x = 0, RND20 aop 2/3 with x = 1
      return (aop >> 1) == x &&
             emit(s, D0half, " = ", S0, aop & 1 ? " - " : " + ", S1, x ? " (RND20)" : " (RND12)");
    case 6:
    case 7: {
      const char* vec = aopcde == 6 ? " (V)" : "";
      switch (aop) {
        case 0: return emit(s, D0, " = MAX (", S0, ", ", S1, ")", vec);
        case 1: return emit(s, D0, " = MIN (", S0, ", ", S1, ")", vec);
        case 2: return emit(s, D0, " = ABS ", S0, vec);
        default: return aopcde == 7 && !HL && emit(s, D0, " = -", S0, sbit ? " (S)" : " (NS)");
      }
    }
    case 8: {
      static constexpr const char* kText[4][2] = {{"A0 = 0", "A0 = A0 (S)"},
                                                  {"A1 = 0", "A1 = A1 (S)"},
                                                  {"A1 = A0 = 0", "A1 = A1 (S), A0 = A0 (S)"},
                                                  {"A0 = A1", "A1 = A0"}};
      return emit(s, kText[aop][sbit]);
    }
    case 9:
      if (sbit) return (aop == 0 || aop == 2) && emit(s, aop ? "A1 = " : "A0 = ", S0);
      if (aop & 1) return emit(s, aop == 1 ? "A0.X = " : "A1.X = ", kDregL[src0]);
      return emit(s, aop ? "A1" : "A0", HL ? ".H = " : ".L = ", HL ? kDregH[src0] : kDregL[src0]);
    case 10: return aop < 2 && emit(s, kDregL[dst0], aop ? " = A1.X" : " = A0.X");
    case 11:
      switch (aop) {
        case 0: return emit(s, D0, " = (A0 += A1)");
        case 1: return emit(s, D0half, " = (A0 += A1)");
        case 2: return emit(s, "A0 += A1", sbit ? " (W32)" : "");
        default: return emit(s, "A0 -= A1", sbit ? " (W32)" : "");
      }
    case 12:
      switch (aop) {
        case 0:
          return emit(s, kDregH[dst0], " = ", kDregL[dst0], " = SIGN (", kDregH[src0], ") * ",
                      kDregH[src1], " + SIGN (", kDregL[src0], ") * ", kDregL[src1]);
        case 1: return emit(s, D1, " = A1.L + A1.H, ", D0, " = A0.L + A0.H");
        case 2: return false;
        default: return emit(s, D0half, " = ", S0, " (RND)");
      }
    case 13: {
      static constexpr const char* kMode[4] = {"GT", "GE", "LT", "LE"};
      return emit(s, "(", D1, ", ", D0, ") = SEARCH ", S0, " (", kMode[aop], ")");
    }
    case 14:
    case 16: {
      const char* op = aopcde == 14 ? " = -" : " = ABS ";
      if (aop == 3) {
        return !HL && emit(s, aopcde == 14 ? "A1 = -A1, A0 = -A0" : "A1 = ABS A1, A0 = ABS A0");
      }
      return aop < 2 && emit(s, accHL, op, accAop);
    }
    case 15: return aop == 3 && !HL && emit(s, D0, " = -", S0, " (V)");
    case 17:
      if (aop == 0) return emit(s, D1, " = A1 + A0, ", D0, " = A1 - A0", amod1(sbit, x));
      return aop == 1 && emit(s, D1, " = A0 + A1, ", D0, " = A0 - A1", amod1(sbit, x));
    case 18:
      if (aop == 3) return emit(s, "DISALGNEXCPT");
      return aop == 0 && emit(s, "SAA (", pairs, ")", aligndir(sbit));
    case 20:
      if (aop == 0) return emit(s, D0, " = BYTEOP1P (", pairs, ")", aligndir(sbit));
      return aop == 1 && emit(s, D0, " = BYTEOP1P (", pairs, ") (T", R_);
    case 21:
      return aop < 2 && emit(s, "(", D1, ", ", D0, ") = BYTEOP16", aop ? "M (" : "P (", pairs, ")",
                             aligndir(sbit));
    case 22: {
      static constexpr const char* kMode[4] = {"RNDL", "RNDH", "TL", "TH"};
      return aop < 2 && emit(s, D0, " = BYTEOP2P (", pairs, ") (", kMode[aop << 1 | HL], R_);
    }
    case 23: return aop == 0 && emit(s, D0, " = BYTEOP3P (", pairs, ") (", HL ? "HI" : "LO", R_);
    case 24:
      if (aop == 0) return emit(s, D0, " = BYTEPACK (", S0, ", ", S1, ")");
      return aop == 1 && emit(s, "(", D1, ", ", D0, ") = BYTEUNPACK ", pair(src0), aligndir(sbit));
    default: return false;
  }
}

bool dis_dsp32shift(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned sopcde = field(iw0, 0, 5);
  const unsigned sop = field(iw1, 14, 2), HLs = field(iw1, 12, 2), dst0 = field(iw1, 9, 3);
  const unsigned src0 = field(iw1, 3, 3), src1 = field(iw1, 0, 3);
  const char *D = kDreg[dst0], *DL = kDregL[dst0], *S0 = kDreg[src0], *S1 = kDreg[src1];
  const char* by = kDregL[src0];  // shift magnitudes come from a low half
  static constexpr const char* kShift[4] = {" = ASHIFT ", " = ASHIFT ", " = LSHIFT ", " = ROT "};
  switch (sopcde) {
    case 0:
      return sop < 3 &&
             emit(s, HLs & 2 ? kDregH[dst0] : DL, kShift[sop],
                  HLs & 1 ? kDregH[src1] : kDregL[src1], " BY ", by, sop == 1 ? " (S)" : "");
    case 1: {
      static constexpr const char* kOpt[3] = {" (V)", " (V, S)", " (V)"};
      return sop < 3 && emit(s, D, kShift[sop], S1, " BY ", by, kOpt[sop]);
    }
    case 2: return emit(s, D, kShift[sop], S1, " BY ", by, sop == 1 ? " (S)" : "");
    case 3: {
      if (sop == 3) return emit(s, D, " = ROT ", S1, " BY ", by);
      static constexpr const char* kOp[3] = {" = ASHIFT ", " = LSHIFT ", " = ROT "};
      const char* acc = HLs & 1 ? "A1" : "A0";
      return emit(s, acc, kOp[sop], acc, " BY ", by);
    }
    case 4:
      return emit(s, D, " = PACK (", sop & 2 ? kDregH[src1] : kDregL[src1], ", ",
                  sop & 1 ? kDregH[src0] : kDregL[src0], ")");
    case 5: {
      const char* src[3] = {S1, kDregL[src1], kDregH[src1]};
      return sop < 3 && emit(s, DL, " = SIGNBITS ", src[sop]);
    }
    case 6:
      if (sop == 3) return emit(s, DL, " = ONES ", S1);
      return sop < 2 && emit(s, DL, sop ? " = SIGNBITS A1" : " = SIGNBITS A0");
    case 7: {
      const char* src[4] = {S1, S1, kDregL[src1], kDregH[src1]};
      return emit(s, DL, " = EXPADJ (", src[sop], ", ", by, ")", sop == 1 ? " (V)" : "");
    }
    case 8: return sop < 2 && emit(s, "BITMUX (", S0, ", ", S1, ", A0) (", sop ? "ASL)" : "ASR)");
    case 9:
      if (sop < 2) return emit(s, DL, " = VIT_MAX (", S1, ") (", sop ? "ASR)" : "ASL)");
      return emit(s, D, " = VIT_MAX (", S1, ", ", S0, ") (", sop == 3 ? "ASR)" : "ASL)");
    case 10:
      if (sop < 2) return emit(s, D, " = EXTRACT (", S1, ", ", by, ") (", sop ? "X)" : "Z)");
      return emit(s, D, " = DEPOSIT (", S1, ", ", S0, ")", sop == 3 ? " (X)" : "");
    case 11:
      return sop < 2 &&
             emit(s, DL, sop ? " = CC = BXOR (A0, " : " = CC = BXORSHIFT (A0, ", S0, ")");
    case 12:
      if (sop == 0) return emit(s, "A0 = BXORSHIFT (A0, A1, CC)");
      return sop == 1 && emit(s, DL, " = CC = BXOR (A0, A1, CC)");
    case 13: {
      static constexpr const char* kAlign[3] = {" = ALIGN8 (", " = ALIGN16 (", " = ALIGN24 ("};
      return sop < 3 && emit(s, D, kAlign[sop], S1, ", ", S0, ")");
    }
    default: return false;
  }
}

bool dis_dsp32shiftimm(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned sopcde = field(iw0, 0, 5);
  const unsigned sop = field(iw1, 14, 2), HLs = field(iw1, 12, 2), dst0 = field(iw1, 9, 3);
  const unsigned immag = field(iw1, 3, 6), src1 = field(iw1, 0, 3);
  const bool right = immag & 0x20;  // a negative magnitude shifts right
  const std::string left_by = uhex(immag), right_by = uhex(-immag & 0x3F);
  const char *D = kDreg[dst0], *S = kDreg[src1];
  switch (sopcde) {
    case 0: {  // half registers
      if (sop == 3) return false;
      emit(s, HLs & 2 ? kDregH[dst0] : kDregL[dst0], " = ", HLs & 1 ? kDregH[src1] : kDregL[src1]);
      if (sop == 0) return emit(s, " >>> ", right_by);
      if (sop == 1) return emit(s, right ? " >>> " : " << ", right ? right_by : left_by, " (S)");
      return emit(s, right ? " >> " : " << ", right ? right_by : left_by);
    }
    case 1: {  // vector
      switch (sop) {
        case 0: return emit(s, D, " = ", S, " >>> ", right_by, " (V)");
        case 1:
          if (right) return emit(s, D, " = ", S, " >>> ", shex(sext(-immag & 0x1F, 5)), " (V, S)");
          return emit(s, D, " = ", S, " << ", left_by, " (V, S)");
        case 2:
          if (right) return emit(s, D, " = ", S, " >> ", right_by, " (V)");
          return emit(s, D, " = ", S, " << ", shex(sext(immag, 5)), " (V)");
        default: return false;
      }
    }
    case 2:  // 32-bit registers
      switch (sop) {
        case 0: return emit(s, D, " = ", S, " >>> ", right_by);
        case 1: return emit(s, D, " = ", S, " << ", left_by, " (S)");
        case 2: return emit(s, D, " = ", S, right ? " >> " : " << ", right ? right_by : left_by);
        default: return emit(s, D, " = ROT ", S, " BY ", shex(sext(immag, 6)));
      }
    case 3: {  // accumulators
      if (HLs > 1 || sop == 3) return false;
      const char* acc = HLs ? "A1" : "A0";
      if (sop == 2) return emit(s, acc, " = ROT ", acc, " BY ", shex(sext(immag, 6)));
      if (sop == 1) return emit(s, acc, " = ", acc, " >> ", right_by);
      return emit(s, acc, " = ", acc, right ? " >>> " : " << ", right ? right_by : left_by);
    }
    default: return false;
  }
}

bool dis_pseudodbg_assert(Slot& s, uint16_t iw0, uint16_t iw1) {
  const unsigned dbgop = field(iw0, 6, 2), grp = field(iw0, 3, 3), regtest = field(iw0, 0, 3);
  static constexpr const char* kOp[4] = {"DBGA (", "DBGA (", "DBGAL (", "DBGAH ("};
  if (s.parallel) return false;
  const unsigned r = (grp << 3 | regtest) & 31;
  const char* reg = dbgop == 0 ? kReg32L[r] : dbgop == 1 ? kReg32H[r] : allreg(grp, regtest);
  return emit(s, kOp[dbgop], reg, ", ", uhex(iw1), ")");
}

// ---- dispatch ---------------------------------------------------------------------

using GroupFn = bool (*)(Slot&, uint16_t iw0, uint16_t iw1);

bool dis_Illegal(Slot&, uint16_t, uint16_t) { return false; }

constexpr GroupFn kGroupFns[unsigned(Group::Count)] = {dis_Illegal,
#define ORGSIM_ISA_DIS(name) dis_##name,
                                                       ORGSIM_ISA_GROUPS(ORGSIM_ISA_DIS)
#undef ORGSIM_ISA_DIS
};

bool is_32bit_group(Group g) {
  static const auto table = [] {
    std::array<bool, unsigned(Group::Count)> wide{};
    unsigned n = 0;
    const Encoding* e = encoding_table(&n);
    for (unsigned k = 0; k < n; ++k) wide[unsigned(e[k].group)] = e[k].is32;
    return wide;
  }();
  return table[unsigned(g)];
}

struct Words {
  const uint16_t* w;
  unsigned count;
};

constexpr int kMissingWord = -1;

// Decodes the instruction at word `at` into s.text. Returns its length in
// bytes (2 or 4), 0 when illegal (s.text is then "ILLEGAL"), kMissingWord
// when a needed word is beyond the buffer.
int decode_slot(const Words& words, unsigned at, Slot& s) {
  if (at >= words.count) return kMissingWord;
  const uint16_t iw0 = words.w[at];
  const bool wide = is_32bit(iw0);
  if (wide && at + 1 >= words.count) return kMissingWord;
  const uint16_t iw1 = wide ? words.w[at + 1] : 0;

  if ((iw0 & 0xF7FF) == 0xC003 && iw1 == 0x1800) {  // MNOP, only valid in slot 0
    s.text = s.parallel ? "ILLEGAL" : "MNOP";
    return s.parallel ? 0 : 4;
  }
  Group g = classify(iw0, iw1);
  // objdump ignores iw0 bits 5-6 of the shift groups, which the core's decoder
  // treats as illegal.
  if (g == Group::Illegal && (iw0 & 0xF780) == 0xC600 && (iw1 & 0x01C0) == 0) g = Group::dsp32shift;
  if (g == Group::Illegal && (iw0 & 0xF780) == 0xC680) g = Group::dsp32shiftimm;

  if (!kGroupFns[unsigned(g)](s, iw0, iw1)) {
    s.text = "ILLEGAL";
    s.comment = false;
    return 0;
  }
  return is_32bit_group(g) ? 4 : 2;
}

}  // namespace

std::string disassemble(const uint16_t* words, unsigned count, uint32_t pc, DisasmState& state,
                        unsigned* length_out) {
  const Words w{words, count};
  unsigned length = 2;
  std::string text;
  bool comment = false;

  Slot s0{state, pc, false};
  int n = decode_slot(w, 0, s0);
  if (n == kMissingWord) {
    text = "ILLEGAL";
  } else {
    text = std::move(s0.text);
    comment = s0.comment;
    const uint16_t iw0 = words[0];
    if (n == 4 && is_32bit(iw0) && (iw0 & 0x0800) && (iw0 & 0xE800) != 0xE800) {
      // A multi-issue bundle: slots 1 and 2 must both be legal 16-bit instructions.
      Slot s1{state, pc + 4, true}, s2{state, pc + 6, true};
      const int n1 = decode_slot(w, 2, s1);
      const int n2 = n1 == kMissingWord ? kMissingWord : decode_slot(w, 3, s2);
      if (n1 == kMissingWord || n2 == kMissingWord) {
        text = "ILLEGAL";
        n = 0;
      } else {
        text += " || " + s1.text + " || " + s2.text;
        if (n1 == 2 && n2 == 2) {
          n = 8;
        } else {
          text += ";\t\t/* ILLEGAL PARALLEL INSTRUCTION */";
          comment = true;
          n = 0;
        }
      }
    }
    if (n > 0) length = unsigned(n);
  }
  if (!comment) text += ";";
  if (length_out) *length_out = length;
  return text;
}

std::string disassemble(const uint16_t* words, unsigned count, uint32_t pc, unsigned* length_out) {
  DisasmState state;
  return disassemble(words, count, pc, state, length_out);
}

std::string disassemble_bundle(const Bundle& bundle, uint32_t pc) {
  uint16_t words[4] = {bundle.slot[0].iw0, bundle.slot[0].iw1, 0, 0};
  unsigned count = bundle.slot[0].len / 2;
  if (bundle.parallel) {
    words[2] = bundle.slot[1].iw0;
    words[3] = bundle.slot[2].iw0;
    count = 4;
  }
  return disassemble(words, count, pc);
}

}  // namespace orgsim::isa
