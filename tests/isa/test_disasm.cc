#include <gtest/gtest.h>

#include <random>

#include "asm_harness.h"
#include "orgsim/isa/decode.h"
#include "orgsim/isa/disasm.h"

using namespace orgsim;

namespace {

constexpr uint32_t kBase = 0xFFA00000;

std::vector<uint16_t> words_of(const std::vector<uint8_t>& code) {
  std::vector<uint16_t> w;
  for (size_t k = 0; k + 1 < code.size(); k += 2) w.push_back(uint16_t(code[k] | code[k + 1] << 8));
  return w;
}

// Disassembles assembled `source` instruction by instruction.
std::vector<std::string> listing(const std::string& source) {
  const std::vector<uint16_t> w = words_of(test::assemble(source, kBase));
  std::vector<std::string> lines;
  isa::DisasmState state;
  for (unsigned at = 0; at < w.size();) {
    unsigned len = 0;
    lines.push_back(isa::disassemble(&w[at], unsigned(w.size() - at), kBase + 2 * at, state, &len));
    at += len / 2;
  }
  return lines;
}

std::string one(std::initializer_list<uint16_t> words, unsigned* len = nullptr,
                uint32_t pc = kBase) {
  return isa::disassemble(words.begin(), unsigned(words.size()), pc, len);
}

}  // namespace

TEST(Disasm, PrintsObjdumpSyntaxOfAssembledInstructions) {
  const std::vector<std::string> expected = {
      "R0 = R1 + R2;",
      "R3 = [P0++];",
      "W[P1 + 0x6] = R2;",
      "R0 = B[P2 + -0x1] (X);",
      "R7 = [FP -0x8];",
      "CC = R0 < R1 (IU);",
      "IF !CC P0 = R4;",
      "R1.H = R2.L * R3.H (IS);",
      "A1 += R0.H * R1.L (M), A0 = R0.L * R1.L (FU);",
      "R0 = R1 +|+ R2 (SCO);",
      "R4.L = R5 (RND);",
      "R2 = R3 << 0x5;",
      "R2 = R3 >>> 0x4 (V);",
      "A0 = A0 >> 0x8;",
      "R5 = EXTRACT (R6, R7.L) (Z);",
      "[--SP] = (R7:4, P5:3);",
      "RETX = USP;",
      "CC |= AV0;",
      "RAISE 0xf;",
      "OUTC 0x41;",
      "DBGA (R0.L, 0x1234);",
      "NOP;",  // .text padding
  };
  EXPECT_EQ(listing("r0 = r1 + r2; r3 = [p0++]; w[p1 + 6] = r2; r0 = b[p2 + -1] (x);"
                    "r7 = [fp - 8]; cc = r0 < r1 (iu); if !cc p0 = r4;"
                    "r1.h = r2.l * r3.h (is); a1 += r0.h * r1.l (m), a0 = r0.l * r1.l (fu);"
                    "r0 = r1 +|+ r2 (sco); r4.l = r5 (rnd); r2 = r3 << 5; r2 = r3 >>> 4 (v);"
                    "a0 = a0 >> 8; r5 = extract (r6, r7.l) (z); [--sp] = (r7:4, p5:3);"
                    "retx = usp; cc |= av0; raise 15; outc 0x41; dbga (r0.l, 0x1234);"),
            expected);
}

TEST(Disasm, PcRelativeTargetsAreAbsolute) {
  EXPECT_EQ(listing("1: jump.s 1b; if cc jump 1b (bp); call 1b; lsetup (2f, 3f) lc1 = p2;"
                    "2: nop; 3: nop;"),
            (std::vector<std::string>{"JUMP.S 0xffa00000;", "IF CC JUMP 0xffa00000 (BP);",
                                      "CALL 0xffa00000;",
                                      "LSETUP(0xffa0000c, 0xffa0000e) LC1 = P2;", "NOP;", "NOP;"}));
}

TEST(Disasm, CommentsTrackImmediateLoadsAcrossInstructions) {
  EXPECT_EQ(listing("p0.l = 0x1234; p0.h = 0xffc0; r0 = -3 (x); r1 += 5; link 12;"
                    "cc = bittst (r0, 3); i0 += 4;"),
            (std::vector<std::string>{
                "P0.L = 0x1234;\t\t/* (4660)\tP0=0x1234 */",
                "P0.H = 0xffc0;\t\t/* (-64)\tP0=0xffc01234(-4189644) */",
                "R0 = -0x3 (X);\t\t/*\t\tR0=0xfffffffd( -3) */",
                "R1 += 0x5;\t\t/* (  5) */",
                "LINK 0xc;\t\t/* (12) */",
                "CC = BITTST (R0, 0x3);\t\t/* bit  3 */",
                "I0 += 0x4;\t\t/* (  4) */",
            }));
}

TEST(Disasm, ParallelBundlesMnopAndIllegal) {
  unsigned len = 0;
  // r0 = r1 +|+ r2 || r3 = [p0] || nop;
  EXPECT_EQ(one({0xCC00, 0x000A, 0x9103, 0x0000}, &len), "R0 = R1 +|+ R2 || R3 = [P0] || NOP;");
  EXPECT_EQ(len, 8u);
  EXPECT_EQ(one({0xC803, 0x1800, 0x9103, 0x0000}, &len), "MNOP || R3 = [P0] || NOP;");
  EXPECT_EQ(len, 8u);
  EXPECT_EQ(one({0xC003, 0x1800}, &len), "MNOP;");
  EXPECT_EQ(len, 4u);
  // A jump may not sit in a bundle: objdump marks the bundle and steps 2 bytes.
  EXPECT_EQ(one({0xCC00, 0x000A, 0x2000, 0x0000}, &len),
            "R0 = R1 +|+ R2 || ILLEGAL || NOP;\t\t/* ILLEGAL PARALLEL INSTRUCTION */");
  EXPECT_EQ(len, 2u);
  EXPECT_EQ(one({0x0001}, &len), "ILLEGAL;");
  EXPECT_EQ(len, 2u);
  EXPECT_EQ(one({0xC003, 0x1801}, &len), "ILLEGAL;");  // dsp32mac doing nothing
  EXPECT_EQ(len, 2u);
  EXPECT_EQ(one({0xE100}, &len), "ILLEGAL;");  // second word missing
  EXPECT_EQ(len, 2u);
  EXPECT_EQ(one({}, &len), "ILLEGAL;");
}

TEST(Disasm, RegisterNamesOfAllGroups) {
  EXPECT_EQ(one({0xF828}), "DBG ...... Illegal register .......;");  // DBG of reserved reg
  EXPECT_EQ(one({0x0303}), "CC = V_COPY;");
  EXPECT_EQ(one({0x0384}), "ASTAT[4 /* unused bit */] = CC;");
  EXPECT_EQ(one({0x3800}), "A0.X = R0;");
  EXPECT_EQ(one({0x3FC7}), "USP = EMUDAT;");
  // dsp32shift with iw0 bits 5-6 set: the core decoder calls it illegal, objdump does not.
  EXPECT_EQ(one({0xC660, 0x0000}), "R0.L = ASHIFT R0.L BY R0.L;");
}

TEST(Disasm, BundleOverloadMatchesWordOverload) {
  const uint16_t w[4] = {0xCC00, 0x000A, 0x9103, 0x0000};
  const isa::Bundle b = isa::decode_bundle(w, 4);
  EXPECT_EQ(isa::disassemble_bundle(b, kBase), "R0 = R1 +|+ R2 || R3 = [P0] || NOP;");
  const uint16_t j[1] = {0x2FFC};
  EXPECT_EQ(isa::disassemble_bundle(isa::decode_bundle(j, 1), 0x1000), "JUMP.S 0xff8;");
}

TEST(Disasm, NeverFailsOnRandomWords) {
  std::mt19937 rng(42);
  isa::DisasmState state;
  for (int k = 0; k < 300000; ++k) {
    uint16_t w[5];
    for (uint16_t& x : w) x = uint16_t(rng());
    const unsigned count = rng() % 6;
    unsigned len = 0;
    const std::string text = isa::disassemble(w, count, rng(), state, &len);
    ASSERT_TRUE(len == 2 || len == 4 || len == 8) << len;
    ASSERT_LE(len, 2 * std::max(count, 1u));
    ASSERT_FALSE(text.empty());
    ASSERT_TRUE(text.back() == ';' || text.compare(text.size() - 2, 2, "*/") == 0) << text;
  }
}
