// dsp32shift / dsp32shiftimm: shifts and rotates of halves, registers and
// accumulators, and the bit-field operations. Each case checks the exact
// result and the exact ASTAT (from reset, all flags clear). The values are
// worked out from the Programming Reference and agree with the GNU simulator
// and its test suite (c_dsp32shift_*, c_dsp32shiftim_*).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "snippet.h"

using namespace orgsim;
using namespace orgsim::test;

namespace {

// An = value (40 bits) through R7.
std::string lacc(unsigned n, uint64_t v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%sA%u = R7; R7 = 0x%02x (Z); A%u.X = R7.L;\n",
                li("R7", uint32_t(v)).c_str(), n, unsigned(v >> 32) & 0xFF, n);
  return buf;
}

using DspShift = Snippet;

// --- by register -----------------------------------------------------------------

TEST_F(DspShift, HalfAshiftRightByNegativeCount) {
  run(li("R0", 0x12345678) + li("R1", 0x80010000) + "R2 = -1;" + "R0.L = ASHIFT R1.H BY R2.L;");
  EXPECT_EQ(r(0), 0x1234C000u);
  EXPECT_EQ(astat(), kAN);
}

TEST_F(DspShift, HalfAshiftLeftFlagsSignChange) {
  run(li("R0", 0) + li("R1", 0x40000000) + "R2 = 1; R0.L = ASHIFT R1.H BY R2.L;");
  EXPECT_EQ(r(0), 0x00008000u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
  run(li("R0", 0) + li("R1", 0x40000000) + "R2 = 1; R0.L = ASHIFT R1.H BY R2.L (S);");
  EXPECT_EQ(r(0), 0x00007FFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspShift, HalfLshift) {
  run(li("R0", 0) + li("R1", 0x00000F0F) + "R2 = 4; R0.H = LSHIFT R1.L BY R2.L;");
  EXPECT_EQ(r(0), 0xF0F00000u);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 0) + li("R1", 0x0000FFFF) + "R2 = -17; R0.H = LSHIFT R1.L BY R2.L;");
  EXPECT_EQ(r(0), 0u);
  EXPECT_EQ(astat(), kAZ);
}

TEST_F(DspShift, AshiftSaturating32) {
  run(li("R1", 0x40000000) + "R2 = 2; R0 = ASHIFT R1 BY R2.L (S);");
  EXPECT_EQ(r(0), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspShift, LshiftRight32) {
  run(li("R1", 0x80000010) + "R2 = -4; R0 = LSHIFT R1 BY R2.L;");
  EXPECT_EQ(r(0), 0x08000001u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspShift, VectorAshiftByRegisterMergesLaneFlags) {
  run(li("R1", 0x40000001) + "R2 = 1; R0 = ASHIFT R1 BY R2.L (V);");
  EXPECT_EQ(r(0), 0x80000002u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
}

TEST_F(DspShift, AccumulatorAshiftAndLshiftByRegister) {
  run(lacc(0, 0x8000000000) + "R2 = -4; A0 = ASHIFT A0 BY R2.L;");
  EXPECT_EQ(acc_bits(0), 0xF800000000ull);
  EXPECT_EQ(astat(), kAN);
  run(lacc(1, 0x8000000000) + "R2 = -4; A1 = LSHIFT A1 BY R2.L;");
  EXPECT_EQ(acc_bits(1), 0x0800000000ull);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspShift, RotateThroughCc) {
  run(li("R1", 0x80000001) + "R2 = 1; R0 = ROT R1 BY R2.L; R3 = ROT R0 BY R2.L;");
  EXPECT_EQ(r(0), 0x00000002u);  // CC was 0; bit 31 went to CC
  EXPECT_EQ(r(3), 0x00000005u);  // and came back in at bit 0
  EXPECT_EQ(astat(), 0u);
  run(lacc(1, 3) + "A1 = ROT A1 BY -1;");
  EXPECT_EQ(acc_bits(1), 1u);
  EXPECT_EQ(astat(), kCC);
}

// --- by immediate ------------------------------------------------------------------

TEST_F(DspShift, ImmediateShifts32) {
  run(li("R1", 0x80000010) + "R0 = R1 >>> 4; R2 = R1 >> 4;");
  EXPECT_EQ(r(0), 0xF8000001u);
  EXPECT_EQ(r(2), 0x08000001u);
  EXPECT_EQ(astat(), 0u);  // from the >>
  run(li("R1", 0x7FFF0000) + "R0 = R1 << 4 (S);");
  EXPECT_EQ(r(0), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspShift, ImmediateHalfShifts) {
  run(li("R0", 0x11111111) + li("R1", 0x8008FFFF) + "R0.L = R1.H >>> 3;");
  EXPECT_EQ(r(0), 0x1111F001u);
  EXPECT_EQ(astat(), kAN);
  run(li("R0", 0) + li("R1", 0x10000000) + "R0.L = R1.H << 3 (S);");
  EXPECT_EQ(r(0), 0x00007FFFu);
  EXPECT_EQ(astat(), kV | kVS);
  run(li("R0", 0) + li("R1", 0x00008000) + "R0.H = R1.L >> 15;");
  EXPECT_EQ(r(0), 0x00010000u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspShift, ImmediateVectorShifts) {
  run(li("R1", 0x8000FFF0) + "R0 = R1 >>> 2 (V);");
  EXPECT_EQ(r(0), 0xE000FFFCu);
  EXPECT_EQ(astat(), kAN);
  run(li("R1", 0x20000001) + "R0 = R1 << 2 (V, S);");
  EXPECT_EQ(r(0), 0x7FFF0004u);
  EXPECT_EQ(astat(), kV | kVS);
  run(li("R1", 0x80000007) + "R0 = R1 >> 3 (V);");
  EXPECT_EQ(r(0), 0x10000000u);
  EXPECT_EQ(astat(), kAZ);
}

TEST_F(DspShift, ImmediateAccumulatorShifts) {
  run(lacc(0, 0x8000000000) + "A0 = A0 >>> 4;");
  EXPECT_EQ(acc_bits(0), 0xF800000000ull);
  EXPECT_EQ(astat(), kAN);
  run(lacc(1, 0x8000000000) + "A1 = A1 >> 8;");
  EXPECT_EQ(acc_bits(1), 0x0080000000ull);
  EXPECT_EQ(astat(), 0u);
  run(lacc(0, 0x0012345678) + "A0 = A0 << 8;");
  EXPECT_EQ(acc_bits(0), 0x1234567800ull);
  EXPECT_EQ(astat(), 0u);
}

// --- bit fields ---------------------------------------------------------------------

TEST_F(DspShift, Signbits) {
  run(li("R0", 0xAAAAAAAA) + li("R1", 0xFF801234) + "R0.L = SIGNBITS R1.H;" + li("R2", 0) +
      li("R3", 0x00001234) + "R2.L = SIGNBITS R3;");
  EXPECT_EQ(r(0), 0xAAAA0008u);
  EXPECT_EQ(r(2), 18u);
  run(lacc(0, 1) + li("R0", 0) + "R0.L = SIGNBITS A0;" + lacc(1, 0x7FFFFFFFFF) + li("R1", 0) +
      "R1.L = SIGNBITS A1;");
  EXPECT_EQ(r(0), 30u);
  EXPECT_EQ(r(1), 0xFFF8u);  // no redundant sign bits: -8 relative to bit 31
}

TEST_F(DspShift, Expadj) {
  run(li("R1", 0x00001234) + li("R0", 0) + "R2 = 5; R0.L = EXPADJ (R1, R2.L);" + li("R3", 0) +
      "R2 = 20; R3.L = EXPADJ (R1, R2.L);");
  EXPECT_EQ(r(0), 5u);
  EXPECT_EQ(r(3), 18u);
}

TEST_F(DspShift, OnesAndPack) {
  run(li("R1", 0xF0F00001) + li("R0", 0) + "R0.L = ONES R1;" + li("R2", 0x12340000) +
      li("R3", 0x00005678) + "R4 = PACK (R2.H, R3.L);");
  EXPECT_EQ(r(0), 9u);
  EXPECT_EQ(r(4), 0x12345678u);
}

TEST_F(DspShift, Bitmux) {
  run(lacc(0, 0) + "R0 = 3; R1 = 1; BITMUX (R0, R1, A0) (ASR);");
  EXPECT_EQ(acc_bits(0), 0xC000000000ull);
  EXPECT_EQ(r(0), 1u);
  EXPECT_EQ(r(1), 0u);
}

TEST_F(DspShift, BitmuxOfOneRegisterIsIllegalCombination) {
  EXPECT_EQ(fault(".word 0xC608, 0x0000;"), isa::EXC_ILLEGAL_COMBINATION);
}

TEST_F(DspShift, VitMax) {
  run(lacc(0, 2) + li("R1", 0x00050003) + li("R0", 0) + "R0.L = VIT_MAX (R1) (ASL);");
  EXPECT_EQ(r(0), 5u);
  EXPECT_EQ(acc_bits(0), 5u);
  run(lacc(0, 4) + li("R1", 0x00010002) + li("R2", 0x00070003) + "R0 = VIT_MAX (R1, R2) (ASR);");
  EXPECT_EQ(r(0), 0x00020007u);
  EXPECT_EQ(acc_bits(0), 0x40000001ull);
}

TEST_F(DspShift, ExtractAndDeposit) {
  run(li("R1", 0x0000F000) + li("R2", 0x00000C04) + "R0 = EXTRACT (R1, R2.L) (X);");
  EXPECT_EQ(r(0), 0xFFFFFFFFu);
  EXPECT_EQ(astat(), kAN);
  run(li("R1", 0x0000F000) + li("R2", 0x00000C04) + "R0 = EXTRACT (R1, R2.L) (Z);");
  EXPECT_EQ(r(0), 0xFu);
  EXPECT_EQ(astat(), 0u);
  run(li("R1", 0xFFFFFFFF) + li("R2", 0x00050804) + "R0 = DEPOSIT (R1, R2);");
  EXPECT_EQ(r(0), 0xFFFFF5FFu);
  EXPECT_EQ(astat(), kAN);
  run(li("R1", 0xFFFFFFFF) + li("R2", 0x00050804) + "R0 = DEPOSIT (R1, R2) (X);");
  EXPECT_EQ(r(0), 0x000005FFu);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspShift, BxorFamily) {
  run(lacc(0, 1) + "R1 = 3;" + li("R0", 0xAAAAAAAA) + "R0.L = CC = BXORSHIFT (A0, R1);");
  EXPECT_EQ(r(0), 0xAAAA0001u);
  EXPECT_EQ(acc_bits(0), 2u);
  EXPECT_EQ(astat(), kCC);
  run(lacc(0, 3) + lacc(1, 1) + li("R0", 0) + "R0.L = CC = BXOR (A0, A1, CC);");
  EXPECT_EQ(r(0), 1u);
  EXPECT_EQ(astat(), kCC);
  run(lacc(0, 3) + lacc(1, 1) + li("R0", 0) +
      "R0.L = CC = BXOR (A0, A1, CC); A0 = BXORSHIFT (A0, A1, CC);");
  EXPECT_EQ(acc_bits(0), 6u);  // parity(3 & 1) ^ CC = 0 shifted in
  EXPECT_EQ(astat(), kCC);
}

TEST_F(DspShift, Align8) {
  run(li("R1", 0x11223344) + li("R2", 0x55667788) + "R0 = ALIGN8 (R1, R2);");
  EXPECT_EQ(r(0), 0x44556677u);
}

TEST_F(DspShift, UnassignedEncodingsAreIllegal) {
  EXPECT_EQ(fault(".word 0xC60E, 0x0000;"), isa::EXC_UNDEF_INSN);  // sopcde 14
  EXPECT_EQ(fault(".word 0xC601, 0x1000;"), isa::EXC_UNDEF_INSN);  // (V) shift with HLs
  EXPECT_EQ(fault(".word 0xC680, 0xC000;"), isa::EXC_UNDEF_INSN);  // shiftimm sop 3 on halves
}

}  // namespace
