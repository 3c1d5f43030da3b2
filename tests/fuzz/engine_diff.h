// Differential check of the ISS's two execution engines (docs/fuzzing.md,
// "Engines compared"): the same code run under Engine::Reference and
// Engine::Fast, from the same state, must end in the same state.
#pragma once

#include <cstdint>
#include <string>

#include "orgsim/isa/cpu.h"

namespace orgsim::fuzz {

// Runs `n` halfwords of code for at most `bundles` bundles in `env`, with
// the cycle model on, under each engine (set-up as fuzz_execute's: code in
// SDRAM or L1 instruction memory, event stubs, sane registers), and compares
// registers, event controller, statistics, the cycle model's stall counts,
// the stop reason and the data memory the registers point into. Returns ""
// when the engines agree, else what differs.
std::string compare_engines(const uint16_t* words, unsigned n, isa::Environment env,
                            uint64_t bundles);

}  // namespace orgsim::fuzz
