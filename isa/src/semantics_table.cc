#include "exec.h"

namespace orgsim::isa {

namespace {
void exec_Illegal(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }
}  // namespace

const SemanticFn kSemantics[unsigned(Group::Count)] = {
    exec_Illegal,
#define ORGSIM_ISA_ENTRY(name) exec_##name,
    ORGSIM_ISA_GROUPS(ORGSIM_ISA_ENTRY)
#undef ORGSIM_ISA_ENTRY
};

}  // namespace orgsim::isa
