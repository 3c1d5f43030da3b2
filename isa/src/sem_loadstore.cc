#include "exec.h"

namespace orgsim::isa {

void exec_LDSTpmod(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_dagMODim(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_dagMODik(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_dspLDST(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LDST(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LDSTiiFP(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LDSTii(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LDSTidxI(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
