// Helpers of the RTL unit testbenches: a Verilated top with its own
// context, and line coverage written when the testbench ends
// (ORGSIM_RTL_COVERAGE names the file; docs/rtl.md).
#pragma once

#include <cstdlib>
#include <memory>

#include "verilated.h"
#include "verilated_cov.h"

namespace orgsim::rtl_test {

// One context for all benches of a test program, so that coverage adds up.
inline VerilatedContext& context() {
  static VerilatedContext* ctx = [] {
    auto* c = new VerilatedContext;
    c->randReset(0);
    return c;
  }();
  return *ctx;
}

inline void write_coverage() {
  if (const char* file = std::getenv("ORGSIM_RTL_COVERAGE")) context().coveragep()->write(file);
}

}  // namespace orgsim::rtl_test
