#include <gtest/gtest.h>

#include "asm_harness.h"
#include "orgsim/isa/decode.h"

using namespace orgsim;

TEST(Decode, ClassifiesGroupsOfAssembledInstructions) {
  struct Case {
    const char* text;
    isa::Group group;
  } cases[] = {
      {"nop;", isa::Group::ProgCtrl},       {"r0 = r1 + r2;", isa::Group::COMP3op},
      {"r0 = [p0];", isa::Group::LDST},     {"p0.l = 0x1234;", isa::Group::LDIMMhalf},
      {"call 0x100;", isa::Group::CALLa},   {"r0 <<= 3;", isa::Group::LOGI2op}, {"r0 = r1 << 3;", isa::Group::dsp32shiftimm},
      {"[--sp] = r0;", isa::Group::PushPopReg},
  };
  for (const Case& c : cases) {
    const std::vector<uint8_t> code = test::assemble(c.text);
    ASSERT_GE(code.size(), 2u) << c.text;
    const uint16_t iw0 = uint16_t(code[0] | code[1] << 8);
    const uint16_t iw1 = code.size() >= 4 ? uint16_t(code[2] | code[3] << 8) : 0;
    EXPECT_EQ(isa::classify(iw0, iw1), c.group) << c.text;
  }
}

TEST(Decode, ParallelBundleIsEightBytes) {
  const std::vector<uint8_t> code = test::assemble("r0 = r1 +|+ r2 || r3 = [p0] || nop;");
  ASSERT_EQ(code.size(), 8u);
  uint16_t w[4];
  for (int k = 0; k < 4; ++k) w[k] = uint16_t(code[2 * k] | code[2 * k + 1] << 8);
  const isa::Bundle b = isa::decode_bundle(w, 4);
  EXPECT_TRUE(b.parallel);
  EXPECT_EQ(b.len, 8);
  EXPECT_EQ(b.slot[0].group, isa::Group::dsp32alu);
  EXPECT_EQ(b.slot[1].group, isa::Group::LDST);
  EXPECT_EQ(b.slot[2].group, isa::Group::ProgCtrl);
}
