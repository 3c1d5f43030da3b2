// Text for fault reports: the bundle at a PC (raw halfwords and
// disassembly) and the register dump, shared by orgsim-run and the
// platform so that a fault reads the same wherever it happens.
#pragma once

#include <cstdint>
#include <string>

#include "orgsim/isa/cpu.h"
#include "orgsim/isa/memory.h"

namespace orgsim::isa {

// "0018 e3ff ...  R0 = R1 + R2;" ; *length gets the bundle's size in bytes.
std::string bundle_text(Memory& mem, uint32_t pc, unsigned* length);
// Every register, a few per line, each line indented by two spaces.
std::string register_dump(const Cpu& cpu);

// Exit statuses of runs that end other than by the program's exit, shared
// by orgsim-run and `orgsim run` (docs/isa.md).
constexpr int kExitUsage = 125, kExitLoad = 126, kExitIdle = 131, kExitIllegal = 132,
              kExitTrap = 133, kExitDoubleFault = 134, kExitMisaligned = 135, kExitAccess = 139,
              kExitRunaway = 152;
// The exit status for an unhandled exception with this EXCAUSE.
int fault_exit_code(uint8_t excause);

}  // namespace orgsim::isa
