// dsp32alu: 16/32-bit and vector add/subtract, accumulator operations,
// MIN/MAX/ABS/NEG, rounding, SEARCH and the video byte ops. Each case checks
// the exact result and the exact ASTAT (from reset, all flags clear). The
// values are worked out from the Programming Reference and agree with the
// GNU simulator and its test suite (c_dsp32alu_*).
#include <gtest/gtest.h>

#include <string>

#include "snippet.h"

using namespace orgsim;
using namespace orgsim::test;

namespace {

using DspAlu = Snippet;

// --- 16-bit lanes -------------------------------------------------------------

TEST_F(DspAlu, VectorAddWrapsWithPerLaneCarryAndOverflow) {
  run(li("R0", 0x7FFF8000) + li("R1", 0x00018000) + "R2 = R0 +|+ R1;");
  EXPECT_EQ(r(2), 0x80000000u);
  EXPECT_EQ(astat(), kAZ | kAN | kV | kVS | kAC0);  // AC0 from the low lane only
}

TEST_F(DspAlu, VectorAddSaturates) {
  run(li("R0", 0x7FFF8000) + li("R1", 0x00018000) + "R2 = R0 +|+ R1 (S);");
  EXPECT_EQ(r(2), 0x7FFF8000u);
  EXPECT_EQ(astat(), kAN | kV | kVS | kAC0);
}

TEST_F(DspAlu, VectorAddSubCrossed) {
  run(li("R0", 0x00050003) + li("R1", 0x00020007) + "R2 = R0 +|- R1 (CO);");
  EXPECT_EQ(r(2), 0xFFFC0007u);  // (CO) swaps the halves
  EXPECT_EQ(astat(), kAN);
}

TEST_F(DspAlu, QuadAddSubHalvesWithAsr) {
  run(li("R0", 0x00078000) + li("R1", 0x00030001) + "R2 = R0 +|+ R1, R3 = R0 -|- R1 (ASR);");
  EXPECT_EQ(r(2), 0x0005C000u);  // 10/2, (-32768+1)/2 rounded down
  EXPECT_EQ(r(3), 0x0002BFFFu);  // 4/2, (-32768-1)/2 without overflow
  EXPECT_EQ(astat(), kAN);
}

TEST_F(DspAlu, QuadAddSubSameDestinationIsIllegalCombination) {
  // R2 = R0 +|+ R1, R2 = R0 -|- R1: the assembler refuses it.
  EXPECT_EQ(fault(".word 0xC401, 0x0481;"), isa::EXC_ILLEGAL_COMBINATION);
}

TEST_F(DspAlu, HalfAddSaturates) {
  run(li("R0", 0x70000000) + li("R1", 0x00001000) + li("R2", 0x12345678) +
      "R2.L = R0.H + R1.L (S);");
  EXPECT_EQ(r(2), 0x12347FFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspAlu, HalfSubtractSetsCarryAsNoBorrow) {
  run(li("R0", 0x00000005) + li("R1", 0x00050000) + "R2.H = R0.L - R1.H (NS);");
  EXPECT_EQ(r(2) >> 16, 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
}

// --- 32-bit add/subtract ---------------------------------------------------------

TEST_F(DspAlu, Add32SaturatesOrWraps) {
  run(li("R0", 0x7FFFFFFF) + "R1 = 1;" + "R2 = R0 + R1 (S);");
  EXPECT_EQ(r(2), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS);
  run(li("R0", 0x7FFFFFFF) + "R1 = 1;" + "R2 = R0 + R1 (NS);");
  EXPECT_EQ(r(2), 0x80000000u);
  EXPECT_EQ(astat(), kAN | kV | kVS);
}

TEST_F(DspAlu, Sub32Borrow) {
  run("R0 = 0; R1 = 1; R2 = R0 - R1 (NS);");
  EXPECT_EQ(r(2), 0xFFFFFFFFu);
  EXPECT_EQ(astat(), kAN);
  run("R0 = 5; R1 = 5; R2 = R0 - R1 (NS);");
  EXPECT_EQ(r(2), 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
}

TEST_F(DspAlu, DualAddSubMergesTheSubtractFlags) {
  run("R0 = 5; R1 = 5; R2 = R0 + R1, R3 = R0 - R1;");
  EXPECT_EQ(r(2), 10u);
  EXPECT_EQ(r(3), 0u);
  EXPECT_EQ(astat(), kAZ | kAC0);
}

// --- rounding -------------------------------------------------------------------

TEST_F(DspAlu, Rnd12Saturates) {
  run(li("R0", 0x00008AD1) + li("R1", 0x2789AB1D) + "R1.H = R0 - R1 (RND12);");
  EXPECT_EQ(r(1), 0x8000AB1Du);
  EXPECT_EQ(astat(), kAN | kV | kVS);
}

TEST_F(DspAlu, Rnd12Rounds) {
  run(li("R0", 0x00012345) + li("R1", 0x00001000) + li("R2", 0xAAAAAAAA) +
      "R2.L = R0 + R1 (RND12);");
  EXPECT_EQ(r(2), 0xAAAA0013u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspAlu, Rnd20) {
  run(li("R0", 0x12345678) + li("R1", 0x00100000) + li("R2", 0) +
      "R2.L = R0 + R1 (RND20); R2.H = R0 - R1 (RND20);");
  EXPECT_EQ(r(2), 0x01220124u);
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspAlu, RndOverflowSaturatesPositive) {
  run(li("R0", 0x7FFF8000) + li("R2", 0) + "R2.H = R0 (RND);");
  EXPECT_EQ(r(2), 0x7FFF0000u);
  EXPECT_EQ(astat(), kV | kVS);
  run(li("R0", 0x12348000) + li("R2", 0) + "R2.L = R0 (RND);");
  EXPECT_EQ(r(2), 0x00001235u);
  EXPECT_EQ(astat(), 0u);
}

// --- MIN / MAX / ABS / NEG ---------------------------------------------------------

TEST_F(DspAlu, VectorMaxMin) {
  run(li("R0", 0x7FFF8000) + li("R1", 0x00010005) + "R2 = MAX (R0, R1) (V);");
  EXPECT_EQ(r(2), 0x7FFF0005u);
  EXPECT_EQ(astat(), 0u);
  run(li("R0", 0x7FFF8000) + li("R1", 0x00010005) + "R2 = MIN (R0, R1) (V);");
  EXPECT_EQ(r(2), 0x00018000u);
  EXPECT_EQ(astat(), kAN);
}

TEST_F(DspAlu, VectorAbsSaturates) {
  run(li("R0", 0x80008001) + "R2 = ABS R0 (V);");
  EXPECT_EQ(r(2), 0x7FFF7FFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspAlu, VectorNegSetsCarryOnZeroLanes) {
  run(li("R0", 0x80000000) + "R2 = -R0 (V);");
  EXPECT_EQ(r(2), 0x7FFF0000u);
  EXPECT_EQ(astat(), kAZ | kV | kVS | kAC0);
}

TEST_F(DspAlu, Abs32AndNeg32Saturate) {
  run(li("R0", 0x80000000) + "R2 = ABS R0;");
  EXPECT_EQ(r(2), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS);
  run(li("R0", 0x80000000) + "R2 = -R0 (S);");
  EXPECT_EQ(r(2), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspAlu, Max32ClearsV) {
  run(li("R0", 0xFFFFFFFE) + "R1 = 3; R2 = MAX (R0, R1); R3 = MIN (R0, R1);");
  EXPECT_EQ(r(2), 3u);
  EXPECT_EQ(r(3), 0xFFFFFFFEu);
  EXPECT_EQ(astat(), kAN);  // from the MIN
}

TEST_F(DspAlu, SignMultiplyAdd) {
  run(li("R0", 0x80000001) + li("R1", 0x00030005) +
      "R2.H = R2.L = SIGN (R0.H) * R1.H + SIGN (R0.L) * R1.L;");
  EXPECT_EQ(r(2), 0x00020002u);
}

// --- accumulators ----------------------------------------------------------------

TEST_F(DspAlu, AccumulatorLoadsAndExtension) {
  run(li("R0", 0x80000000) + li("R1", 0x0000017F) + li("R2", 0xABCD1234) + li("R3", 0) +
      "A0 = R0; R3.L = A0.X; A1 = R0; A1.X = R1.L; A1.H = R2.H; A1.L = R2.L;");
  EXPECT_EQ(acc_bits(0), 0xFF80000000ull);
  EXPECT_EQ(r(3), 0x0000FFFFu);
  EXPECT_EQ(acc_bits(1), 0x7FABCD1234ull);
}

TEST_F(DspAlu, AccumulatorSaturateTo32Bits) {
  run("R0 = 1; R1 = 0; A1 = R1; A1.X = R0.L; A0 = R1; A1 = A1 (S);");
  EXPECT_EQ(acc_bits(1), 0x007FFFFFFFull);
  EXPECT_EQ(astat(), kAV1 | kAV1S);
}

TEST_F(DspAlu, AccumulatorCopyAndClear) {
  run(li("R0", 0x12345678) + "A1 = R0; A0 = A1; A1 = 0;");
  EXPECT_EQ(acc_bits(0), 0x0012345678ull);
  EXPECT_EQ(acc_bits(1), 0u);
}

TEST_F(DspAlu, AccumulatorAddSaturatesAt40Bits) {
  run(li("R0", 0xFFFFFFFF) + "R1 = 0x7f; R2 = 1; A0 = R0; A0.X = R1.L; A1 = R2; A0 += A1;");
  EXPECT_EQ(acc_bits(0), 0x7FFFFFFFFFull);
  EXPECT_EQ(astat(), kAV0 | kAV0S);
}

TEST_F(DspAlu, RegisterFromAccumulatorSumSaturates) {
  run(li("R1", 0x7FFFFFFF) + "R2 = 1; A0 = R1; A1 = R2; R0 = (A0 += A1);");
  EXPECT_EQ(r(0), 0x7FFFFFFFu);
  EXPECT_EQ(acc_bits(0), 0x0080000000ull);
  EXPECT_EQ(astat(), kV | kVS);
}

TEST_F(DspAlu, HalfFromAccumulatorSumRoundsToEven) {
  run(li("R1", 0x12348000) + li("R2", 0x00010000) + li("R0", 0) +
      "A0 = R1; A1 = R2; R0.H = (A0 += A1);");
  EXPECT_EQ(r(0), 0x12360000u);  // 0x1235.8 rounds to the even 0x1236
  EXPECT_EQ(astat(), 0u);
}

TEST_F(DspAlu, AccumulatorSubtract) {
  run("R0 = 5; R1 = 7; A0 = R0; A1 = R1; A0 -= A1;");
  EXPECT_EQ(acc_bits(0), 0xFFFFFFFFFEull);
  EXPECT_EQ(astat(), kAN);
}

TEST_F(DspAlu, RegistersFromAccumulatorSumAndDifference) {
  run(li("R0", 0xFFFFFFFF) + li("R1", 0x7FFFFFFF) +
      "A0 = R0; A1 = R1; R3 = A1 + A0, R2 = A1 - A0 (S);");
  EXPECT_EQ(r(3), 0x7FFFFFFEu);
  EXPECT_EQ(r(2), 0x7FFFFFFFu);
  EXPECT_EQ(astat(), kV | kVS | kAC1);
}

TEST_F(DspAlu, AccumulatorHalfSums) {
  run(li("R2", 0x7FFF0001) + li("R3", 0xFFFF8000) + "A0 = R2; A1 = R3;" +
      "R0 = A1.L + A1.H, R1 = A0.L + A0.H;");
  EXPECT_EQ(r(1), 0x00008000u);
  EXPECT_EQ(r(0), 0xFFFF7FFFu);
}

TEST_F(DspAlu, AccumulatorNegateSaturates) {
  run("R0 = 0; R1 = 0x80 (Z); A0 = R0; A0.X = R1.L; A1 = -A0;");
  EXPECT_EQ(acc_bits(1), 0x7FFFFFFFFFull);
  EXPECT_EQ(astat(), kAV1 | kAV1S);
}

TEST_F(DspAlu, AccumulatorAbsolute) {
  run("R0 = -5; A1 = R0; A0 = ABS A1;");
  EXPECT_EQ(acc_bits(0), 5u);
  EXPECT_EQ(astat(), 0u);
  run("R0 = 0; R1 = 0x80 (Z); A0 = R0; A0.X = R1.L; A1 = R0; A1 = ABS A1, A0 = ABS A0;");
  EXPECT_EQ(acc_bits(0), 0x7FFFFFFFFFull);
  EXPECT_EQ(acc_bits(1), 0u);
  EXPECT_EQ(astat(), kAZ | kAV0 | kAV0S);
}

TEST_F(DspAlu, VectorSearch) {
  run("R0 = 5; A0 = R0;" + li("R0", 0x0000FFFF) + "A1 = R0;" + li("P0", 0x00001234) +
      li("R0", 0xAAAAAAAA) + li("R1", 0xBBBBBBBB) + li("R2", 0x00030004) +
      "(R1, R0) = SEARCH R2 (LE);");
  EXPECT_EQ(r(0), 0x1234u);  // 4 <= 5: A0 takes it, R0 = P0
  EXPECT_EQ(r(1), 0xBBBBBBBBu);
  EXPECT_EQ(acc_bits(0), 4u);
  EXPECT_EQ(acc_bits(1), 0xFFFFFFFFFFull);  // A1 keeps only its sign-extended low half
}

// --- video byte ops ----------------------------------------------------------------

std::string byte_sources() {
  return li("R0", 0x15678911) + li("R1", 0x2789AB1D) + li("R2", 0x34445515) + li("R3", 0x46667717);
}

TEST_F(DspAlu, ByteAverage) {
  run(byte_sources() +
      "R4 = BYTEOP1P (R1:0, R3:2); R5 = BYTEOP1P (R1:0, R3:2) (R);"
      "R6 = BYTEOP1P (R1:0, R3:2) (T); R7 = BYTEOP1P (R1:0, R3:2) (T, R);");
  EXPECT_EQ(r(4), 0x25566F13u);
  EXPECT_EQ(r(5), 0x3778911Au);
  EXPECT_EQ(r(6), 0x24556F13u);
  EXPECT_EQ(r(7), 0x3677911Au);
}

TEST_F(DspAlu, ByteAverageFollowsTheIRegisterAlignment) {
  run(byte_sources() + li("I0", 1) + li("I1", 2) + "R4 = BYTEOP1P (R1:0, R3:2);");
  EXPECT_EQ(r(4), 0x4A164E67u);
}

TEST_F(DspAlu, ByteSumAndDifferenceIntoHalves) {
  run(byte_sources() + "(R5, R4) = BYTEOP16P (R1:0, R3:2); (R7, R6) = BYTEOP16M (R1:0, R3:2);");
  EXPECT_EQ(r(4), 0x00DE0026u);
  EXPECT_EQ(r(5), 0x004900ABu);
  EXPECT_EQ(r(6), 0x0034FFFCu);
  EXPECT_EQ(r(7), 0xFFE10023u);
}

TEST_F(DspAlu, SumOfAbsoluteDifferences) {
  run(byte_sources() + li("R4", 0x00340004) + "A0 = R4;" + li("R4", 0x001F0023) +
      "A1 = R4; SAA (R1:0, R3:2);");
  EXPECT_EQ(acc_bits(0), 0x00680008ull);
  EXPECT_EQ(acc_bits(1), 0x003E0046ull);
}

TEST_F(DspAlu, BytePackUnpack) {
  run(li("R0", 0x11223344) + li("R1", 0x55667788) + "R4 = BYTEPACK (R0, R1);" + li("I0", 1) +
      "(R7, R6) = BYTEUNPACK R1:0;");
  EXPECT_EQ(r(4), 0x66882244u);
  EXPECT_EQ(r(6), 0x00220033u);
  EXPECT_EQ(r(7), 0x00880011u);
}

TEST_F(DspAlu, ByteOpOnOddRegisterPairIsIllegal) {
  // R4 = BYTEOP1P (R2:1, R3:2)
  EXPECT_EQ(fault(".word 0xC414, 0x080A;"), isa::EXC_UNDEF_INSN);
}

TEST_F(DspAlu, UnassignedOpcodeIsIllegal) {
  EXPECT_EQ(fault(".word 0xC413, 0x0000;"), isa::EXC_UNDEF_INSN);  // aopcde 19
}

}  // namespace
