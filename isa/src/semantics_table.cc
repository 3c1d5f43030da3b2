#include "exec.h"

namespace orgsim::isa {

namespace {
void exec_Illegal(Cpu& cpu, const Insn&) { cpu.illegal_instruction(); }
}  // namespace

const SemanticFn kSemantics[unsigned(Group::Count)] = {exec_Illegal,
#define ORGSIM_ISA_ENTRY(name) exec_##name,
                                                       ORGSIM_ISA_GROUPS(ORGSIM_ISA_ENTRY)
#undef ORGSIM_ISA_ENTRY
};

namespace {
// A group routine called from the fast engine: a direct jump, no lookup.
template <SemanticFn kRoutine>
void run_group(Cpu& cpu, const FastInsn& x) {
  kRoutine(cpu, x.insn);
}
}  // namespace

const FastFn kGroupFallback[unsigned(Group::Count)] = {run_group<exec_Illegal>,
#define ORGSIM_ISA_FAST_ENTRY(name) run_group<exec_##name>,
                                                       ORGSIM_ISA_GROUPS(ORGSIM_ISA_FAST_ENTRY)
#undef ORGSIM_ISA_FAST_ENTRY
};

}  // namespace orgsim::isa
