#include "exec.h"

namespace orgsim::isa {

void exec_dsp32alu(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
