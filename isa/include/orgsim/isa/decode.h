// Instruction decoding: one declarative table of encoding groups (decode.cc),
// each a mask/match pair on the first (and second) 16-bit word, named after
// the groups of the Blackfin Programming Reference. The decoder only
// classifies; the group's semantic routine reads its named fields (fields.h).
#pragma once

#include <cstdint>

namespace orgsim::isa {

#define ORGSIM_ISA_GROUPS(X) \
  X(ProgCtrl)                \
  X(CaCTRL)                  \
  X(PushPopReg)              \
  X(PushPopMultiple)         \
  X(CCmv)                    \
  X(CCflag)                  \
  X(CC2dreg)                 \
  X(CC2stat)                 \
  X(BRCC)                    \
  X(UJUMP)                   \
  X(REGMV)                   \
  X(ALU2op)                  \
  X(PTR2op)                  \
  X(LOGI2op)                 \
  X(COMP3op)                 \
  X(COMPI2opD)               \
  X(COMPI2opP)               \
  X(LDSTpmod)                \
  X(dagMODim)                \
  X(dagMODik)                \
  X(dspLDST)                 \
  X(LDST)                    \
  X(LDSTiiFP)                \
  X(LDSTii)                  \
  X(LoopSetup)               \
  X(LDIMMhalf)               \
  X(CALLa)                   \
  X(LDSTidxI)                \
  X(linkage)                 \
  X(dsp32mac)                \
  X(dsp32mult)               \
  X(dsp32alu)                \
  X(dsp32shift)              \
  X(dsp32shiftimm)           \
  X(pseudoDEBUG)             \
  X(pseudoOChar)             \
  X(pseudodbg_assert)

enum class Group : uint8_t {
  Illegal,
#define ORGSIM_ISA_ENUM(name) name,
  ORGSIM_ISA_GROUPS(ORGSIM_ISA_ENUM)
#undef ORGSIM_ISA_ENUM
      Count
};

const char* group_name(Group g);

struct Encoding {
  Group group;
  uint16_t mask0, match0;  // on iw0
  uint16_t mask1, match1;  // on iw1 (32-bit groups only)
  bool is32;
};

// One instruction slot of a bundle.
struct Insn {
  uint16_t iw0 = 0, iw1 = 0;
  Group group = Group::Illegal;
  uint8_t len = 2;  // bytes: 2 or 4
};

// What the core issues in one cycle: one instruction, or a 64-bit parallel
// bundle of a 32-bit DSP instruction (or MNOP) and two 16-bit instructions.
struct Bundle {
  Insn slot[3];
  uint8_t count = 1;
  uint8_t len = 2;  // bytes: 2, 4 or 8
  bool parallel = false;
};

// True when iw0 starts a 32-bit instruction.
inline bool is_32bit(uint16_t iw0) {
  return (iw0 & 0xC000) == 0xC000 && (iw0 & 0xFE00) != 0xF800;
}
// True when a 32-bit iw0 has the multi-issue bit set (DSP groups only).
inline bool is_multi_issue(uint16_t iw0) {
  return is_32bit(iw0) && (iw0 & 0x0800) && (iw0 & 0xE800) != 0xE800;
}

Group classify(uint16_t iw0, uint16_t iw1);

// Decodes the bundle at `words` (up to 4 halfwords; `available` says how many
// could be fetched). Structural illegality (e.g. a non-DSP instruction with the
// multi-issue bit) is left to the executor, which raises the exception.
Bundle decode_bundle(const uint16_t* words, unsigned available);

// The encoding table, in match-priority order.
const Encoding* encoding_table(unsigned* count);

}  // namespace orgsim::isa
