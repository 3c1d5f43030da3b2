// 16-bit ALU groups: CCmv, CCflag, CC2dreg, CC2stat, ALU2op, PTR2op, LOGI2op,
// COMP3op, COMPI2opD/P and LDIMMhalf. Expected values are worked out by hand
// from the Programming Reference and checked against the GNU simulator.
#include <gtest/gtest.h>

#include <string>

#include "snippet.h"

using namespace orgsim;
using namespace orgsim::test;

namespace {

using Alu16 = Snippet;

// --- CCmv --------------------------------------------------------------------

TEST_F(Alu16, CCmvMovesOnlyWhenTheConditionHolds) {
  run(li("R1", 0x11111111) + li("P2", 0x22222222) + li("R3", 0x33333333) +
      "CC = R1 == R1;\n"   // CC = 1
      "IF CC R0 = P2;\n"   // taken
      "IF !CC P0 = R3;\n"  // not taken
      "IF CC P1 = R1;\n");
  EXPECT_EQ(r(0), 0x22222222u);
  EXPECT_EQ(p(0), 0u);
  EXPECT_EQ(p(1), 0x11111111u);
  run(li("R1", 5) + li("R3", 7) + "CC = R1 == R3;\n IF !CC R2 = R3;\n IF CC R4 = R3;\n");
  EXPECT_EQ(r(2), 7u);
  EXPECT_EQ(r(4), 0u);
}

// --- CCflag -------------------------------------------------------------------

TEST_F(Alu16, CCflagSignedCompareSetsAzAnAc0) {
  // 5 < -3 is false signed; the subtraction 5 - (-3) = 8 has no carry out.
  run(li("R0", 5) + li("R1", 0xFFFFFFFD) + "CC = R0 < R1;\n");
  EXPECT_EQ(astat(), 0u);
  // 0x80000000 < 1: the subtraction overflows, AN is the true sign (1).
  run(li("R0", 0x80000000) + li("R1", 1) + "CC = R0 < R1;\n");
  EXPECT_EQ(astat(), kCC | kAN | kAC0);
  run(li("R0", 7) + li("R1", 7) + "CC = R0 <= R1;\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
  run(li("R0", 7) + li("R1", 7) + "CC = R0 == R1;\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
}

TEST_F(Alu16, CCflagUnsignedCompareUsesCarry) {
  // 5 < 0xFFFFFFFD unsigned: true; AN is "rhs > lhs" for the unsigned forms.
  run(li("R0", 5) + li("R1", 0xFFFFFFFD) + "CC = R0 < R1 (IU);\n");
  EXPECT_EQ(astat(), kCC | kAN);
  run(li("R0", 0xFFFFFFFD) + li("R1", 5) + "CC = R0 <= R1 (IU);\n");
  EXPECT_EQ(astat(), kAC0);
  run(li("R0", 4) + "CC = R0 <= 4 (IU);\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
}

TEST_F(Alu16, CCflagImmediates) {
  run(li("R0", 0xFFFFFFFC) + "CC = R0 == -4;\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
  run(li("R0", 0xFFFFFFFC) + "CC = R0 < 3;\n");
  EXPECT_EQ(astat(), kCC | kAN | kAC0);  // AC0 is the unsigned view: 3 <= 0xFFFFFFFC
  run(li("R0", 6) + "CC = R0 < 7 (IU);\n");
  EXPECT_EQ(astat(), kCC | kAN);
}

TEST_F(Alu16, PointerComparesOnlySetCC) {
  run(li("R0", 1) + li("R1", 2) + "CC = R0 < R1;\n" +  // AN=1, CC=1
      li("P0", 9) + li("P1", 9) + "CC = P0 < P1;\n");
  EXPECT_EQ(astat(), kAN);
  run(li("P0", 1) + "CC = P0 <= 1 (IU);\n");
  EXPECT_EQ(astat(), kCC);
}

TEST_F(Alu16, AccumulatorCompares) {
  run("CC = A0 == A1;\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
  run("CC = A0 < A1;\n");
  EXPECT_EQ(astat(), kAZ | kAC0);
  run("CC = A0 <= A1;\n");
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
  EXPECT_EQ(fault(".dw 0x0a81;\n"), isa::EXC_UNDEF_INSN);  // x != 0
  EXPECT_EQ(fault(".dw 0x0e80;\n"), isa::EXC_UNDEF_INSN);  // immediate form
}

// --- CC2dreg / CC2stat -------------------------------------------------------------

TEST_F(Alu16, CC2dreg) {
  run(li("R0", 0x100) + "CC = R0;\n R1 = CC;\n CC = !CC;\n R2 = CC;\n");
  EXPECT_EQ(r(1), 1u);
  EXPECT_EQ(r(2), 0u);
  EXPECT_EQ(astat(), 0u);
  EXPECT_EQ(fault(".dw 0x0210;\n"), isa::EXC_UNDEF_INSN);
  EXPECT_EQ(fault(".dw 0x0219;\n"), isa::EXC_UNDEF_INSN);
}

TEST_F(Alu16, CC2statMovesBitsBothWays) {
  // AZ=1, AC0=1 from the compare; CC=1.
  run(li("R0", 3) +
      "CC = R0 == 3;\n CC = AN;\n AV0 = CC;\n CC |= AZ;\n AQ = CC;\n"
      "CC ^= AC0;\n AN |= CC;\n");
  // CC: AN(0) -> 0; AV0 = 0; CC |= AZ -> 1; AQ = 1; CC ^= AC0 -> 0; AN |= 0.
  EXPECT_EQ(astat(), kAZ | kAC0 | kAQ);
  run(li("R0", 3) + "CC = R0 == 3;\n AC0 &= CC;\n V = CC;\n CC &= AV1;\n");
  // A whole-ASTAT write: V changes, its copy in bit 3 does not.
  EXPECT_EQ(astat(), kAZ | kAC0 | 1u << isa::ASTAT_V);
  EXPECT_EQ(fault(".dw 0x0305;\n"), isa::EXC_UNDEF_INSN);  // CC = CC
}

// --- ALU2op ----------------------------------------------------------------------

TEST_F(Alu16, RegisterShifts) {
  run(li("R0", 0x80000010) + li("R1", 4) + "R0 >>>= R1;\n");
  EXPECT_EQ(r(0), 0xF8000001u);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 0x80000010) + li("R1", 33) + "R0 >>>= R1;\n");
  EXPECT_EQ(r(0), 0xFFFFFFFFu);
  run(li("R0", 0x80000010) + li("R1", 4) + "R0 >>= R1;\n");
  EXPECT_EQ(r(0), 0x08000001u);
  EXPECT_EQ(astat(), 0u);
  // Counts past 31 zero the result but leave the flags alone.
  run(li("R0", 0x80000010) + li("R1", 32) + "CC = R1 == R1;\n R0 >>= R1;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kCC | kAZ | kAC0);
  run(li("R0", 0x40000001) + li("R1", 1) + "R0 <<= R1;\n");
  EXPECT_EQ(r(0), 0x80000002u);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 3) + li("R1", 40) + "R0 <<= R1;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ);
}

TEST_F(Alu16, ShiftsClearVButNotVS) {
  run(li("R0", 0x7FFFFFFF) + "R0 += 1;\n R0 >>= 1;\n");  // overflow then shift
  EXPECT_EQ(r(0), 0x40000000u);
  EXPECT_EQ(astat(), kVS);
}

TEST_F(Alu16, MultiplyAndShiftAdd) {
  run(li("R0", 0x10001) + li("R1", 0x10001) + "R0 *= R1;\n");
  EXPECT_EQ(r(0), 0x00020001u);
  EXPECT_EQ(astat(), 0u);
  run(li("R0", 0x20000000) + li("R1", 0x10000000) + "R0 = (R0 + R1) << 1;\n");
  EXPECT_EQ(r(0), 0x60000000u);
  EXPECT_EQ(astat(), 0u);
  // Bits 31:30 = 01 before the shift: overflow.
  run(li("R0", 0x30000000) + li("R1", 0x10000000) + "R0 = (R0 + R1) << 1;\n");
  EXPECT_EQ(r(0), 0x80000000u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
  run(li("R0", 0x20000000) + li("R1", 0x20000000) + "R0 = (R0 + R1) << 2;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ | kV | kVS);
}

TEST_F(Alu16, DivsDivqSteps) {
  run(li("R0", 0x80001234) + li("R1", 3) + "DIVS (R0, R1);\n");
  EXPECT_EQ(r(0), 0x00002469u);
  EXPECT_EQ(astat(), kAQ);
  run(li("R0", 0x80001234) + li("R1", 3) + "DIVS (R0, R1);\n DIVQ (R0, R1);\n");
  EXPECT_EQ(r(0), 0x000648D3u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(Alu16, IntegerDivisionLoop) {
  // 1000 / 7 = 142 in R0.L: the dividend is shifted left once for an integer
  // (not fractional) quotient, then DIVS and 15 DIVQ.
  std::string src = li("R0", 1000) + li("R1", 7) + "R0 <<= 1;\n DIVS (R0, R1);\n";
  for (int k = 0; k < 15; ++k) src += "DIVQ (R0, R1);\n";
  run(src);
  EXPECT_EQ(r(0) & 0xFFFF, 142u);
}

TEST_F(Alu16, ExtendNegateNot) {
  run(li("R1", 0x12348765) + "R0 = R1.L (X);\n");
  EXPECT_EQ(r(0), 0xFFFF8765u);
  EXPECT_EQ(astat(), kAN);
  run(li("R1", 0x12348765) + "R0 = R1.L (Z);\n");
  EXPECT_EQ(r(0), 0x8765u);
  run(li("R1", 0x12348765) + "R0 = R1.B (X);\n");
  EXPECT_EQ(r(0), 0x65u);
  run(li("R1", 0x12348700) + "R0 = R1.B (Z);\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ);
  run(li("R1", 0x12348785) + "R0 = R1.B (X);\n");
  EXPECT_EQ(r(0), 0xFFFFFF85u);
  run(li("R1", 0x0000FFFF) + "R0 = ~R1;\n");
  EXPECT_EQ(r(0), 0xFFFF0000u);
  EXPECT_EQ(astat(), kAN);
}

TEST_F(Alu16, Negate) {
  run(li("R1", 5) + "R0 = -R1;\n");
  EXPECT_EQ(r(0), 0xFFFFFFFBu);
  EXPECT_EQ(astat(), kAN);
  run("R0 = -R1;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
  run(li("R1", 0x80000000) + "R0 = -R1;\n");
  EXPECT_EQ(r(0), 0x80000000u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
}

TEST_F(Alu16, ALU2opUndefinedOpcodes) {
  EXPECT_EQ(fault(".dw 0x4180;\n"), isa::EXC_UNDEF_INSN);
  EXPECT_EQ(fault(".dw 0x41ff;\n"), isa::EXC_UNDEF_INSN);
}

// --- PTR2op / COMP3op / COMPI2op ---------------------------------------------------

TEST_F(Alu16, PointerArithmetic) {
  run(li("P0", 100) + li("P1", 0x80000003) +
      "P0 -= P1;\n P2 = P1 << 2;\n P3 = P1 >> 2;\n"
      "P4 = P1 >> 1;\n");
  EXPECT_EQ(p(0), 100u - 0x80000003u);
  EXPECT_EQ(p(2), 0x0000000Cu);
  EXPECT_EQ(p(3), 0x20000000u);
  EXPECT_EQ(p(4), 0x40000001u);
  EXPECT_EQ(astat(), 0u);
  run(li("P0", 3) + li("P1", 5) + "P0 = (P0 + P1) << 1;\n P1 = (P1 + P1) << 2;\n");
  EXPECT_EQ(p(0), 16u);
  EXPECT_EQ(p(1), 40u);
  EXPECT_EQ(fault(".dw 0x4480;\n"), isa::EXC_UNDEF_INSN);
}

TEST_F(Alu16, BitReversedPointerAdd) {
  // Bit-reversed increment by the reversed "1" (0x8): 0 -> 8 -> 4 -> C -> 2.
  run(li("P1", 8) +
      "P0 += P1 (BREV);\n P0 += P1 (BREV);\n P0 += P1 (BREV);\n"
      "P0 += P1 (BREV);\n");
  EXPECT_EQ(p(0), 2u);
  run(li("P0", 0xFFFFFFFF) + li("P1", 1) + "P0 += P1 (BREV);\n");
  EXPECT_EQ(p(0), 0xFFFFFFFEu);  // the carry out of bit 0 is lost
}

TEST_F(Alu16, Comp3opAddSubFlags) {
  run(li("R1", 0x7FFFFFFF) + li("R2", 1) + "R0 = R1 + R2;\n");
  EXPECT_EQ(r(0), 0x80000000u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
  run(li("R1", 0xFFFFFFFF) + li("R2", 1) + "R0 = R1 + R2;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
  run(li("R1", 5) + li("R2", 7) + "R0 = R1 - R2;\n");
  EXPECT_EQ(r(0), 0xFFFFFFFEu);
  EXPECT_EQ(astat(), kAN);
  run(li("R1", 0x80000000) + li("R2", 1) + "R0 = R1 - R2;\n");
  EXPECT_EQ(r(0), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kAC0 | kV | kVS);
  // VS is sticky; V follows each result.
  run(li("R1", 0x80000000) + li("R2", 1) + "R0 = R1 - R2;\n R3 = R2 + R2;\n");
  EXPECT_EQ(astat(), kVS);
}

TEST_F(Alu16, Comp3opLogicalAndPointer) {
  run(li("R1", 0xF0F0F0F0) + li("R2", 0xFF00FF00) + li("R5", 0x80000000) +
      "R7 = R5 + R5;\n"  // AZ, AC0, V, VS
      "R0 = R1 & R2;\n R3 = R1 | R2;\n R4 = R1 ^ R2;\n");
  EXPECT_EQ(r(0), 0xF000F000u);
  EXPECT_EQ(r(3), 0xFFF0FFF0u);
  EXPECT_EQ(r(4), 0x0FF00FF0u);
  EXPECT_EQ(astat(), kVS);  // last: ^ gives a positive non-zero result
  run(li("R1", 0x0F) + li("R2", 0xF0) + "R0 = R1 & R2;\n");
  EXPECT_EQ(astat(), kAZ);
  run(li("P1", 0x1000) + li("P2", 3) +
      "P0 = P1 + P2;\n P3 = P1 + (P2 << 1);\n"
      "P4 = P1 + (P2 << 2);\n");
  EXPECT_EQ(p(0), 0x1003u);
  EXPECT_EQ(p(3), 0x1006u);
  EXPECT_EQ(p(4), 0x100Cu);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(Alu16, Imm7Forms) {
  run("R0 = -64 (X);\n R1 = 63 (X);\n P0 = -1;\n P1 = 5;\n P1 += -6;\n");
  EXPECT_EQ(r(0), 0xFFFFFFC0u);
  EXPECT_EQ(r(1), 63u);
  EXPECT_EQ(p(0), 0xFFFFFFFFu);
  EXPECT_EQ(p(1), 0xFFFFFFFFu);
  EXPECT_EQ(astat(), 0u);
  run("R0 = 1 (X);\n R0 += -1;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
  run(li("R0", 0x7FFFFFF0) + "R0 += 63;\n");
  EXPECT_EQ(r(0), 0x8000002Fu);
  EXPECT_EQ(astat(), kAN | kV | kVS);
}

// --- LOGI2op -----------------------------------------------------------------------

TEST_F(Alu16, BitOps) {
  run(li("R0", 0x00000010) + "CC = BITTST (R0, 4);\n R1 = CC;\n CC = !BITTST (R0, 4);\n");
  EXPECT_EQ(r(1), 1u);
  EXPECT_EQ(astat(), 0u);
  run(li("R0", 0x7FFFFFFF) + "R7 = R0 + R0;\n BITSET (R0, 31);\n");  // V from the add
  EXPECT_EQ(r(0), 0xFFFFFFFFu);
  EXPECT_EQ(astat(), kAN | kVS);
  run(li("R0", 1) + "BITCLR (R0, 0);\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ);
  run(li("R0", 1) + "BITTGL (R0, 0);\n BITTGL (R0, 5);\n");
  EXPECT_EQ(r(0), 0x20u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(Alu16, ImmediateShifts) {
  run(li("R0", 0x80000000) + "R0 >>>= 31;\n");
  EXPECT_EQ(r(0), 0xFFFFFFFFu);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 0x80000000) + "R0 >>= 31;\n");
  EXPECT_EQ(r(0), 1u);
  EXPECT_EQ(astat(), 0u);
  run(li("R0", 3) + "R0 <<= 31;\n");
  EXPECT_EQ(r(0), 0x80000000u);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 2) + "R0 <<= 31;\n");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ);
}

// --- LDIMMhalf ---------------------------------------------------------------------

TEST_F(Alu16, LoadImmediateHalves) {
  run("R0 = -2 (X);\n R1.L = 0x1234;\n R1.H = 0xABCD;\n R2 = 0xFFFF (Z);\n"
      "R3.H = 0x5555;\n R4 = -32768 (X);\n");
  EXPECT_EQ(r(0), 0xFFFFFFFEu);
  EXPECT_EQ(r(1), 0xABCD1234u);
  EXPECT_EQ(r(2), 0x0000FFFFu);
  EXPECT_EQ(r(3), 0x55550000u);
  EXPECT_EQ(r(4), 0xFFFF8000u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(Alu16, LoadImmediateAllGroups) {
  run("P5.L = 0x1111;\n P5.H = 0x2222;\n SP = -4 (X);\n FP = 0x8000 (Z);\n"
      "I1.L = 0x3333;\n I1.H = 0x4444;\n M2 = -1 (X);\n B3 = 0xFFFF (Z);\n"
      "L0.H = 0x0001;\n L0.L = 2;\n");
  EXPECT_EQ(p(5), 0x22221111u);
  EXPECT_EQ(s().sp(), 0xFFFFFFFCu);
  EXPECT_EQ(s().fp(), 0x8000u);
  EXPECT_EQ(s().i[1], 0x44443333u);
  EXPECT_EQ(s().m[2], 0xFFFFFFFFu);
  EXPECT_EQ(s().b[3], 0xFFFFu);
  EXPECT_EQ(s().l[0], 0x00010002u);
}

TEST_F(Alu16, LoadImmediateIllegalModes) {
  // H=1 with S or Z set has no meaning.
  EXPECT_EQ(fault(".dw 0xe160, 0x1234;\n"), isa::EXC_UNDEF_INSN);
  EXPECT_EQ(fault(".dw 0xe1c0, 0x1234;\n"), isa::EXC_UNDEF_INSN);
}

// --- parallel issue ------------------------------------------------------------------

// MNOP (dsp32mac) is implemented: a fault here fails the tests, it does not
// skip them.
class Alu16Parallel : public Snippet {};

TEST_F(Alu16Parallel, AluGroupsAreIllegalInEitherSlot) {
  const uint16_t load = 0x9000;  // R0 = [P0++], legal in the first 16-bit slot
  const uint16_t insns[] = {
      0x0701,  // IF CC R0 = R1
      0x0801,  // CC = R1 == R0
      0x0218,  // CC = !CC
      0x0200,  // R0 = CC
      0x0300,  // CC = AZ
      0x4008,  // R0 >>>= R1
      0x4400,  // P0 -= P0
      0x4808,  // CC = !BITTST (R0, 1)
      0x5011,  // R0 = R1 + R2
      0x6008,  // R0 = 1 (X)
      0x6808,  // P0 = 1
  };
  for (uint16_t insn : insns) {
    const std::string prologue = li("P0", test::AsmMachine::kDataBase);
    EXPECT_EQ(fault(prologue + mnop_bundle(insn, 0x9c00)), isa::EXC_ILLEGAL_COMBINATION)
        << std::hex << insn;
    EXPECT_EQ(fault(prologue + mnop_bundle(load, insn)), isa::EXC_ILLEGAL_COMBINATION)
        << std::hex << insn;
  }
}

}  // namespace
