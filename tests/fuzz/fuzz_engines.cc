// libFuzzer target: the input is Blackfin code, run as fuzz_execute runs it
// (both environments, at most 2000 bundles, the cycle model on) under the
// reference and the fast execution engine; a difference in the final state
// (engine_diff.h) is a finding, as are the crashes and sanitizer reports of
// the other targets.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine_diff.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using orgsim::isa::Environment;
  if (size < 2) return 0;
  constexpr unsigned kMaxWords = 0x8000;
  unsigned n = unsigned(size / 2);
  if (n > kMaxWords) n = kMaxWords;
  static uint16_t words[kMaxWords];
  for (unsigned k = 0; k < n; ++k) words[k] = uint16_t(data[2 * k] | data[2 * k + 1] << 8);
  for (const Environment env : {Environment::Virtual, Environment::Operating}) {
    const std::string diff = orgsim::fuzz::compare_engines(words, n, env, 2000);
    if (!diff.empty()) {
      std::fprintf(stderr, "fuzz_engines: %s environment: engines differ: %s\n",
                   env == Environment::Virtual ? "virtual" : "operating", diff.c_str());
      std::abort();
    }
  }
  return 0;
}
