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

}  // namespace orgsim::test
