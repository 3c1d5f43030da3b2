// orgsim-run: runs a Blackfin ELF program on the instruction-set simulator,
// standalone, like the GNU simulator's `bfin-elf-run`.
//
//   orgsim-run [--environment virtual|operating] [--model bf537]
//              [--sandbox DIR] [--trace FILE] [--max-insns N]
//              [--timing on|off] [--stats] [--cpu-mhz MHZ]
//              [--caches auto|mmr|all|off] [--engine fast|reference]
//              prog.elf [args...]
//
// --timing on (the default) runs the cycle model (docs/timing.md); off counts
// one cycle per bundle and runs faster. --stats prints the run's statistics
// to stderr when it ends; --cpu-mhz sets the core clock they convert to time.
// --caches says how the L1 caches behave: mmr (as IMEM_CONTROL, DMEM_CONTROL
// and the CPLBs say), all (both caches on over all external memory,
// write-back), off; auto (the default) is all in the virtual environment,
// whose programs cannot set the caches up, and mmr in the operating one.
// --engine picks the executor: fast (the default) or reference, the
// group-routine path the fast one is checked against; both give the same
// output, exit status, cycle counts and --stats (docs/performance.md).
//
// The program's stdout/stderr are the simulator's; its exit status is the
// simulator's. Runs that end otherwise report on stderr and exit with:
//   125  bad command line          126  program cannot be loaded
//   131  IDLE with nothing that can ever wake the core
//   132  illegal instruction or illegal instruction combination
//   133  unhandled EXCPT, single step or emulation event
//   134  double fault (an exception in an exception handler)
//   135  misaligned data access or instruction fetch
//   139  access violation: unmapped memory, protection, supervisor resource
//   152  --max-insns reached (runaway program)
//   128+N  the program sent itself signal N (kill(getpid(), N), e.g. abort())
#include <sys/mman.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/isa/cpu.h"
#include "orgsim/isa/disasm.h"
#include "orgsim/isa/elf.h"
#include "orgsim/isa/memory.h"
#include "orgsim/isa/report.h"
#include "orgsim/isa/syscalls.h"

namespace {

using namespace orgsim::isa;

// BF537 memory map as the GNU simulator builds it (sim/bfin/machs.c).
constexpr uint32_t kSdramSize = 128 * 1024 * 1024;  // "memory-size" default, at 0
constexpr uint32_t kScratch = BF537_L1_SCRATCH, kScratchSize = BF537_L1_SCRATCH_SIZE;

struct Options {
  Environment env = Environment::Virtual;
  std::string model = "bf537";
  std::string sandbox;
  std::string trace;
  uint64_t max_insns = 0;  // 0: no limit
  bool timing = true;
  Engine engine = Engine::Fast;
  bool stats = false;
  bool caches_auto = true;
  CacheMode caches = CacheMode::FromMmrs;
  double cpu_mhz = 500.0;         // the BF537's top core clock
  std::vector<std::string> argv;  // program and its arguments
};

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: orgsim-run [--environment virtual|operating] [--model bf537]\n"
               "                  [--sandbox DIR] [--trace FILE] [--max-insns N]\n"
               "                  [--timing on|off] [--stats] [--cpu-mhz MHZ]\n"
               "                  [--caches auto|mmr|all|off] [--engine fast|reference]\n"
               "                  prog.elf [args...]\n");
}

bool parse_args(int argc, char** argv, Options* o) {
  int k = 1;
  for (; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "--") {
      ++k;
      break;
    }
    if (a.rfind("--", 0) != 0) break;
    std::string value;
    const size_t eq = a.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    if (a == "--help") {
      usage(stdout);
      std::exit(0);
    }
    auto need = [&]() -> bool {
      if (inline_value) return true;
      if (k + 1 >= argc) {
        std::fprintf(stderr, "orgsim-run: %s needs a value\n", a.c_str());
        return false;
      }
      value = argv[++k];
      return true;
    };
    if (a == "--environment") {
      if (!need()) return false;
      if (value == "virtual") {
        o->env = Environment::Virtual;
      } else if (value == "operating") {
        o->env = Environment::Operating;
      } else {
        std::fprintf(stderr, "orgsim-run: unknown environment '%s'\n", value.c_str());
        return false;
      }
    } else if (a == "--model") {
      if (!need()) return false;
      if (value != "bf537" && value != "bf534" && value != "bf536") {
        std::fprintf(stderr, "orgsim-run: unsupported model '%s' (bf537 only)\n", value.c_str());
        return false;
      }
      o->model = value;
    } else if (a == "--sandbox") {
      if (!need()) return false;
      o->sandbox = value;
    } else if (a == "--trace") {
      if (!need()) return false;
      o->trace = value;
    } else if (a == "--max-insns") {
      if (!need()) return false;
      char* end = nullptr;
      o->max_insns = std::strtoull(value.c_str(), &end, 0);
      if (!end || *end) {
        std::fprintf(stderr, "orgsim-run: bad --max-insns '%s'\n", value.c_str());
        return false;
      }
    } else if (a == "--timing") {
      if (!need()) return false;
      if (value != "on" && value != "off") {
        std::fprintf(stderr, "orgsim-run: --timing takes on or off, not '%s'\n", value.c_str());
        return false;
      }
      o->timing = value == "on";
    } else if (a == "--engine") {
      if (!need()) return false;
      if (value != "fast" && value != "reference") {
        std::fprintf(stderr, "orgsim-run: --engine takes fast or reference, not '%s'\n",
                     value.c_str());
        return false;
      }
      o->engine = value == "fast" ? Engine::Fast : Engine::Reference;
    } else if (a == "--caches") {
      if (!need()) return false;
      o->caches_auto = value == "auto";
      if (value == "mmr") {
        o->caches = CacheMode::FromMmrs;
      } else if (value == "all") {
        o->caches = CacheMode::AllCached;
      } else if (value == "off") {
        o->caches = CacheMode::Off;
      } else if (value != "auto") {
        std::fprintf(stderr, "orgsim-run: --caches takes auto, mmr, all or off, not '%s'\n",
                     value.c_str());
        return false;
      }
    } else if (a == "--stats") {
      o->stats = true;
    } else if (a == "--cpu-mhz") {
      if (!need()) return false;
      char* end = nullptr;
      o->cpu_mhz = std::strtod(value.c_str(), &end);
      if (!end || *end || !(o->cpu_mhz > 0 && o->cpu_mhz <= 10000)) {
        std::fprintf(stderr, "orgsim-run: bad --cpu-mhz '%s'\n", value.c_str());
        return false;
      }
    } else {
      std::fprintf(stderr, "orgsim-run: unknown option %s\n", a.c_str());
      return false;
    }
  }
  for (; k < argc; ++k) o->argv.push_back(argv[k]);
  if (o->argv.empty()) {
    std::fprintf(stderr, "orgsim-run: no program given\n");
    return false;
  }
  return true;
}

void print_cache(std::FILE* out, const char* name, const CacheStats& c) {
  std::fprintf(out,
               "  %-16s %" PRIu64 " hits, %" PRIu64 " misses, %" PRIu64 " fills, %" PRIu64
               " write-backs\n",
               name, c.hits, c.misses, c.fills, c.writebacks);
}

void print_stats(const Cpu& cpu, const Options& opt) {
  const CpuStats& st = cpu.stats();
  std::FILE* out = stderr;
  std::fprintf(out, "orgsim-run statistics (timing %s, %.1f MHz core clock)\n",
               opt.timing ? "on" : "off", opt.cpu_mhz);
  std::fprintf(out, "  bundles          %" PRIu64 "\n", st.bundles);
  std::fprintf(out, "  instructions     %" PRIu64 "\n", st.instructions);
  std::fprintf(out, "  cycles           %" PRIu64 "\n", st.cycles);
  std::fprintf(out, "  CPI              %.3f  (cycles per bundle)\n",
               st.bundles ? double(st.cycles) / double(st.bundles) : 0.0);
  std::fprintf(out, "  time             %.6f s\n", double(st.cycles) / (opt.cpu_mhz * 1e6));
  if (!opt.timing) return;
  const TimingModel& tm = cpu.timing();
  const TimingStats& ts = tm.stats();
  std::fprintf(out, "  issue            %" PRIu64 "  (one cycle per bundle)\n", ts.bundles);
  for (unsigned k = 0; k < unsigned(Stall::Count); ++k) {
    std::fprintf(out, "  stall            %" PRIu64 "  %s\n", ts.stall[k], stall_name(Stall(k)));
  }
  std::fprintf(out, "  issue + stalls   %" PRIu64 "\n", ts.total());
  print_cache(out, "icache", tm.icache().stats());
  print_cache(out, "dcache bank A", tm.dcache(0).stats());
  print_cache(out, "dcache bank B", tm.dcache(1).stats());
}

// The on-chip system MMR stubs the GNU simulator maps as plain storage on
// the BF537 (timer, SPORT and port-mux blocks it does not model).
struct SystemMmrs {
  struct Stub {
    uint32_t base, size;
    uint8_t bytes[0x60];
  };
  Stub stubs[4] = {{TIMER_ENABLE, TIMER_STATUS + 4 - TIMER_ENABLE, {}},
                   {SPORT0_BASE, SPORT_MMR_SIZE, {}},
                   {SPORT1_BASE, SPORT_MMR_SIZE, {}},
                   {PORTF_FER, PORT_MUX + 4 - PORTF_FER, {}}};

  static AccessResult access(void* context, uint32_t addr, void* data, unsigned size, bool write,
                             uint32_t*) {
    auto* self = static_cast<SystemMmrs*>(context);
    for (Stub& st : self->stubs) {
      if (addr >= st.base && addr - st.base + size <= st.size) {
        uint8_t* p = st.bytes + (addr - st.base);
        if (write) {
          std::memcpy(p, data, size);
        } else {
          std::memcpy(data, p, size);
        }
        return AccessResult::Ok;
      }
    }
    return AccessResult::Unmapped;  // no device: the core raises an exception
  }
};

// SDRAM comes from the kernel's lazily zeroed pages: a short test touches
// a few of its 128 MB.
void map_memory(Memory& mem, Environment env) {
  void* sdram = mmap(nullptr, kSdramSize, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (sdram == MAP_FAILED) {
    mem.map_ram(0, kSdramSize);
  } else {
    mem.map_direct(0, kSdramSize, static_cast<uint8_t*>(sdram));
  }
  mem.map_ram(kScratch, kScratchSize);
  if (env == Environment::Operating) {
    mem.map_ram(BF537_L1_DATA_A, BF537_L1_DATA_SIZE);  // L1 data bank A (SRAM + cache ways)
    mem.map_ram(BF537_L1_DATA_B, BF537_L1_DATA_SIZE);  // L1 data bank B
    // L1 instruction A, B and cache, one block as in the GNU simulator.
    mem.map_ram(BF537_L1_CODE, BF537_L1_CODE_CACHE + BF537_L1_CODE_CACHE_SIZE - BF537_L1_CODE);
  }
  // The GNU simulator leaves an EMUEXCPT at 0 (a jump to 0 stops there).
  const uint16_t emuexcpt = 0x0025;
  mem.write_block(0, &emuexcpt, 2);
}

void console(void*, const char* text, size_t len) { std::fwrite(text, 1, len, stdout); }

void dump_registers(std::FILE* out, const Cpu& cpu) { std::fputs(register_dump(cpu).c_str(), out); }

void report(Cpu& cpu, const ElfImage& image, const char* what, uint32_t pc) {
  std::fflush(stdout);
  unsigned length = 2;
  const std::string text = bundle_text(cpu.mem, pc, &length);
  const std::string where = describe_address(image, pc);
  std::fprintf(stderr, "orgsim-run: %s at PC 0x%08x%s%s%s\n", what, pc, where.empty() ? "" : " <",
               where.c_str(), where.empty() ? "" : ">");
  std::fprintf(stderr, "  insn: %s\n", text.c_str());
  dump_registers(stderr, cpu);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse_args(argc, argv, &opt)) {
    usage(stderr);
    return kExitUsage;
  }
  ElfImage image;
  std::string error;
  if (!read_elf_file(opt.argv[0], &image, &error)) {
    std::fprintf(stderr, "orgsim-run: %s\n", error.c_str());
    return kExitLoad;
  }

  Memory mem;
  map_memory(mem, opt.env);
  if (!load_elf(image, mem, &error)) {
    std::fprintf(stderr, "orgsim-run: %s: %s\n", opt.argv[0].c_str(), error.c_str());
    return kExitLoad;
  }

  Cpu cpu(mem);
  cpu.set_environment(opt.env);
  cpu.reset(image.entry);
  cpu.enable_timing(opt.timing);
  cpu.set_engine(opt.engine);
  {
    // The BF537-STAMP EBIU set-up, with SDRAM as large as the map above.
    ExtMemoryConfig ext = bf537_stamp_ext_memory_config();
    ext.sdram.size_bytes = kSdramSize;
    cpu.timing().ext_memory().configure(ext);
  }
  CacheMode caches = opt.caches;
  if (opt.caches_auto) {
    caches = opt.env == Environment::Virtual ? CacheMode::AllCached : CacheMode::FromMmrs;
  }
  cpu.timing().set_cache_mode(caches);
  SystemMmrs system_mmrs;
  cpu.hooks().context = &system_mmrs;
  cpu.hooks().system_mmr = &SystemMmrs::access;
  cpu.hooks().console = console;
  // The stack starts at the top of SDRAM, in every mode (interp.c).
  cpu.s.sp() = kSdramSize;
  cpu.ksp = kSdramSize;
  cpu.s.usp = kSdramSize;

  HostSyscalls syscalls(opt.argv, opt.sandbox);
  if (!syscalls.ok()) {
    std::fprintf(stderr, "orgsim-run: %s\n", syscalls.error().c_str());
    return kExitUsage;
  }
  if (opt.env == Environment::Virtual) {
    syscalls.attach(cpu);
  } else {
    // Bare metal gets its command line as a string in scratch SRAM, R0
    // pointing at it, as Linux expects from a boot loader.
    std::string cmdline;
    for (size_t k = 1; k < opt.argv.size(); ++k) cmdline += opt.argv[k] + " ";
    if (cmdline.size() >= kScratchSize) cmdline.resize(kScratchSize - 1);
    mem.write_block(kScratch, cmdline.c_str(), uint32_t(cmdline.size() + 1));
    cpu.s.r(0) = kScratch;
  }

  std::FILE* trace = nullptr;
  if (!opt.trace.empty()) {
    trace = opt.trace == "-" ? stderr : std::fopen(opt.trace.c_str(), "w");
    if (!trace) {
      std::fprintf(stderr, "orgsim-run: cannot write %s\n", opt.trace.c_str());
      return kExitUsage;
    }
    syscalls.set_trace(trace);
  }

  StopReason why = StopReason::None;
  if (trace) {
    uint64_t steps = 0;
    while (why == StopReason::None) {
      if (opt.max_insns && steps >= opt.max_insns) {
        why = StopReason::InsnLimit;
        break;
      }
      unsigned length = 2;
      const std::string text = bundle_text(mem, cpu.s.pc, &length);
      std::fprintf(trace, "%08x  %s\n", cpu.s.pc, text.c_str());
      why = cpu.step();
      ++steps;
    }
  } else {
    why = cpu.run(opt.max_insns ? opt.max_insns : UINT64_MAX);
  }
  std::fflush(stdout);
  if (trace && trace != stderr) std::fclose(trace);
  if (opt.stats) print_stats(cpu, opt);

  switch (why) {
    case StopReason::Exited: return cpu.exit_code() & 0xFF;
    case StopReason::Killed:
      std::fprintf(stderr, "orgsim-run: %s\n", cpu.stop_message().c_str());
      return 128 + (cpu.exit_code() & 0x7F);
    case StopReason::InsnLimit:
      report(cpu, image, "instruction limit reached (runaway program)", cpu.s.pc);
      return kExitRunaway;
    case StopReason::Idle:
      report(cpu, image, "IDLE with nothing that can wake the core", cpu.s.pc);
      return kExitIdle;
    case StopReason::Fault: {
      const std::string what = cpu.stop_message();
      report(cpu, image, what.c_str(), cpu.fault_pc());
      return fault_exit_code(cpu.fault_excause());
    }
    case StopReason::Breakpoint: report(cpu, image, "breakpoint", cpu.s.pc); return kExitTrap;
    default: report(cpu, image, "stopped", cpu.s.pc); return kExitTrap;
  }
}
