// Architectural state of one Blackfin (BF53x) core.
#pragma once

#include <cstdint>

namespace orgsim::isa {

// Register encoding used by instruction fields: (group << 3) | reg.
enum Reg : uint8_t {
  REG_R0 = 0, REG_R1, REG_R2, REG_R3, REG_R4, REG_R5, REG_R6, REG_R7,
  REG_P0 = 8, REG_P1, REG_P2, REG_P3, REG_P4, REG_P5, REG_SP, REG_FP,
  REG_I0 = 16, REG_I1, REG_I2, REG_I3, REG_M0, REG_M1, REG_M2, REG_M3,
  REG_B0 = 24, REG_B1, REG_B2, REG_B3, REG_L0, REG_L1, REG_L2, REG_L3,
  REG_A0X = 32, REG_A0W, REG_A1X, REG_A1W, REG_G4_4, REG_G4_5, REG_ASTAT, REG_RETS,
  REG_G5_0 = 40,
  REG_LC0 = 48, REG_LT0, REG_LB0, REG_LC1, REG_LT1, REG_LB1, REG_CYCLES, REG_CYCLES2,
  REG_USP = 56, REG_SEQSTAT, REG_SYSCFG, REG_RETI, REG_RETX, REG_RETN, REG_RETE, REG_EMUDAT,
};

// ASTAT bit positions (Blackfin Processor Programming Reference, ASTAT register).
enum AstatBit : uint8_t {
  ASTAT_AZ = 0, ASTAT_AN = 1, ASTAT_AC0_COPY = 2, ASTAT_V_COPY = 3, ASTAT_CC = 5,
  ASTAT_AQ = 6, ASTAT_RND_MOD = 8, ASTAT_AC0 = 12, ASTAT_AC1 = 13, ASTAT_AV0 = 16,
  ASTAT_AV0S = 17, ASTAT_AV1 = 18, ASTAT_AV1S = 19, ASTAT_V = 24, ASTAT_VS = 25,
};
constexpr uint32_t kAstatMask = 0x030F316F;

// SYSCFG bits.
constexpr uint32_t SYSCFG_SSSTEP = 1u << 0;
constexpr uint32_t SYSCFG_CCEN = 1u << 1;
constexpr uint32_t SYSCFG_SNEN = 1u << 2;

// Exception causes (SEQSTAT.EXCAUSE).
enum Excause : uint8_t {
  EXC_SYS_EXCPT0 = 0x00,  // 0x00-0x0F: EXCPT n
  EXC_SINGLE_STEP = 0x10,
  EXC_TRACE_FULL = 0x11,
  EXC_UNDEF_INSN = 0x21,
  EXC_ILLEGAL_COMBINATION = 0x22,
  EXC_DATA_PROTECTION = 0x23,
  EXC_DATA_MISALIGNED = 0x24,
  EXC_UNRECOVERABLE = 0x25,
  EXC_DATA_CPLB_MISS = 0x26,
  EXC_DATA_CPLB_MULTI = 0x27,
  EXC_EMU_WATCHPOINT = 0x28,
  EXC_INSN_MISALIGNED = 0x2A,
  EXC_INSN_PROTECTION = 0x2B,
  EXC_INSN_CPLB_MISS = 0x2C,
  EXC_INSN_CPLB_MULTI = 0x2D,
  EXC_ILLEGAL_SUPERVISOR = 0x2E,
};

// Event vector numbers (IVG levels).
enum Ivg : uint8_t {
  IVG_EMU = 0, IVG_RST = 1, IVG_NMI = 2, IVG_EVX = 3, IVG_IRPTEN = 4, IVG_IVHW = 5,
  IVG_IVTMR = 6, IVG7 = 7, IVG8, IVG9, IVG10, IVG11, IVG12, IVG13, IVG14, IVG15 = 15,
};

struct Astat {
  // Each flag in its own byte: the hot path writes flags individually.
  uint8_t az = 0, an = 0, ac0_copy = 0, v_copy = 0, cc = 0, aq = 0, rnd_mod = 0;
  uint8_t ac0 = 0, ac1 = 0, av0 = 0, av0s = 0, av1 = 0, av1s = 0, v = 0, vs = 0;
  uint8_t other = 0;  // unnamed bits 4, 7, 9-11... kept as written? (always zero on BF53x)

  uint32_t pack() const {
    return uint32_t(az) << ASTAT_AZ | uint32_t(an) << ASTAT_AN |
           uint32_t(ac0_copy) << ASTAT_AC0_COPY | uint32_t(v_copy) << ASTAT_V_COPY |
           uint32_t(cc) << ASTAT_CC | uint32_t(aq) << ASTAT_AQ |
           uint32_t(rnd_mod) << ASTAT_RND_MOD | uint32_t(ac0) << ASTAT_AC0 |
           uint32_t(ac1) << ASTAT_AC1 | uint32_t(av0) << ASTAT_AV0 |
           uint32_t(av0s) << ASTAT_AV0S | uint32_t(av1) << ASTAT_AV1 |
           uint32_t(av1s) << ASTAT_AV1S | uint32_t(v) << ASTAT_V | uint32_t(vs) << ASTAT_VS;
  }
  void unpack(uint32_t w) {
    auto bit = [w](int b) { return uint8_t((w >> b) & 1); };
    az = bit(ASTAT_AZ); an = bit(ASTAT_AN); ac0_copy = bit(ASTAT_AC0_COPY);
    v_copy = bit(ASTAT_V_COPY); cc = bit(ASTAT_CC); aq = bit(ASTAT_AQ);
    rnd_mod = bit(ASTAT_RND_MOD); ac0 = bit(ASTAT_AC0); ac1 = bit(ASTAT_AC1);
    av0 = bit(ASTAT_AV0); av0s = bit(ASTAT_AV0S); av1 = bit(ASTAT_AV1);
    av1s = bit(ASTAT_AV1S); v = bit(ASTAT_V); vs = bit(ASTAT_VS);
  }
};

// The full programmer-visible state. Registers that instructions address by
// group/number live in arrays indexed the way the encodings index them.
struct CpuState {
  uint32_t dpreg[16] = {};  // R0-R7, P0-P5, SP, FP
  uint32_t i[4] = {}, m[4] = {}, b[4] = {}, l[4] = {};
  // 40-bit accumulators: w = low 32 bits, x = bits 39..32 (stored sign-extended
  // in a uint32 as the hardware reads A.X back as a sign-extended 8-bit value).
  uint32_t aw[2] = {}, ax[2] = {};
  Astat astat;
  uint32_t rets = 0, reti = 0, retx = 0, retn = 0, rete = 0;
  uint32_t lc[2] = {}, lt[2] = {}, lb[2] = {};
  uint32_t seqstat = 0, syscfg = 0x30, usp = 0, emudat = 0;
  uint64_t cycles = 0;  // CYCLES (low) and CYCLES2 (high)
  uint32_t cycles2_shadow = 0;  // CYCLES2 latched when CYCLES is read
  uint32_t pc = 0;
  bool supervisor = true;
  bool idle = false;

  uint32_t& r(unsigned n) { return dpreg[n]; }
  uint32_t& p(unsigned n) { return dpreg[8 + n]; }
  uint32_t& sp() { return dpreg[14]; }
  uint32_t& fp() { return dpreg[15]; }

  // Accumulator as a sign-extended 40-bit value.
  int64_t acc(unsigned n) const {
    return int64_t((uint64_t(ax[n] & 0xFF) << 32 | aw[n]) << 24) >> 24;
  }
  void set_acc(unsigned n, int64_t v) {
    aw[n] = uint32_t(v);
    ax[n] = uint32_t(int32_t(int8_t(uint8_t(v >> 32))));
  }
};

}  // namespace orgsim::isa
