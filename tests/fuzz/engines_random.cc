// Random Blackfin code under both execution engines (docs/fuzzing.md,
// "Engines compared"): programs of encodings drawn from the decoder's own
// table with random fields, 32-bit instructions, parallel bundles and raw
// halfwords, each run in both environments under Engine::Reference and
// Engine::Fast; any difference in the final state is a failure.
//
//   isa_engines_random [--programs N] [--seed S] [--bundles B]
//
// Exit status: 0 when every program agreed, 1 on the first difference (the
// program is printed as halfwords), 125 for a bad command line.
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine_diff.h"
#include "orgsim/isa/decode.h"

namespace {

using namespace orgsim::isa;

struct Rng {
  uint64_t x;
  uint64_t next() {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  }
  uint16_t half() { return uint16_t(next() >> 24); }
  unsigned below(unsigned n) { return unsigned((next() >> 33) % n); }
};

bool is_dsp32(Group g) {
  return g == Group::dsp32mac || g == Group::dsp32mult || g == Group::dsp32alu ||
         g == Group::dsp32shift || g == Group::dsp32shiftimm;
}

void generate(Rng& rng, std::vector<uint16_t>& code, unsigned halfwords) {
  unsigned count = 0;
  const Encoding* table = encoding_table(&count);
  std::vector<const Encoding*> short_forms, long_forms, dsp_forms;
  for (unsigned k = 0; k < count; ++k) {
    (table[k].is32 ? long_forms : short_forms).push_back(&table[k]);
    if (is_dsp32(table[k].group)) dsp_forms.push_back(&table[k]);
  }
  auto draw16 = [&](const Encoding* e) { return uint16_t(e->match0 | (rng.half() & ~e->mask0)); };
  auto draw_second = [&](const Encoding* e) {
    return uint16_t(e->match1 | (rng.half() & ~e->mask1));
  };
  code.clear();
  while (code.size() + 4 <= halfwords) {
    const unsigned kind = rng.below(10);
    if (kind < 6) {
      code.push_back(draw16(short_forms[rng.below(unsigned(short_forms.size()))]));
    } else if (kind < 8) {
      const Encoding* e = long_forms[rng.below(unsigned(long_forms.size()))];
      code.push_back(draw16(e));
      code.push_back(draw_second(e));
    } else if (kind < 9) {
      // A parallel bundle: a DSP instruction with the multi-issue bit and
      // two 16-bit slots (loads, stores and anything else the table has).
      const Encoding* e = dsp_forms[rng.below(unsigned(dsp_forms.size()))];
      code.push_back(uint16_t(draw16(e) | 0x0800));
      code.push_back(draw_second(e));
      code.push_back(draw16(short_forms[rng.below(unsigned(short_forms.size()))]));
      code.push_back(draw16(short_forms[rng.below(unsigned(short_forms.size()))]));
    } else {
      code.push_back(rng.half());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t programs = 3000, seed = 1, bundles = 2000;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if ((a == "--programs" || a == "--seed" || a == "--bundles") && k + 1 < argc) {
      char* end = nullptr;
      const uint64_t v = std::strtoull(argv[++k], &end, 0);
      if (!end || *end) {
        std::fprintf(stderr, "isa_engines_random: bad number '%s'\n", argv[k]);
        return 125;
      }
      (a == "--programs" ? programs : a == "--seed" ? seed : bundles) = v;
    } else {
      std::fprintf(stderr, "usage: isa_engines_random [--programs N] [--seed S] [--bundles B]\n");
      return 125;
    }
  }
  Rng rng{seed * 0x9E3779B97F4A7C15ull + 1};
  std::vector<uint16_t> code;
  for (uint64_t p = 0; p < programs; ++p) {
    generate(rng, code, 64 + rng.below(192));
    for (const Environment env : {Environment::Virtual, Environment::Operating}) {
      const std::string diff =
          orgsim::fuzz::compare_engines(code.data(), unsigned(code.size()), env, bundles);
      if (!diff.empty()) {
        std::printf("program %" PRIu64 " (seed %" PRIu64 "), %s environment: engines differ: %s\n",
                    p, seed, env == Environment::Virtual ? "virtual" : "operating", diff.c_str());
        std::printf("code:");
        for (const uint16_t w : code) std::printf(" %04x", w);
        std::printf("\n");
        return 1;
      }
    }
  }
  std::printf("%" PRIu64 " programs (seed %" PRIu64 ", up to %" PRIu64
              " bundles each), both environments: the engines agree\n",
              programs, seed, bundles);
  return 0;
}
