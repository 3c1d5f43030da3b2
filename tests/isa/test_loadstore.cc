// Loads, stores and DAG updates: LDST, LDSTii, LDSTiiFP, LDSTidxI, LDSTpmod,
// dspLDST, dagMODim and dagMODik, including circular buffers, the deferred
// register writes and the parallel-slot rules. Expected values are worked
// out by hand from the Programming Reference and the GNU simulator.
#include <gtest/gtest.h>

#include <string>

#include "snippet.h"

using namespace orgsim;
using namespace orgsim::test;

namespace {

constexpr uint32_t D = test::AsmMachine::kDataBase;

class LoadStore : public Snippet {
 protected:
  void SetUp() override {
    Snippet::SetUp();
    // D+0: 0x89ABCDEF, D+4: 0x8001F0F0, D+8: 0x01234567, D+12: 0x7FFF0080
    const uint32_t words[] = {0x89ABCDEF, 0x8001F0F0, 0x01234567, 0x7FFF0080};
    m.mem.write_block(D, words, sizeof words);
  }
  uint32_t word(uint32_t addr) {
    uint32_t v = 0;
    m.mem.read(addr, v);
    return v;
  }
};

// --- LDST ----------------------------------------------------------------------------

TEST_F(LoadStore, LoadSizesAndExtensions) {
  run(li("P0", D + 4) +
      "R0 = [P0];\n R1 = W[P0] (Z);\n R2 = W[P0] (X);\n R3 = B[P0] (Z);\n"
      "R4 = B[P0] (X);\n P1 = [P0];\n" +
      li("P2", D + 6) + "R5 = W[P2] (X);\n R6 = B[P2] (X);\n");
  EXPECT_EQ(r(0), 0x8001F0F0u);
  EXPECT_EQ(r(1), 0xF0F0u);
  EXPECT_EQ(r(2), 0xFFFFF0F0u);
  EXPECT_EQ(r(3), 0xF0u);
  EXPECT_EQ(r(4), 0xFFFFFFF0u);
  EXPECT_EQ(p(1), 0x8001F0F0u);
  EXPECT_EQ(r(5), 0xFFFF8001u);
  EXPECT_EQ(r(6), 0x01u);
  EXPECT_EQ(astat(), 0u);  // loads leave the flags alone
}

TEST_F(LoadStore, PostModifyBySize) {
  run(li("P0", D) + li("P1", D + 8) + li("P2", D + 12) +
      "R0 = [P0++];\n R1 = W[P1--] (Z);\n R2 = B[P2++] (X);\n R3 = [P0--];\n" + li("P4", D + 8) +
      "P3 = [P4--];\n");
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(r(1), 0x4567u);
  EXPECT_EQ(r(2), 0xFFFFFF80u);
  EXPECT_EQ(r(3), 0x8001F0F0u);  // from D+4, after the first increment
  EXPECT_EQ(p(0), D);
  EXPECT_EQ(p(1), D + 6);
  EXPECT_EQ(p(2), D + 13);
  EXPECT_EQ(p(3), 0x01234567u);
  EXPECT_EQ(p(4), D + 4);
}

TEST_F(LoadStore, PostIncrementChains) {
  run(li("P0", D + 4) + "R0 = [P0++];\n P1 = [P0++];\n");
  EXPECT_EQ(r(0), 0x8001F0F0u);
  EXPECT_EQ(p(1), 0x01234567u);
  EXPECT_EQ(p(0), D + 12);
}

TEST_F(LoadStore, LoadIntoThePostModifiedPointerIsIllegal) {
  EXPECT_EQ(fault(li("P0", D) + ".dw 0x9040;\n"), isa::EXC_ILLEGAL_COMBINATION);  // P0 = [P0++]
  EXPECT_EQ(fault(li("P0", D) + ".dw 0x90c0;\n"), isa::EXC_ILLEGAL_COMBINATION);  // P0 = [P0--]
  EXPECT_EQ(p(0), D);
  run(li("P0", D + 8) + ".dw 0x9140;\n");  // P0 = [P0]: fine
  EXPECT_EQ(p(0), 0x01234567u);
  EXPECT_EQ(fault(".dw 0x9180;\n"), isa::EXC_UNDEF_INSN);  // aop 3
  EXPECT_EQ(fault(".dw 0x9640;\n"), isa::EXC_UNDEF_INSN);  // W[P] = R (X)
  EXPECT_EQ(fault(".dw 0x9c60;\n"), isa::EXC_UNDEF_INSN);  // dspLDST m = 3
}

TEST_F(LoadStore, Stores) {
  run(li("P0", D) + li("R0", 0x11223344) + li("P1", 0xCAFEF00D) +
      "[P0++] = R0;\n W[P0++] = R0;\n B[P0++] = R0;\n B[P0--] = R0;\n" + li("P2", D + 12) +
      "[P2] = P1;\n");
  EXPECT_EQ(word(D), 0x11223344u);
  EXPECT_EQ(word(D + 4), 0x44443344u);  // W at D+4, B at D+6, B at D+7
  EXPECT_EQ(p(0), D + 6);
  EXPECT_EQ(word(D + 12), 0xCAFEF00Du);
}

TEST_F(LoadStore, MisalignedAccessesFault) {
  EXPECT_EQ(fault(li("P0", D + 2) + "R0 = [P0++];\n"), isa::EXC_DATA_MISALIGNED);
  EXPECT_EQ(p(0), D + 2);  // nothing of the faulting bundle is committed
  EXPECT_EQ(fault(li("P0", D + 1) + "R0 = W[P0] (Z);\n"), isa::EXC_DATA_MISALIGNED);
  EXPECT_EQ(fault(li("P0", D + 3) + "W[P0] = R0;\n"), isa::EXC_DATA_MISALIGNED);
  EXPECT_EQ(fault(li("P0", D + 2) + "R0 = [P0 + 4];\n"), isa::EXC_DATA_MISALIGNED);
  EXPECT_EQ(fault(li("I0", D + 2) + "R0 = [I0++];\n"), isa::EXC_DATA_MISALIGNED);
  EXPECT_EQ(s().i[0], D + 2);
  run(li("P0", D + 1) + "R0 = B[P0] (Z);\n");
  EXPECT_EQ(r(0), 0xCDu);
}

// --- LDSTii / LDSTiiFP / LDSTidxI ------------------------------------------------------

TEST_F(LoadStore, PointerPlusSmallOffset) {
  run(li("P0", D) + li("R7", 0xA5A5A5A5) +
      "R0 = [P0 + 12];\n R1 = W[P0 + 6] (X);\n"
      "R2 = W[P0 + 4] (Z);\n P1 = [P0 + 8];\n [P0 + 60] = R7;\n W[P0 + 30] = R7;\n"
      "[P0 + 56] = P0;\n");
  EXPECT_EQ(r(0), 0x7FFF0080u);
  EXPECT_EQ(r(1), 0xFFFF8001u);
  EXPECT_EQ(r(2), 0xF0F0u);
  EXPECT_EQ(p(1), 0x01234567u);
  EXPECT_EQ(word(D + 60), 0xA5A5A5A5u);
  EXPECT_EQ(word(D + 28), 0xA5A50000u);
  EXPECT_EQ(word(D + 56), D);
}

TEST_F(LoadStore, FramePointerNegativeOffset) {
  run(li("FP", D + 0x80) +
      "R0 = [FP - 128];\n P2 = [FP - 124];\n R1 = [FP - 4];\n"
      "[FP - 8] = R0;\n [FP - 12] = P2;\n");
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(p(2), 0x8001F0F0u);
  EXPECT_EQ(r(1), 0u);
  EXPECT_EQ(word(D + 0x78), 0x89ABCDEFu);
  EXPECT_EQ(word(D + 0x74), 0x8001F0F0u);
}

TEST_F(LoadStore, PointerPlusImm16) {
  run(li("P0", D + 0x1008) + li("R7", 0x5A5A1234) +
      "R0 = [P0 + -0x1008];\n R1 = W[P0 + -0x1004] (X);\n R2 = B[P0 + -0x1005] (X);\n"
      "R3 = B[P0 + -0x1005] (Z);\n P1 = [P0 + -0x1000];\n R4 = W[P0 + -0x1000] (Z);\n"
      "[P0 + 0x100] = R7;\n W[P0 + 0x102] = R7;\n B[P0 + 0x107] = R7;\n [P0 + 0x108] = P1;\n");
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(r(1), 0xFFFFF0F0u);
  EXPECT_EQ(r(2), 0xFFFFFF89u);
  EXPECT_EQ(r(3), 0x89u);
  EXPECT_EQ(p(1), 0x01234567u);
  EXPECT_EQ(r(4), 0x4567u);
  EXPECT_EQ(word(D + 0x1108), 0x12341234u);  // W at +0x10A over the word's high half
  EXPECT_EQ(word(D + 0x110C), 0x34000000u);
  EXPECT_EQ(word(D + 0x1110), 0x01234567u);
  EXPECT_EQ(fault(".dw 0xe4c0, 0;\n"), isa::EXC_UNDEF_INSN);  // sz = 3
  EXPECT_EQ(fault(".dw 0xe740, 0;\n"), isa::EXC_UNDEF_INSN);  // W[P] = R (X)
}

// --- LDSTpmod ---------------------------------------------------------------------------

TEST_F(LoadStore, PointerPostModifyByPointer) {
  run(li("P0", D) + li("P1", 8) + li("R1", 0xFFFFFFFF) + li("R2", 0xFFFFFFFF) +
      "R0 = [P0 ++ P1];\n R1.L = W[P0 ++ P1];\n R2.H = W[P0];\n R3 = W[P0 ++ P1] (X);\n");
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(r(1), 0xFFFF4567u);
  EXPECT_EQ(r(2), 0x0000FFFFu);  // W[D+16]: zero
  EXPECT_EQ(p(0), D + 24);
}

TEST_F(LoadStore, PointerPostModifyForms) {
  run(li("P0", D + 8) + li("P1", -4) +
      "R0 = [P0 ++ P0];\n R1 = W[P0 ++ P1] (Z);\n"
      "R2 = W[P0 ++ P1] (X);\n R3.H = W[P0];\n R3.L = W[P0];\n");
  EXPECT_EQ(r(0), 0x01234567u);  // P0 ++ P0 is the plain [P0] form
  EXPECT_EQ(r(1), 0x4567u);
  EXPECT_EQ(r(2), 0xFFFFF0F0u);
  EXPECT_EQ(r(3), 0xCDEFCDEFu);
  EXPECT_EQ(p(0), D);
  run(li("P0", D) + li("P1", 2) + li("R3", 0xAABBCCDD) +
      "[P0 ++ P1] = R3;\n W[P0 ++ P1] = R3.L;\n W[P0 ++ P1] = R3.H;\n W[P0] = R3.L;\n");
  EXPECT_EQ(word(D), 0xCCDDCCDDu);
  EXPECT_EQ(word(D + 4), 0xCCDDAABBu);
  EXPECT_EQ(p(0), D + 6);
}

// --- dspLDST and the DAG modifies ---------------------------------------------------

TEST_F(LoadStore, IndexLoadsWrapInTheCircularBuffer) {
  run(li("I0", D) + li("B0", D) + li("L0", 8) + "R0 = [I0++];\n R1 = [I0++];\n R2 = [I0++];\n");
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(r(1), 0x8001F0F0u);
  EXPECT_EQ(r(2), 0x89ABCDEFu);
  EXPECT_EQ(s().i[0], D + 4);
  run(li("I1", D + 2) + li("B1", D) + li("L1", 6) + li("R1", 0x11111111) + li("R2", 0x22222222) +
      "R1.L = W[I1--];\n R2.H = W[I1--];\n R3.L = W[I1];\n");
  EXPECT_EQ(r(1), 0x111189ABu);
  EXPECT_EQ(r(2), 0xCDEF2222u);  // D+2 -> D -> D+4 (wrapped)
  EXPECT_EQ(r(3), 0xF0F0u);
  EXPECT_EQ(s().i[1], D + 4);
}

TEST_F(LoadStore, IndexStoresAndModifyRegister) {
  run(li("I3", D + 8) + li("M3", -8) + li("R4", 0x55667788) + li("I2", D + 12) +
      "[I3 ++ M3] = R4;\n W[I3++] = R4.H;\n W[I3--] = R4.L;\n R5 = [I3 ++ M3];\n"
      "[I2] = R5;\n W[I2] = R4.L;\n");
  EXPECT_EQ(word(D + 8), 0x55667788u);
  EXPECT_EQ(word(D), 0x77885566u);
  EXPECT_EQ(r(5), 0x77885566u);
  EXPECT_EQ(s().i[3], D - 8);
  EXPECT_EQ(word(D + 12), 0x77887788u);
}

TEST_F(LoadStore, DagModifyWithCircularBuffer) {
  run(li("B0", D) + li("L0", 16) + li("I0", D + 12) + li("M0", 8) + "I0 += M0;\n" + li("B1", D) +
      li("L1", 16) + li("I1", D + 4) + li("M1", 8) + "I1 -= M1;\n" + li("B2", D) + li("L2", 16) +
      li("I2", D + 8) + li("M2", -12) + "I2 += M2;\n" + li("B3", D) + li("L3", 16) +
      li("I3", D + 8) + li("M3", -12) + "I3 -= M3;\n");
  EXPECT_EQ(s().i[0], D + 4);
  EXPECT_EQ(s().i[1], D + 12);
  EXPECT_EQ(s().i[2], D + 12);
  EXPECT_EQ(s().i[3], D + 4);
}

TEST_F(LoadStore, DagModifyByConstants) {
  run(li("B0", D) + li("L0", 6) + li("I0", D + 4) +
      "I0 += 2;\n I1 = 2 (Z);\n I1 -= 4;\n"
      "I2 += 4;\n" +
      li("B3", D) + li("L3", 6) + li("I3", D) + "I3 -= 2;\n");
  EXPECT_EQ(s().i[0], D);
  EXPECT_EQ(s().i[1], 0xFFFFFFFEu);  // L1 = 0: plain arithmetic
  EXPECT_EQ(s().i[2], 4u);
  EXPECT_EQ(s().i[3], D + 4);
}

TEST_F(LoadStore, DagModifyEdgeCasesFollowTheHardware) {
  // I -= M with M = 0 and I below the buffer still adds L.
  run(li("B0", D) + li("L0", 16) + li("I0", D - 4) + "I0 -= M0;\n");
  EXPECT_EQ(s().i[0], D + 12);
  // A buffer across the top of the address space: B + L carries out of 32
  // bits, I + M does not, and the 32-bit compare I + M < B + L makes the
  // DAG subtract L (plain 64-bit arithmetic would leave I + M = 0x14).
  run(li("B1", 0xFFFFFF00) + li("L1", 0x200) + li("I1", 0x10) + "I1 += 4;\n");
  EXPECT_EQ(s().i[1], 0xFFFFFE14u);
}

TEST_F(LoadStore, BitReversedIndexModify) {
  run(li("M0", 8) + "I0 += M0 (BREV);\n I1 = 8 (Z);\n I1 += M0 (BREV);\n" + li("L0", 4) +
      li("B2", D) + li("L2", 4) + li("I2", D) + li("M2", 8) + "I2 += M2 (BREV);\n");
  EXPECT_EQ(s().i[0], 8u);
  EXPECT_EQ(s().i[1], 4u);
  EXPECT_EQ(s().i[2], D + 8);                              // no circular wrap with BREV
  EXPECT_EQ(fault(".dw 0x9ef0;\n"), isa::EXC_UNDEF_INSN);  // I -= M (BREV)
}

// --- parallel issue ---------------------------------------------------------------------

// MNOP and DISALGNEXCPT are implemented: a fault fails these tests, it does
// not skip them.
class LoadStoreParallel : public LoadStore {};

TEST_F(LoadStoreParallel, TwoLoadsInOneBundle) {
  run(li("P0", D) + li("I0", D + 8) +
      "MNOP || R0 = [P0++] || R1 = [I0++];\n"
      // MNOP || R2 = [I0++] || R3 = [I0++] (the assembler refuses the I0 conflict)
      + mnop_bundle(0x9c02, 0x9c03));
  EXPECT_EQ(r(0), 0x89ABCDEFu);
  EXPECT_EQ(r(1), 0x01234567u);
  // Both slots read the I0 of before the bundle.
  EXPECT_EQ(r(2), 0x7FFF0080u);
  EXPECT_EQ(r(3), 0x7FFF0080u);
  EXPECT_EQ(p(0), D + 4);
  EXPECT_EQ(s().i[0], D + 16);
}

TEST_F(LoadStoreParallel, SlotRules) {
  const std::string setup = li("P0", D) + li("FP", D + 0x80) + li("I0", D) + li("I1", D);
  const uint16_t second = 0x9c09;  // R1 = [I1++]
  // First 16-bit slot: every load/store form and the DAG modifies.
  for (uint16_t insn : {0x9000, 0x8000, 0xa000, 0xb800, 0x9e60, 0x9f60, 0x9c00}) {
    EXPECT_EQ(execute(setup + mnop_bundle(insn, second)), -1) << std::hex << insn;
  }
  // Second slot: only the I-register loads and stores.
  for (uint16_t insn : {0x9000, 0x8000, 0xa000, 0xb800, 0x9e60, 0x9f60}) {
    EXPECT_EQ(fault(setup + mnop_bundle(second, insn)), isa::EXC_ILLEGAL_COMBINATION)
        << std::hex << insn;
  }
  EXPECT_EQ(execute(setup + mnop_bundle(second, 0x9e08)), -1);  // [I1++] = R0
}

TEST_F(LoadStoreParallel, DisalignexcptMasksTheIndexAddress) {
  run(li("I0", D + 6) + "DISALGNEXCPT || R0 = [I0++] || R1.L = W[I0];\n");
  EXPECT_EQ(r(0), 0x8001F0F0u);
  EXPECT_EQ(r(1), 0x8001u);
  EXPECT_EQ(s().i[0], D + 10);
  EXPECT_EQ(fault(li("I0", D + 6) + "MNOP || R0 = [I0] || NOP;\n"), isa::EXC_DATA_MISALIGNED);
}

}  // namespace
