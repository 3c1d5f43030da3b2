// Test harness: assembles Blackfin source with the project's bfin-elf-as,
// loads it into a Cpu with RAM and runs it until a stop.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orgsim/isa/cpu.h"

namespace orgsim::test {

// Path of a bfin-elf tool in the toolchain prefix (ORGSIM_TOOLCHAIN_DIR).
std::string bfin_tool(const std::string& name);

// Assembles `source` (linked at `base`) and returns the raw bytes of .text.
std::vector<uint8_t> assemble(const std::string& source, uint32_t base = 0xFFA00000);

struct AsmMachine {
  static constexpr uint32_t kCodeBase = 0xFFA00000;   // L1 instruction SRAM
  static constexpr uint32_t kDataBase = 0xFF800000;   // L1 data bank A
  static constexpr uint32_t kSdramSize = 0x01000000;  // 16 MB at 0

  AsmMachine();
  // Assembles and loads `source`, resets the core to its start, appends an
  // exit (DBGHALT) and runs it; returns the stop reason.
  isa::StopReason run(const std::string& source, uint64_t max_bundles = 1000000);

  isa::Memory mem;
  isa::Cpu cpu{mem};
  std::string console;
};

// Operating-environment start-up: EVT15 -> `main`, EVT3 (exceptions) ->
// `evx`, any `extra_vectors` lines (R0 and P5 = EVT0 free to use), IMASK
// all set, then RTI from reset into IVG15 (supervisor) at `main`. The
// program supplies the labels.
inline std::string supervisor_boot(const std::string& extra_vectors = "") {
  return R"(
    P5.L = 0x2000; P5.H = 0xffe0;    // EVT0
    R0.L = main; R0.H = main;
    [P5 + 60] = R0;                  // EVT15
    R0.L = evx; R0.H = evx;
    [P5 + 12] = R0;                  // EVT3
)" + extra_vectors +
         R"(
    P4.L = 0x2104; P4.H = 0xffe0;
    R0 = -1;
    [P4] = R0;                       // IMASK: everything
    RAISE 15;
    R0.L = main; R0.H = main;
    RETI = R0;
    RTI;
)";
}

}  // namespace orgsim::test
