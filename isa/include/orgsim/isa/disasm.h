// Blackfin disassembler: the text GNU objdump (binutils 2.40) prints for a
// bundle, e.g. "R0 = R1 + R2;", "R0 = R1 +|+ R2 || R3 = [P0] || NOP;",
// "ILLEGAL;". Branch targets are absolute addresses ("JUMP.S 0x100;"), as
// `objdump -d` prints them minus the " <symbol+off>" part.
//
// objdump remembers the values that immediate loads give registers and
// prints them in a comment (`P0.H = 0xffc0;\t\t/* (-64)\tP0=0xffc01234(...) */`);
// a DisasmState carries those values from one call to the next. The overloads
// without a state start from all-zero registers, like a fresh objdump run.
#pragma once

#include <cstdint>
#include <string>

#include "orgsim/isa/decode.h"

namespace orgsim::isa {

struct DisasmState {
  // Indexed by (grp << 3) | reg as in LDIMMhalf: R0-7, P0-5/SP/FP, I0-3/M0-3, B0-3/L0-3.
  uint32_t reg[32] = {};
};

// Text of the bundle at `pc`; words[0..count) are the halfwords from pc on
// (up to 5 are looked at: a 32-bit slot 1 of a parallel bundle pushes slot 2
// one word further). *length_out receives the bytes objdump steps over:
// 2, 4 or 8 (an ILLEGAL instruction or bundle always steps 2). Words that
// are needed but missing give "ILLEGAL;". Never fails on any input.
std::string disassemble(const uint16_t* words, unsigned count, uint32_t pc,
                        unsigned* length_out = nullptr);
std::string disassemble(const uint16_t* words, unsigned count, uint32_t pc, DisasmState& state,
                        unsigned* length_out = nullptr);

// The same for an already decoded bundle (its words are taken from the slots).
std::string disassemble_bundle(const Bundle& bundle, uint32_t pc);

}  // namespace orgsim::isa
