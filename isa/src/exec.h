// Internal interface between the bundle executor (cpu.cc) and the semantic
// routines of the encoding groups (sem_*.cc). One routine per group; each
// reads its named fields from the instruction words with field().
#pragma once

#include <cstdint>

#include "orgsim/isa/cpu.h"

namespace orgsim::isa {

// Bits [shift, shift+width) of a 16-bit instruction word.
constexpr unsigned field(uint16_t word, unsigned shift, unsigned width) {
  return (word >> shift) & ((1u << width) - 1);
}
// The same bits, sign-extended.
constexpr int32_t sfield(uint16_t word, unsigned shift, unsigned width) {
  return int32_t(uint32_t(field(word, shift, width)) << (32 - width)) >> (32 - width);
}
constexpr int32_t sext(uint32_t value, unsigned width) {
  return int32_t(value << (32 - width)) >> (32 - width);
}

using SemanticFn = void (*)(Cpu& cpu, const Insn& insn);

#define ORGSIM_ISA_DECLARE(name) void exec_##name(Cpu& cpu, const Insn& insn);
ORGSIM_ISA_GROUPS(ORGSIM_ISA_DECLARE)
#undef ORGSIM_ISA_DECLARE

// Indexed by Group.
extern const SemanticFn kSemantics[unsigned(Group::Count)];

// The group routines behind the fast engine's handler type, indexed by Group.
extern const FastFn kGroupFallback[unsigned(Group::Count)];

// The fast engine's slot at pc (fast_forms.cc): a handler of the form with
// its operands when the form has one and is legal in this slot of the
// bundle, else the group routine behind a direct call.
FastInsn select_fast(const Insn& insn, bool parallel, unsigned slot, uint32_t pc);
// The per-form handlers that live beside their group routine and share its
// helpers (sem_dsp_shift.cc); nullptr when the form has none. direct: the
// bundle has one slot.
FastFn select_dsp32shiftimm_fast(const Insn& insn, bool direct, FastInsn& x);
FastFn select_dsp32mult_fast(const Insn& insn, bool direct, FastInsn& x);  // sem_dsp_mac.cc
FastFn select_dsp32alu_fast(const Insn& insn, bool direct, FastInsn& x);   // sem_dsp_alu.cc
// The dsp32mac encoding of MNOP (no unit in use), which does nothing.
bool is_mnop(const Insn& insn);

}  // namespace orgsim::isa
