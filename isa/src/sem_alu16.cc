#include "exec.h"

namespace orgsim::isa {

void exec_CCmv(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_CCflag(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_CC2dreg(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_CC2stat(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_ALU2op(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_PTR2op(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LOGI2op(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_COMP3op(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_COMPI2opD(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_COMPI2opP(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_LDIMMhalf(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
