#include "orgsim/isa/decode.h"

namespace orgsim::isa {

namespace {

// Match priority is table order, exactly as the Programming Reference's
// opcode map resolves overlaps (e.g. dagMODim before dspLDST before LDST).
constexpr Encoding kEncodings[] = {
    // 16-bit groups: mask/match on iw0 only.
    {Group::ProgCtrl, 0xFF00, 0x0000, 0, 0, false},
    {Group::CaCTRL, 0xFFC0, 0x0240, 0, 0, false},
    {Group::PushPopReg, 0xFF80, 0x0100, 0, 0, false},
    {Group::PushPopMultiple, 0xFE00, 0x0400, 0, 0, false},
    {Group::CCmv, 0xFE00, 0x0600, 0, 0, false},
    {Group::CCflag, 0xF800, 0x0800, 0, 0, false},
    {Group::CC2dreg, 0xFFE0, 0x0200, 0, 0, false},
    {Group::CC2stat, 0xFF00, 0x0300, 0, 0, false},
    {Group::BRCC, 0xF000, 0x1000, 0, 0, false},
    {Group::UJUMP, 0xF000, 0x2000, 0, 0, false},
    {Group::REGMV, 0xF000, 0x3000, 0, 0, false},
    {Group::ALU2op, 0xFC00, 0x4000, 0, 0, false},
    {Group::PTR2op, 0xFE00, 0x4400, 0, 0, false},
    {Group::LOGI2op, 0xF800, 0x4800, 0, 0, false},
    {Group::COMP3op, 0xF000, 0x5000, 0, 0, false},
    {Group::COMPI2opD, 0xF800, 0x6000, 0, 0, false},
    {Group::COMPI2opP, 0xF800, 0x6800, 0, 0, false},
    {Group::LDSTpmod, 0xF000, 0x8000, 0, 0, false},
    {Group::dagMODim, 0xFF60, 0x9E60, 0, 0, false},
    {Group::dagMODik, 0xFFF0, 0x9F60, 0, 0, false},
    {Group::dspLDST, 0xFC00, 0x9C00, 0, 0, false},
    {Group::LDST, 0xF000, 0x9000, 0, 0, false},
    {Group::LDSTiiFP, 0xFC00, 0xB800, 0, 0, false},
    {Group::LDSTii, 0xE000, 0xA000, 0, 0, false},
    {Group::pseudoDEBUG, 0xFF00, 0xF800, 0, 0, false},
    {Group::pseudoOChar, 0xFF00, 0xF900, 0, 0, false},
    // 32-bit groups: mask/match on iw0 and iw1.
    {Group::LoopSetup, 0xFF80, 0xE080, 0x0C00, 0x0000, true},
    {Group::LDIMMhalf, 0xFF00, 0xE100, 0, 0, true},
    {Group::CALLa, 0xFE00, 0xE200, 0, 0, true},
    {Group::LDSTidxI, 0xFC00, 0xE400, 0, 0, true},
    {Group::linkage, 0xFFFE, 0xE800, 0, 0, true},
    {Group::dsp32mac, 0xF600, 0xC000, 0, 0, true},
    {Group::dsp32mult, 0xF600, 0xC200, 0, 0, true},
    {Group::dsp32alu, 0xF7C0, 0xC400, 0, 0, true},
    {Group::dsp32shift, 0xF7E0, 0xC600, 0x01C0, 0x0000, true},
    {Group::dsp32shiftimm, 0xF7E0, 0xC680, 0, 0, true},
    {Group::pseudodbg_assert, 0xFF00, 0xF000, 0, 0, true},
};

constexpr unsigned kEncodingCount = sizeof(kEncodings) / sizeof(kEncodings[0]);

const char* const kGroupNames[] = {
    "Illegal",
#define ORGSIM_ISA_NAME(name) #name,
    ORGSIM_ISA_GROUPS(ORGSIM_ISA_NAME)
#undef ORGSIM_ISA_NAME
};

}  // namespace

const char* group_name(Group g) { return kGroupNames[unsigned(g)]; }

const Encoding* encoding_table(unsigned* count) {
  *count = kEncodingCount;
  return kEncodings;
}

Group classify(uint16_t iw0, uint16_t iw1) {
  const bool wide = is_32bit(iw0);
  for (const Encoding& e : kEncodings) {
    if (e.is32 != wide) continue;
    if ((iw0 & e.mask0) == e.match0 && (iw1 & e.mask1) == e.match1) return e.group;
  }
  return Group::Illegal;
}

namespace {
Insn decode_one(const uint16_t* words, unsigned available) {
  Insn insn;
  insn.iw0 = words[0];
  if (is_32bit(insn.iw0)) {
    insn.len = 4;
    insn.iw1 = available > 1 ? words[1] : 0;
  }
  insn.group = classify(insn.iw0, insn.iw1);
  return insn;
}
}  // namespace

Bundle decode_bundle(const uint16_t* words, unsigned available) {
  Bundle b;
  b.slot[0] = decode_one(words, available);
  b.len = b.slot[0].len;
  if (b.slot[0].len == 4 && is_multi_issue(b.slot[0].iw0) && available >= 4) {
    b.parallel = true;
    b.count = 3;
    b.len = 8;
    b.slot[1] = decode_one(words + 2, 2);
    b.slot[2] = decode_one(words + 3, 1);
  }
  return b;
}

}  // namespace orgsim::isa
