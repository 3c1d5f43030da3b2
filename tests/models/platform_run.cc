// Runs one program on one BF537 module of the SystemC platform with the GNU
// simulator's conventions, so that its Blackfin test suite can run there
// (tests/isa/gnu_suite/run_suite.py --sim): the arguments the suite's
// `# sim:` lines give (--environment operating|virtual, --model bf537),
// the stack at the top of SDRAM in every environment and an EMUEXCPT at
// address 0 as the GNU simulator leaves them, the console (OUTC, DBG) on
// stdout, the program's exit status as ours. A test tool, not `orgsim run`.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <systemc>

#include "orgsim/isa/elf.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/module/bf537_module.h"

namespace {

constexpr int kExitUsage = 125;
constexpr int kExitTimeout = 124;

int usage() {
  std::fprintf(stderr,
               "usage: models_platform_run [--environment operating|virtual] [--model bf537]\n"
               "                           [--until TIME] PROGRAM.elf\n");
  return kExitUsage;
}

}  // namespace

int sc_main(int argc, char** argv) {
  std::string environment = "virtual", file, until = "10s";
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](std::string* out) {
      if (k + 1 >= argc) return false;
      *out = argv[++k];
      return true;
    };
    std::string model;
    if (a == "--environment") {
      if (!value(&environment)) return usage();
    } else if (a == "--model") {
      if (!value(&model)) return usage();
      if (model != "bf537") {
        std::fprintf(stderr, "models_platform_run: the platform models a bf537, not %s\n",
                     model.c_str());
        return kExitUsage;
      }
    } else if (a == "--until") {
      if (!value(&until)) return usage();
    } else if (!a.empty() && a[0] == '-') {
      return usage();
    } else if (file.empty()) {
      file = a;
    } else {
      return usage();
    }
  }
  if (file.empty() || (environment != "operating" && environment != "virtual")) return usage();
  sc_core::sc_time limit;
  try {
    limit = orgsim::models::parse_time(until);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "models_platform_run: --until: %s\n", e.what());
    return kExitUsage;
  }
  orgsim::isa::ElfImage image;
  std::string error;
  if (!orgsim::isa::read_elf_file(file, &image, &error)) {
    std::fprintf(stderr, "models_platform_run: %s\n", error.c_str());
    return kExitUsage;
  }
  // The suite compares the console output exactly: no kernel info
  // messages (sc_stop's); the banner is off through the environment
  // (SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1, as the CTests set it).
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  orgsim::models::Bf537Module module("module");
  const bool virtual_env = environment == "virtual";
  const uint16_t emuexcpt = 0x0025;
  module.debug_write(0, &emuexcpt, 2);
  module.load_elf(image, virtual_env, {file});
  orgsim::isa::Cpu& cpu = module.core.cpu();
  const uint32_t top = module.ebiu.sdram_size();
  cpu.s.sp() = top;
  cpu.ksp = top;
  cpu.s.usp = top;
  module.core.on_finish = [] { sc_core::sc_stop(); };
  sc_core::sc_start(limit);
  std::fflush(stdout);
  if (!module.core.finished()) {
    std::fprintf(stderr, "models_platform_run: not finished after %s of simulated time\n",
                 until.c_str());
    return kExitTimeout;
  }
  switch (module.core.stop_reason()) {
    case orgsim::isa::StopReason::Exited: return module.core.exit_code() & 0xFF;
    case orgsim::isa::StopReason::Fault:
      std::fprintf(stderr, "models_platform_run: %s at PC 0x%08x\n", cpu.stop_message().c_str(),
                   cpu.fault_pc());
      return orgsim::isa::fault_exit_code(cpu.fault_excause());
    default: return module.core.exit_code();
  }
}
