#include "exec.h"

namespace orgsim::isa {

void exec_dsp32shift(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

void exec_dsp32shiftimm(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }

}  // namespace orgsim::isa
