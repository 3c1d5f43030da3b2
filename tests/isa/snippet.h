// Fixture of the instruction tests: a snippet of assembly, run on an
// AsmMachine to the DBGHALT the harness appends, then its registers checked.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "asm_harness.h"

namespace orgsim::test {

// In the virtual environment an exception ends the run as a Fault stop with
// its cause, so a snippet either reaches the end or names its exception.
class Snippet : public ::testing::Test {
 protected:
  static constexpr unsigned kMaxBundles = 3000;

  // Runs `src`; returns the EXCAUSE of the exception it raised, or -1 when it
  // reached the final DBGHALT.
  int execute(const std::string& src) {
    const isa::StopReason r = m.run(src, kMaxBundles);
    if (r == isa::StopReason::Exited) return -1;
    EXPECT_EQ(r, isa::StopReason::Fault) << m.cpu.stop_message();
    fault_pc = m.cpu.fault_pc();
    return m.cpu.fault_excause();
  }
  // Runs `src`, which must execute without an exception.
  void run(const std::string& src) {
    const int cause = execute(src);
    ASSERT_EQ(cause, -1) << "exception 0x" << std::hex << cause << " at 0x" << fault_pc;
  }
  // Runs `src`, which must raise an exception; returns its EXCAUSE.
  int fault(const std::string& src) {
    const int cause = execute(src);
    EXPECT_NE(cause, -1) << "no exception";
    return cause;
  }

  isa::CpuState& s() { return m.cpu.s; }
  uint32_t r(unsigned n) { return s().dpreg[n]; }
  uint32_t p(unsigned n) { return s().dpreg[8 + n]; }
  uint32_t astat() { return s().astat.pack(); }
  // An accumulator's 40 bits.
  uint64_t acc_bits(unsigned n) { return uint64_t(s().acc(n)) & 0xFFFFFFFFFFull; }

  AsmMachine m;
  uint32_t fault_pc = 0;
};

// Loads a 32-bit constant into any register LDIMMhalf can address.
inline std::string li(const std::string& reg, uint32_t v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s.H = 0x%04x; %s.L = 0x%04x;\n", reg.c_str(), v >> 16,
                reg.c_str(), v & 0xFFFF);
  return buf;
}

// A 64-bit bundle "MNOP || a || b" from raw 16-bit encodings.
inline std::string mnop_bundle(uint16_t a, uint16_t b) {
  char buf[80];
  std::snprintf(buf, sizeof buf, ".dw 0xc803, 0x1800, 0x%04x, 0x%04x;\n", a, b);
  return buf;
}

// ASTAT flags as pack() places them; the flags with a copy bit set both.
constexpr uint32_t astat_bit(isa::AstatBit b) { return 1u << b; }
constexpr uint32_t kAZ = astat_bit(isa::ASTAT_AZ), kAN = astat_bit(isa::ASTAT_AN);
constexpr uint32_t kAC0 = astat_bit(isa::ASTAT_AC0) | astat_bit(isa::ASTAT_AC0_COPY);
constexpr uint32_t kAC1 = astat_bit(isa::ASTAT_AC1);
constexpr uint32_t kV = astat_bit(isa::ASTAT_V) | astat_bit(isa::ASTAT_V_COPY);
constexpr uint32_t kVS = astat_bit(isa::ASTAT_VS), kCC = astat_bit(isa::ASTAT_CC);
constexpr uint32_t kAQ = astat_bit(isa::ASTAT_AQ);
constexpr uint32_t kAV0 = astat_bit(isa::ASTAT_AV0), kAV0S = astat_bit(isa::ASTAT_AV0S);
constexpr uint32_t kAV1 = astat_bit(isa::ASTAT_AV1), kAV1S = astat_bit(isa::ASTAT_AV1S);

}  // namespace orgsim::test
