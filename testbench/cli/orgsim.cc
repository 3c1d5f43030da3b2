// orgsim: the command-line front end of the platform. Subcommands:
//   orgsim run [orgsim-run options] prog.elf [args...]   run one ELF on the ISS
//   orgsim demo                                           the main job (see --help)
//   orgsim bench vision [options]                         vision kernel timings
//   orgsim trace record|check ...                         SURF ladder baselines
//   orgsim help | --help, orgsim version
// `run` hands over to orgsim-run, installed beside this binary, so both tools
// behave identically. Manual: docs/orgsim.1.md.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli.h"

namespace {

using namespace orgsim::cli;

constexpr const char* kUsage =
    "usage: orgsim <command> [options]\n"
    "\n"
    "commands:\n"
    "  run CONFIG.yaml [--until TIME] [--out DIR] [--seed N] [--set KEY=VALUE]\n"
    "                 run an organism of modules on Ethernet (`orgsim run CONFIG.yaml --help`)\n"
    "  plot DIR       PNG plots of an organism run's usage, memory and frame rate\n"
    "  run --firmware FILE.elf [--until TIME] [--out DIR] [--quantum T]\n"
    "      [--timing on|off] [--camera SOURCE] [--set KEY=VALUE]... [--list-properties]\n"
    "                 run one BF537 module (core, memories, peripherals) on the\n"
    "                 SystemC platform (`orgsim run --help`)\n"
    "  run --boot IMAGE.ldr [--bmode spi|flash|bypass] [run options]\n"
    "                 the module boots through its boot ROM from an LDR stream\n"
    "  ldr FILE.elf -o IMAGE.ldr [--init INIT.elf] [--flash-width 8|16]\n"
    "                 write an LDR boot stream for the BF537 boot ROM\n"
    "  run [--environment virtual|operating] [--sandbox DIR] [--max-insns N]\n"
    "      [--trace FILE] [--timing on|off] [--stats] [--cpu-mhz MHZ]\n"
    "      [--caches auto|mmr|all|off] prog.elf [args...]\n"
    "                 without --firmware: the bare instruction-set simulator\n"
    "                 (orgsim-run)\n"
    "  demo [--bfin-dir DIR]\n"
    "                 the main job: the cross-compiled demo programs on the\n"
    "                 simulated core, with their output\n"
    "  bench vision [--bfin-dir DIR] [--kernels a,b] [--sizes 160x120,...]\n"
    "      [--placement sdram,l1] [--mhz 500] [--hs-iterations N] [--json FILE]\n"
    "      [--list]\n"
    "                 simulated cycles, ms and FPS of the vision kernels per\n"
    "                 frame, next to the thesis' hardware figures\n"
    "                 (`orgsim bench --help`)\n"
    "  trace record --step N [--out FILE] [--bfin-dir DIR]\n"
    "  trace check BASELINE [--tolerance PCT] [--save FILE] [--against TRACE]\n"
    "                 per-stage cycle/bundle baselines of the SURF ladder on\n"
    "                 the simulated BF537; check exits 1 on a regression\n"
    "                 (`orgsim trace --help`, traces/README.md)\n"
    "  version        print the version\n"
    "  help           this text\n"
    "\n"
    "Exit status: that of the simulated program, or orgsim-run's fault codes\n"
    "(see `orgsim-run --help` and docs/isa.md).\n";

int cmd_run(int argc, char** argv) {
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--") break;
    if (a.rfind("--", 0) != 0) {
      auto ends = [&](const char* s) {
        return a.size() > std::strlen(s) &&
               a.compare(a.size() - std::strlen(s), std::string::npos, s) == 0;
      };
      if (ends(".yaml") || ends(".yml")) return cmd_run_organism(argc, argv);
    }
    if (a == "--firmware" || a.rfind("--firmware=", 0) == 0 || a == "--list-properties" ||
        a == "--boot" || a.rfind("--boot=", 0) == 0) {
      return cmd_run_module(argc, argv);
    }
  }
  std::vector<std::string> args{orgsim_run_path()};
  for (int k = 0; k < argc; ++k) args.emplace_back(argv[k]);
  if (args.size() == 1) {
    std::fputs(kUsage, stderr);
    return 125;
  }
  return run_child(args);
}

// Until the organism co-simulation lands, the main job runs the
// cross-compiled demo programs on the ISS.

int cmd_demo(int argc, char** argv) {
  std::string bfin_dir = ORGSIM_DEFAULT_BFIN_DIR;
  for (int k = 0; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--bfin-dir") && k + 1 < argc) {
      bfin_dir = argv[++k];
    } else {
      std::fprintf(stderr, "orgsim demo: unknown option %s\n", argv[k]);
      return 125;
    }
  }
  const std::string hello = bfin_dir + "/firmware/hello.elf";
  if (access(hello.c_str(), R_OK) != 0) {
    std::fprintf(stderr, "orgsim demo: %s not found (build the bfin target first)\n",
                 hello.c_str());
    return 126;
  }
  std::printf("orgsim demo: running %s on the simulated BF537\n", hello.c_str());
  const int status = run_child({orgsim_run_path(), "--max-insns", "100000000", "--stats", hello});
  std::printf("orgsim demo: program exited with status %d\n", status);
  if (status != 0) return status;
  // The product's point: vision kernels of the thesis, timed on the
  // simulated core with the cycle model, next to the hardware figures.
  std::printf("\norgsim demo: vision kernels on the simulated BF537 (cycle model on)\n");
  std::fflush(stdout);
  std::string dir_arg = bfin_dir;
  const char* bench_args[] = {
      "--bfin-dir", dir_arg.c_str(),   "--kernels",   "path_finder,seg_avoid,find_led,sobel",
      "--sizes",    "160x120,320x240", "--placement", "sdram"};
  std::vector<char*> argv_bench;
  for (const char* a : bench_args) argv_bench.push_back(const_cast<char*>(a));
  return cmd_bench_vision(int(argv_bench.size()), argv_bench.data());
}

}  // namespace

// The platform runs inside this main(); libsystemc's own main() (which
// would call sc_main) is not used, but the library refers to sc_main.
extern "C" int sc_main(int, char**) { return 125; }

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help") || !std::strcmp(argv[1], "--help") ||
      !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 125 : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "version" || cmd == "--version") {
    std::printf("orgsim %s\n", ORGSIM_VERSION);
    return 0;
  }
  if (cmd == "run") return cmd_run(argc - 2, argv + 2);
  if (cmd == "demo") return cmd_demo(argc - 2, argv + 2);
  if (cmd == "bench") return cmd_bench(argc - 2, argv + 2);
  if (cmd == "trace") return cmd_trace(argc - 2, argv + 2);
  if (cmd == "ldr") return cmd_ldr(argc - 2, argv + 2);
  if (cmd == "plot") return cmd_plot(argc - 2, argv + 2);
  std::fprintf(stderr, "orgsim: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
  return 125;
}
