#include "exec.h"

namespace orgsim::isa {

void exec_dsp32mac(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_dsp32mult(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
