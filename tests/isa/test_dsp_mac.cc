// dsp32mac / dsp32mult: multiplies into the accumulators and registers, the
// option modes, extraction, rounding, saturation, flags and illegal forms.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "asm_harness.h"

using namespace orgsim;
using isa::StopReason;

namespace {

class DspMac : public ::testing::Test {
 protected:
  // Loads `source` and resets the core; tests then preset state and step.
  void load(const std::string& source) { load_bytes(test::assemble(source)); }
  void load_words(std::initializer_list<uint16_t> words) {
    std::vector<uint8_t> bytes;
    for (uint16_t w : words) {
      bytes.push_back(uint8_t(w));
      bytes.push_back(uint8_t(w >> 8));
    }
    load_bytes(bytes);
  }
  void load_bytes(const std::vector<uint8_t>& code) {
    m.mem.write_block(test::AsmMachine::kCodeBase, code.data(), uint32_t(code.size()));
    m.cpu.reset(test::AsmMachine::kCodeBase);
  }
  // Runs `bundles` bundles; they must all complete.
  void run(unsigned bundles = 1) { ASSERT_EQ(m.cpu.run(bundles), StopReason::InsnLimit); }
  // Runs one bundle and expects it to raise EXCAUSE `cause` (a fault in the
  // virtual environment) without completing.
  void expect_exception(uint8_t cause) {
    EXPECT_EQ(m.cpu.run(1), StopReason::Fault);
    EXPECT_EQ(m.cpu.fault_excause(), cause);
    EXPECT_EQ(s.pc, test::AsmMachine::kCodeBase);
  }
  void set_acc(unsigned n, uint64_t v40) { s.set_acc(n, int64_t(v40 << 24) >> 24); }
  uint64_t acc(unsigned n) const { return uint64_t(s.acc(n)) & 0xFFFFFFFFFFull; }

  test::AsmMachine m;
  isa::CpuState& s = m.cpu.s;
};

// --- multiply-accumulate into A0/A1 -------------------------------------------

TEST_F(DspMac, FractionalMultiplyIntoBothAccumulators) {
  load("A1 = R0.L * R1.L, A0 = R0.H * R1.H;");
  s.r(0) = 0x12345678;
  s.r(1) = 0x33456789;
  run();
  EXPECT_EQ(acc(1), 0x0045F11C70ull);  // 0x5678 * 0x6789 << 1
  EXPECT_EQ(acc(0), 0x00074A8808ull);  // 0x1234 * 0x3345 << 1
  EXPECT_EQ(s.ax[0], 0u);
  EXPECT_EQ(s.astat.av0 | s.astat.av1 | s.astat.v, 0);
}

TEST_F(DspMac, AccumulateAndSubtract) {
  load("A1 += R0.L * R1.L, A0 -= R0.L * R1.L;");
  s.r(0) = 0x00000003;
  s.r(1) = 0x0000FFFB;  // -5
  set_acc(1, 100);
  set_acc(0, 100);
  run();
  EXPECT_EQ(acc(1), uint64_t(100 - 30));
  EXPECT_EQ(acc(0), uint64_t(100 + 30));
}

TEST_F(DspMac, MinusOneTimesMinusOneIsPlusOneInTheAccumulator) {
  load("A0 = R0.L * R0.L;");
  s.r(0) = 0x8000;
  run();
  EXPECT_EQ(acc(0), 0x0080000000ull);
  EXPECT_EQ(s.ax[0], 0u);
  EXPECT_EQ(s.astat.av0, 0);
}

TEST_F(DspMac, NegativeResultSignExtendsAx) {
  load("A0 = R0.L * R1.L (IS);");
  s.r(0) = 3;
  s.r(1) = 0xFFFB;
  run();
  EXPECT_EQ(s.aw[0], 0xFFFFFFF1u);
  EXPECT_EQ(s.ax[0], 0xFFFFFFFFu);
}

TEST_F(DspMac, AccumulatorSaturatesAt40BitsAndSetsAv) {
  load("A0 += R0.L * R0.L; A0 = R1.L * R1.L;");
  s.r(0) = 0x4000;
  s.r(1) = 0x0001;
  set_acc(0, 0x7FFFFFFFFFull);
  run();
  EXPECT_EQ(acc(0), 0x7FFFFFFFFFull);
  EXPECT_EQ(s.astat.av0, 1);
  EXPECT_EQ(s.astat.av0s, 1);
  EXPECT_EQ(s.astat.av1, 0);
  EXPECT_EQ(s.astat.v, 0);
  run();  // a non-saturating MAC clears AV0, the sticky bit stays
  EXPECT_EQ(acc(0), 2u);
  EXPECT_EQ(s.astat.av0, 0);
  EXPECT_EQ(s.astat.av0s, 1);
}

TEST_F(DspMac, NegativeSaturationOfA1) {
  load("A1 -= R0.L * R0.L;");
  s.r(0) = 0x4000;
  set_acc(1, 0x8000000000ull);
  run();
  EXPECT_EQ(acc(1), 0x8000000000ull);
  EXPECT_EQ(s.astat.av1, 1);
  EXPECT_EQ(s.astat.av1s, 1);
  EXPECT_EQ(s.astat.av0, 0);
}

TEST_F(DspMac, SumReachingTheMaximumDoesNotSaturate) {
  load("R3.L = (A0 += R3.H * R2.H);");
  s.r(3) = 0x80000000;
  s.r(2) = 0x80000000;
  set_acc(0, 0x7F7FFFFFFFull);
  run();
  EXPECT_EQ(acc(0), 0x7FFFFFFFFFull);
  EXPECT_EQ(s.astat.av0, 0);
  EXPECT_EQ(s.r(3), 0x80007FFFu);  // the extraction saturates
  EXPECT_EQ(s.astat.v, 1);
  EXPECT_EQ(s.astat.v_copy, 1);
  EXPECT_EQ(s.astat.vs, 1);
}

TEST_F(DspMac, MixedModeOnMac1) {
  load("A1 = R0.L * R1.L (M), A0 = R0.L * R1.L;");
  s.r(0) = 0xFFFF;  // signed -1 for MAC1's first operand
  s.r(1) = 0xFFFF;  // unsigned 65535 for MAC1's second operand
  run();
  EXPECT_EQ(acc(1), 0xFFFFFF0001ull);  // -65535, no fractional shift
  EXPECT_EQ(acc(0), 2u);               // MAC0 stays fractional signed
}

TEST_F(DspMac, UnsignedFractionAccumulator) {
  load("A0 = R0.L * R0.L (FU); A0 -= R1.L * R1.L (FU);");
  s.r(0) = 0xFFFF;
  s.r(1) = 0x0001;
  run();
  EXPECT_EQ(acc(0), 0xFFFE0001ull);
  EXPECT_EQ(s.ax[0], 0u);
  set_acc(0, 0);
  run();  // unsigned underflow saturates at zero
  EXPECT_EQ(acc(0), 0u);
  EXPECT_EQ(s.astat.av0, 1);
}

TEST_F(DspMac, IntegerHighHalfSaturatesAt32Bits) {
  load_words(
      {0xC163, 0x0800});  // A0 += R0.L * R0.L (IH); the assembler only takes IH with a destination
  s.r(0) = 0x0100;
  set_acc(0, 0x7FFFFFF0);
  run();
  EXPECT_EQ(acc(0), 0x7FFFFFFFull);
  EXPECT_EQ(s.astat.av0, 1);
}

TEST_F(DspMac, W32SaturatesAt32Bits) {
  load("A0 += R0.L * R0.L (W32); A1 = R1.L * R1.L (W32);");
  s.r(0) = 0x0001;
  s.r(1) = 0x8000;
  set_acc(0, 0x7FFFFFFF);
  run();
  EXPECT_EQ(acc(0), 0x7FFFFFFFull);
  EXPECT_EQ(s.astat.av0, 1);
  run();  // -1 * -1 saturates to 0x7FFFFFFF and counts as overflow
  EXPECT_EQ(acc(1), 0x7FFFFFFFull);
  EXPECT_EQ(s.astat.av1, 1);
}

// --- extraction to half registers ---------------------------------------------

TEST_F(DspMac, MacIntoBothHalvesReadsOldRegisterValues) {
  load("R0.H = (A1 = R0.L * R1.L), R0.L = (A0 = R0.H * R1.H);");
  s.r(0) = 0x40002000;
  s.r(1) = 0x20004000;
  run();
  EXPECT_EQ(acc(1), 0x10000000ull);
  EXPECT_EQ(acc(0), 0x10000000ull);
  EXPECT_EQ(s.r(0), 0x10001000u);
}

TEST_F(DspMac, HalfExtractionKeepsTheOtherHalf) {
  load("R2.H = (A1 = R0.L * R1.L);");
  s.r(0) = 0x2000;
  s.r(1) = 0x2000;
  s.r(2) = 0xAAAA5555;
  run();
  EXPECT_EQ(s.r(2), 0x08005555u);
}

TEST_F(DspMac, UnbiasedAndBiasedRounding) {
  load("R2.L = A0; R3.L = A0;");
  set_acc(0, 0x28000);  // exactly half way, even: stays
  s.astat.rnd_mod = 0;
  run();
  EXPECT_EQ(s.r(2) & 0xFFFF, 0x0002u);
  s.astat.rnd_mod = 1;  // biased: half way rounds up
  run();
  EXPECT_EQ(s.r(3) & 0xFFFF, 0x0003u);
}

TEST_F(DspMac, UnbiasedRoundingOfOddHalfWay) {
  load("R2.L = A0;");
  set_acc(0, 0x18000);
  run();
  EXPECT_EQ(s.r(2), 0x00000002u);
}

TEST_F(DspMac, MoveFromAccumulatorSetsAzAn) {
  load("R0.H = A1, R0.L = A0;");
  set_acc(1, 0);
  set_acc(0, 0xFF00000000ull);
  run();
  EXPECT_EQ(s.r(0), 0x00008000u);
  EXPECT_EQ(s.astat.az, 1);
  EXPECT_EQ(s.astat.an, 1);
  EXPECT_EQ(s.astat.v, 1);  // A0 does not fit 16 bits
  EXPECT_EQ(s.astat.vs, 1);
}

TEST_F(DspMac, MacWithExtractionLeavesAzAn) {
  load("R0.L = (A0 = R1.L * R1.L);");
  s.astat.az = 1;
  s.astat.an = 1;
  s.r(1) = 0x4000;
  run();
  EXPECT_EQ(s.r(0), 0x2000u);
  EXPECT_EQ(s.astat.az, 1);
  EXPECT_EQ(s.astat.an, 1);
  EXPECT_EQ(s.astat.v, 0);
}

TEST_F(DspMac, ExtractionModes) {
  struct Case {
    const char* mode;
    uint16_t a, b;
    uint16_t expect;
    uint8_t v;
  } cases[] = {
      {"", 0x4000, 0x0003, 0x0002, 0},         // 0x18000 rounds to even
      {"(T)", 0x4000, 0x0003, 0x0001, 0},      // truncated
      {"(S2RND)", 0x2000, 0x2000, 0x1000, 0},  // scaled by two
      {"(S2RND)", 0x6000, 0x6000, 0x7FFF, 1}, {"(IS)", 0x0003, 0xFFFB, 0xFFF1, 0},
      {"(IS)", 0x0100, 0x0100, 0x7FFF, 1},    {"(ISS2)", 0x0003, 0x0005, 0x001E, 0},
      {"(ISS2)", 0x4000, 0x0002, 0x7FFF, 1},  {"(IU)", 0x00FF, 0x0101, 0xFFFF, 0},
      {"(IU)", 0x0100, 0x0200, 0xFFFF, 1},    {"(FU)", 0xFFFF, 0xFFFF, 0xFFFE, 0},
      {"(TFU)", 0xFFFF, 0x8001, 0x8000, 0},   {"(IH)", 0x1234, 0x0100, 0x0012, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.mode);
    load(std::string("R2.L = (A0 = R0.L * R1.L) ") + c.mode + ";");
    s.r(0) = c.a;
    s.r(1) = c.b;
    run();
    EXPECT_EQ(s.r(2), c.expect);
    EXPECT_EQ(s.astat.v, c.v);
    EXPECT_EQ(s.astat.av0, 0);
  }
}

// --- extraction to registers and pairs (P) --------------------------------------

TEST_F(DspMac, PairExtraction) {
  load("R3 = (A1 = R0.L * R1.L), R2 = (A0 += R0.H * R1.H);");
  s.r(0) = 0x80004000;
  s.r(1) = 0x80000002;
  set_acc(0, 5);
  run();
  EXPECT_EQ(s.r(3), 0x00010000u);
  EXPECT_EQ(s.r(2), 0x7FFFFFFFu);  // 5 + 0x80000000 does not fit
  EXPECT_EQ(acc(0), 0x0080000005ull);
  EXPECT_EQ(s.astat.v, 1);
  EXPECT_EQ(s.astat.av0, 0);
}

TEST_F(DspMac, PairExtractionIntegerAndScaled) {
  load("R0 = A0 (IS); R2 = A0 (ISS2); R3 = A1 (FU);");
  set_acc(0, 0xFFFFFFFFF0ull);  // -16
  set_acc(1, 0x80000000ull);
  run(3);
  EXPECT_EQ(s.r(0), 0xFFFFFFF0u);
  EXPECT_EQ(s.r(2), 0xFFFFFFE0u);
  EXPECT_EQ(s.r(3), 0x80000000u);
  EXPECT_EQ(s.astat.v, 0);
  EXPECT_EQ(s.astat.an, 1);  // bit 31 of the result, even in an unsigned mode
}

// --- dsp32mult --------------------------------------------------------------------

TEST_F(DspMac, MultiplyToHalves) {
  load("R2.H = R0.L * R1.L, R2.L = R0.H * R1.H;");
  s.r(0) = 0x40002000;
  s.r(1) = 0x20004000;
  s.r(2) = 0xFFFFFFFF;
  run();
  EXPECT_EQ(s.r(2), 0x10001000u);
  EXPECT_EQ(s.astat.v, 0);
  EXPECT_EQ(acc(0), 0u);  // the accumulators are not involved
}

TEST_F(DspMac, MultiplyMinusOneSquaredOverflows) {
  load("R2.L = R0.L * R0.L;");
  s.r(0) = 0x8000;
  run();
  EXPECT_EQ(s.r(2), 0x7FFFu);
  EXPECT_EQ(s.astat.v, 1);
  EXPECT_EQ(s.astat.v_copy, 1);
  EXPECT_EQ(s.astat.vs, 1);
}

TEST_F(DspMac, MultiplyClearsVButNotVs) {
  load("R2.L = R0.L * R0.L;");
  s.r(0) = 0x1000;
  s.astat.v = s.astat.v_copy = s.astat.vs = 1;
  run();
  EXPECT_EQ(s.r(2), 0x0200u);
  EXPECT_EQ(s.astat.v, 0);
  EXPECT_EQ(s.astat.v_copy, 0);
  EXPECT_EQ(s.astat.vs, 1);
}

TEST_F(DspMac, MultiplyToRegisterPair) {
  load("R3 = R0.L * R1.L, R2 = R0.H * R1.H (IS);");
  s.r(0) = 0xFFFD0003;
  s.r(1) = 0x00050007;
  run();
  EXPECT_EQ(s.r(3), 21u);
  EXPECT_EQ(s.r(2), 0xFFFFFFF1u);
}

TEST_F(DspMac, MultiplyToRegisterFractionalAndMixed) {
  load("R4 = R0.L * R1.L; R5 = R0.L * R1.L (M); R6 = R0.L * R0.L;");
  s.r(0) = 0xFFFF;
  s.r(1) = 0xFFFF;
  run(3);
  EXPECT_EQ(s.r(4), 2u);
  EXPECT_EQ(s.r(5), 0xFFFF0001u);  // -1 * 65535
  EXPECT_EQ(s.r(6), 2u);
}

TEST_F(DspMac, MultiplyRegisterPairSaturates) {
  load("R0 = R1.L * R1.L;");
  s.r(1) = 0x8000;
  run();
  EXPECT_EQ(s.r(0), 0x7FFFFFFFu);
  EXPECT_EQ(s.astat.v, 1);
}

TEST_F(DspMac, MultiplyUnsignedToRegister) {
  load("R0 = R1.L * R1.L (FU);");
  s.r(1) = 0xFFFF;
  run();
  EXPECT_EQ(s.r(0), 0xFFFE0001u);
  EXPECT_EQ(s.astat.v, 0);
}

// --- illegal forms -------------------------------------------------------------------

TEST_F(DspMac, IllegalForms) {
  struct Case {
    const char* what;
    uint16_t iw0, iw1;
  } cases[] = {
      {"mac: no MAC unit in use", 0xC003, 0x1A00},
      {"mac: W32 with a register destination", 0xC060, 0x2000},
      {"mac: undefined mode 5", 0xC0A3, 0x0000},
      {"mac: P with mode T", 0xC04B, 0x0000},
      {"mac: P with W32 and no destination", 0xC06B, 0x0000},
      {"mult: no destination", 0xC200, 0x0000},
      {"mult: accumulate op", 0xC200, 0x2800},
      {"mult: pair with odd dst", 0xC208, 0x2040},
      {"mult: pair in IU", 0xC388, 0x2000},
      {"mult: W32", 0xC260, 0x2000},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    load_words({c.iw0, c.iw1});
    set_acc(0, 0x1234);
    expect_exception(isa::EXC_UNDEF_INSN);
    EXPECT_EQ(acc(0), 0x1234u);
  }
}

TEST_F(DspMac, MnopDoesNothing) {
  load("MNOP || R1 = [P0] || NOP;");
  s.p(0) = test::AsmMachine::kDataBase;
  m.mem.write_block(test::AsmMachine::kDataBase, "\x78\x56\x34\x12", 4);
  set_acc(0, 0x1234);
  run();
  EXPECT_EQ(s.r(1), 0x12345678u);
  EXPECT_EQ(acc(0), 0x1234u);
  EXPECT_EQ(s.pc, test::AsmMachine::kCodeBase + 8);
  load_words({0xC003, 0x19FF});  // lone MNOP; dst/src bits are don't-care
  run();
  EXPECT_EQ(s.pc, test::AsmMachine::kCodeBase + 4);
}

TEST_F(DspMac, LegalEncodingsOfTheIllegalTable) {
  // Controls for the table above: the same words with the offending field fixed.
  load_words({0xC003, 0x0800});  // A0 += R0.L * R0.L
  s.r(0) = 0x10;
  run();
  EXPECT_EQ(acc(0), 0x200u);
  load_words({0xC208, 0x2080});  // R2 = R0.L * R0.L, pair with even dst 2
  s.r(0) = 0x10;
  run();
  EXPECT_EQ(s.r(2), 0x200u);
}

}  // namespace
