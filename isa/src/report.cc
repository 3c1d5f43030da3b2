#include "orgsim/isa/report.h"

#include <algorithm>
#include <cstdio>

#include "orgsim/isa/disasm.h"

namespace orgsim::isa {

std::string bundle_text(Memory& mem, uint32_t pc, unsigned* length) {
  uint16_t words[5] = {};
  unsigned count = 0;
  while (count < 5 && mem.read_block(pc + 2 * count, &words[count], 2)) ++count;
  std::string text = disassemble(words, count, pc, length);
  char hex[48];
  std::string raw;
  const unsigned n = std::min<unsigned>(*length / 2, count);
  for (unsigned k = 0; k < n; ++k) {
    std::snprintf(hex, sizeof hex, "%s%04x", k ? " " : "", words[k]);
    raw += hex;
  }
  if (n == 0) raw = "(unreadable)";
  return raw + "  " + text;
}

std::string register_dump(const Cpu& cpu) {
  const CpuState& s = cpu.state();
  static const char* const kNames[16] = {"R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7",
                                         "P0", "P1", "P2", "P3", "P4", "P5", "SP", "FP"};
  std::string out;
  char line[160];
  for (unsigned k = 0; k < 16; ++k) {
    std::snprintf(line, sizeof line, "  %-3s %08x%s", kNames[k], s.dpreg[k],
                  k % 4 == 3 ? "\n" : "");
    out += line;
  }
  for (unsigned k = 0; k < 4; ++k) {
    std::snprintf(line, sizeof line, "  I%u  %08x  M%u  %08x  B%u  %08x  L%u  %08x\n", k, s.i[k], k,
                  s.m[k], k, s.b[k], k, s.l[k]);
    out += line;
  }
  std::snprintf(line, sizeof line, "  A0  %02x%08x  A1  %02x%08x  ASTAT %08x  RETS %08x\n",
                s.ax[0] & 0xFF, s.aw[0], s.ax[1] & 0xFF, s.aw[1], s.astat.pack(), s.rets);
  out += line;
  std::snprintf(line, sizeof line, "  LC0 %08x  LT0 %08x  LB0 %08x  LC1 %08x  LT1 %08x  LB1 %08x\n",
                s.lc[0], s.lt[0], s.lb[0], s.lc[1], s.lt[1], s.lb[1]);
  out += line;
  std::snprintf(line, sizeof line, "  RETI %08x  RETX %08x  RETN %08x  RETE %08x  USP %08x\n",
                s.reti, s.retx, s.retn, s.rete, s.usp);
  out += line;
  std::snprintf(line, sizeof line,
                "  SEQSTAT %08x  SYSCFG %08x  IPEND %04x  IMASK %04x  ILAT %04x\n", s.seqstat,
                s.syscfg, cpu.ipend, cpu.imask, cpu.ilat);
  out += line;
  return out;
}

int fault_exit_code(uint8_t excause) {
  if (excause < 0x10 || excause == EXC_SINGLE_STEP) return kExitTrap;
  switch (excause) {
    case EXC_UNDEF_INSN:
    case EXC_ILLEGAL_COMBINATION: return kExitIllegal;
    case EXC_UNRECOVERABLE: return kExitDoubleFault;
    case EXC_DATA_MISALIGNED:
    case EXC_INSN_MISALIGNED: return kExitMisaligned;
    default: return kExitAccess;
  }
}

}  // namespace orgsim::isa
