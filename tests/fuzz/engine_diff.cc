#include "engine_diff.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <vector>

#include "fuzz_harness.h"

namespace orgsim::fuzz {

using namespace orgsim::isa;

namespace {

constexpr uint32_t kVirtualCode = 0x00400000;
constexpr uint32_t kMaxCode = 0x10000;

// Where the code and the registers set_sane_registers() sets can reach.
struct Range {
  uint32_t base, size;
  bool operating_only;
};
constexpr Range kCompared[] = {
    {0x00000000, 0x30000, false},          // P0, P1, the virtual data pointers, I/B
    {0x007FF000, 0x2000, false},           // P4
    {kVirtualCode, 0x11000, false},        // code (virtual) and P5 there
    {kSdramSize - 0x1000, 0x1000, false},  // stack
    {kScratch, kScratchSize, false},       // P5 (operating)
    {kL1DataA, kL1DataSize, true},         // P2, I/B (operating)
    {kL1DataB, kL1DataSize, true},         // P3
    {kL1Code, kMaxCode + 0x40, true},      // code (operating) and the event stubs
};

struct Outcome {
  StopReason why = StopReason::None;
  int exit_code = 0;
  std::vector<uint32_t> words;  // every compared field, in a fixed order
  std::vector<const char*> names;
  std::vector<uint8_t> memory;
  std::string console;
  SystemMmrStubs mmrs;
};

void console(void* context, const char* text, size_t len) {
  static_cast<Outcome*>(context)->console.append(text, len);
}

void put(Outcome& o, const char* name, uint64_t v) {
  o.names.push_back(name);
  o.words.push_back(uint32_t(v));
  if (v >> 32) {
    o.names.push_back(name);
    o.words.push_back(uint32_t(v >> 32));
  }
}

Outcome run(Engine engine, Environment env, const uint16_t* words, unsigned n, uint64_t bundles) {
  Bf537Map& map = bf537_map();
  Memory& mem = map.prepare(env);
  const bool op = env == Environment::Operating;
  const uint32_t base = op ? kL1Code : kVirtualCode;
  std::memcpy(mem.host_write_ptr(base), words, 2 * n);
  static const uint16_t kTail[3] = {0x0091, 0x0025, 0x0020};  // RAISE 1; EMUEXCPT; IDLE
  std::memcpy(mem.host_write_ptr(base) + 2 * n, kTail, sizeof kTail);
  Outcome o;
  {
    Cpu cpu(mem, 10);
    cpu.set_environment(env);
    cpu.set_engine(engine);
    cpu.enable_timing(true);
    if (!op) cpu.timing().set_cache_mode(CacheMode::AllCached);
    cpu.reset(base);
    FuzzSyscalls syscalls;
    // One context for both hooks: the outcome holds the MMR stubs and
    // collects the console output.
    cpu.hooks().context = &o;
    cpu.hooks().console = console;
    cpu.hooks().system_mmr = [](void* context, uint32_t addr, void* data, unsigned size, bool write,
                                uint32_t* cycles) {
      return SystemMmrStubs::access(&static_cast<Outcome*>(context)->mmrs, addr, data, size, write,
                                    cycles);
    };
    if (op) {
      install_event_stubs(cpu, kL1Code + kMaxCode);
    } else {
      syscalls.attach(cpu);
    }
    set_sane_registers(cpu, env);
    o.why = run_bounded(cpu, bundles);
    o.exit_code = cpu.exit_code();
    const CpuState& s = cpu.s;
    static const char* const kDp[16] = {"R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7",
                                        "P0", "P1", "P2", "P3", "P4", "P5", "SP", "FP"};
    for (unsigned k = 0; k < 16; ++k) put(o, kDp[k], s.dpreg[k]);
    for (unsigned k = 0; k < 4; ++k) {
      put(o, "I", s.i[k]);
      put(o, "M", s.m[k]);
      put(o, "B", s.b[k]);
      put(o, "L", s.l[k]);
    }
    for (unsigned k = 0; k < 2; ++k) {
      put(o, "A.W", s.aw[k]);
      put(o, "A.X", s.ax[k]);
      put(o, "LC", s.lc[k]);
      put(o, "LT", s.lt[k]);
      put(o, "LB", s.lb[k]);
    }
    put(o, "ASTAT", s.astat.pack() | uint64_t(s.astat.other) << 32);
    put(o, "ASTAT reserved", cpu.astat_reserved);
    put(o, "RETS", s.rets);
    put(o, "RETI", s.reti);
    put(o, "RETX", s.retx);
    put(o, "RETN", s.retn);
    put(o, "RETE", s.rete);
    put(o, "SEQSTAT", s.seqstat);
    put(o, "SYSCFG", s.syscfg);
    put(o, "USP", s.usp);
    put(o, "EMUDAT", s.emudat);
    put(o, "CYCLES", s.cycles);
    put(o, "PC", s.pc);
    put(o, "supervisor/idle", uint32_t(s.supervisor) | uint32_t(s.idle) << 1);
    put(o, "IPEND", cpu.ipend);
    put(o, "ILAT", cpu.ilat);
    put(o, "IMASK", cpu.imask);
    put(o, "KSP", cpu.ksp);
    put(o, "bundles", cpu.stats().bundles);
    put(o, "instructions", cpu.stats().instructions);
    put(o, "cycles", cpu.stats().cycles);
    for (unsigned k = 0; k < unsigned(Stall::Count); ++k) {
      put(o, stall_name(Stall(k)), cpu.timing().stats().stall[k]);
    }
    put(o, "fault excause", cpu.fault_excause());
    put(o, "fault pc", cpu.fault_pc());
    for (const Range& r : kCompared) {
      if (r.operating_only && !op) continue;
      const size_t at = o.memory.size();
      o.memory.resize(at + r.size);
      // Page by page through the host pointers (read_block goes byte by
      // byte, which made the copy most of an input's cost).
      for (uint32_t off = 0; off < r.size; off += Memory::kPageSize) {
        const uint32_t len = std::min<uint32_t>(Memory::kPageSize, r.size - off);
        if (const uint8_t* p = mem.host_read_ptr(r.base + off)) {
          std::memcpy(o.memory.data() + at + off, p, len);
        } else {
          mem.read_block(r.base + off, o.memory.data() + at + off, len);
        }
      }
    }
  }
  map.detach();
  return o;
}

}  // namespace

std::string compare_engines(const uint16_t* words, unsigned n, Environment env, uint64_t bundles) {
  if (n > kMaxCode / 2) n = kMaxCode / 2;
  const Outcome ref = run(Engine::Reference, env, words, n, bundles);
  const Outcome fast = run(Engine::Fast, env, words, n, bundles);
  char buf[160];
  std::string diff;
  if (ref.why != fast.why || ref.exit_code != fast.exit_code) {
    std::snprintf(buf, sizeof buf, "stop reason %d/%d, exit code %d/%d (reference/fast); ",
                  int(ref.why), int(fast.why), ref.exit_code, fast.exit_code);
    diff += buf;
  }
  for (size_t k = 0; k < ref.words.size(); ++k) {
    if (ref.words[k] != fast.words[k]) {
      std::snprintf(buf, sizeof buf, "%s 0x%08" PRIx32 "/0x%08" PRIx32 "; ", ref.names[k],
                    ref.words[k], fast.words[k]);
      diff += buf;
    }
  }
  if (ref.memory != fast.memory) {
    size_t k = 0;
    while (ref.memory[k] == fast.memory[k]) ++k;
    std::snprintf(buf, sizeof buf, "data memory (byte %zu of the compared ranges); ", k);
    diff += buf;
  }
  if (ref.console != fast.console) diff += "console output; ";
  return diff;
}

}  // namespace orgsim::fuzz
