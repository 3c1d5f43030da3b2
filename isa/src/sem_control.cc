#include "exec.h"

namespace orgsim::isa {

void exec_ProgCtrl(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_CaCTRL(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_BRCC(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_UJUMP(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_CALLa(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LoopSetup(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_linkage(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_PushPopReg(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_PushPopMultiple(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_REGMV(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_pseudoDEBUG(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_pseudoOChar(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_pseudodbg_assert(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
