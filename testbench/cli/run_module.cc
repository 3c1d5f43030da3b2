// `orgsim run --firmware FILE.elf`: one BF537 module on the SystemC
// platform (models/), with the console, the profile and a summary.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "orgsim/isa/elf.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/common/log.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/gdb/gdb_server.h"
#include "orgsim/models/module/bf537_module.h"
#include "orgsim/models/profile/profiler.h"
#include "orgsim/testbench/trace_writer.h"

namespace orgsim::cli {
namespace {

using models::Bf537Module;
using models::PropertyStore;

constexpr const char* kRunUsage =
    "usage: orgsim run --firmware FILE.elf [options] [-- program args]\n"
    "\n"
    "Runs one BF537 module on the SystemC platform.\n"
    "  --firmware FILE.elf   the program (bare metal on the firmware runtime, or a\n"
    "                        plain -msim program whose system calls the host serves)\n"
    "  --boot IMAGE.ldr      instead of --firmware: the LDR stream goes into the flash\n"
    "                        and the boot ROM loads it (`orgsim ldr` makes one)\n"
    "  --bmode spi|flash|bypass\n"
    "                        the boot mode pins (module.bmode, default spi)\n"
    "  --environment auto|operating|virtual\n"
    "                        auto: operating when the ELF links firmware/runtime\n"
    "                        (symbol _orgsim_runtime_version), else virtual\n"
    "  --until TIME          stop at this simulated time (e.g. 2s, 150ms)\n"
    "  --out DIR             write usage.csv, console.txt, summary.json there\n"
    "  --quantum TIME        temporal-decoupling quantum (module.core.quantum)\n"
    "  --gdb PORT            wait for bfin-elf-gdb on 127.0.0.1:PORT (target remote :PORT)\n"
    "  --timing on|off       the cycle model (module.core.timing)\n"
    "  --camera SOURCE       the camera's frame source (module.camera.source)\n"
    "  --camera-model tlm|rtl\n"
    "                        rtl: the camera pins and PPI front end as Verilated RTL\n"
    "                        (module.camera.model, docs/rtl.md)\n"
    "  --vcd FILE            with rtl: the camera pins' waveform (module.camera.vcd)\n"
    "  --vcd-window FROM:UNTIL\n"
    "                        its simulated time window (default 0:100ms)\n"
    "  --set KEY=VALUE       any model property; --list-properties shows them\n"
    "  --list-properties     print every property with its value and exit\n"
    "  --quiet               no summary on stderr\n"
    "Without --firmware the arguments go to orgsim-run (the ISS alone).\n";

volatile sig_atomic_t g_interrupted = 0;
void on_sigint(int) { g_interrupted = 1; }

struct RunOptions {
  std::string firmware;
  std::string boot;
  std::string environment = "auto";
  std::string until;
  std::string out_dir;
  int gdb_port = -1;
  bool list_properties = false;
  bool quiet = false;
  std::vector<std::string> program_args;
};

bool parse(int argc, char** argv, RunOptions* o) {
  PropertyStore& props = PropertyStore::global();
  for (int k = 0; k < argc; ++k) {
    std::string a = argv[k];
    if (a == "--") {
      for (++k; k < argc; ++k) o->program_args.emplace_back(argv[k]);
      break;
    }
    Option option = split_option(a);
    a = option.name;
    std::string& value = option.value;
    auto need = [&]() { return option_value("orgsim run", option, argc, argv, &k); };
    if (a == "--firmware") {
      if (!need()) return false;
      o->firmware = value;
    } else if (a == "--boot") {
      if (!need()) return false;
      o->boot = value;
    } else if (a == "--bmode") {
      if (!need()) return false;
      if (value != "spi" && value != "flash" && value != "bypass") {
        std::fprintf(stderr, "orgsim run: --bmode takes spi, flash or bypass\n");
        return false;
      }
      props.set("module.bmode", value);
    } else if (a == "--environment") {
      if (!need()) return false;
      if (value != "auto" && value != "operating" && value != "virtual") {
        std::fprintf(stderr, "orgsim run: --environment takes auto, operating or virtual\n");
        return false;
      }
      o->environment = value;
    } else if (a == "--until") {
      if (!need()) return false;
      o->until = value;
    } else if (a == "--out") {
      if (!need()) return false;
      o->out_dir = value;
    } else if (a == "--quantum") {
      if (!need()) return false;
      props.set("module.core.quantum", value);
    } else if (a == "--gdb") {
      if (!need()) return false;
      char* end = nullptr;
      const long port = std::strtol(value.c_str(), &end, 10);
      if (!end || *end || port < 0 || port > 65535) {
        std::fprintf(stderr, "orgsim run: --gdb takes a TCP port, not '%s'\n", value.c_str());
        return false;
      }
      o->gdb_port = int(port);
    } else if (a == "--timing") {
      if (!need()) return false;
      props.set("module.core.timing", value);
    } else if (a == "--camera") {
      if (!need()) return false;
      props.set("module.camera.source", value);
    } else if (a == "--camera-model") {
      if (!need()) return false;
      if (value != "tlm" && value != "rtl") {
        std::fprintf(stderr, "orgsim run: --camera-model takes tlm or rtl\n");
        return false;
      }
      props.set("module.camera.model", value);
    } else if (a == "--vcd") {
      if (!need()) return false;
      props.set("module.camera.vcd", value);
    } else if (a == "--vcd-window") {
      if (!need()) return false;
      const size_t colon = value.find(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == value.size()) {
        std::fprintf(stderr, "orgsim run: --vcd-window takes FROM:UNTIL (e.g. 30ms:40ms)\n");
        return false;
      }
      props.set("module.camera.vcd_from", value.substr(0, colon));
      props.set("module.camera.vcd_until", value.substr(colon + 1));
    } else if (a == "--set") {
      if (!need()) return false;
      const size_t e = value.find('=');
      if (e == std::string::npos || e == 0) {
        std::fprintf(stderr, "orgsim run: --set takes KEY=VALUE, not '%s'\n", value.c_str());
        return false;
      }
      props.set(value.substr(0, e), value.substr(e + 1));
    } else if (a == "--list-properties") {
      o->list_properties = true;
    } else if (a == "--quiet") {
      o->quiet = true;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kRunUsage, stdout);
      std::exit(0);
    } else {
      std::fprintf(stderr, "orgsim run: unknown option %s\n", a.c_str());
      return false;
    }
  }
  if (o->firmware.empty() && o->boot.empty() && !o->list_properties) {
    std::fprintf(stderr, "orgsim run: no --firmware given\n");
    return false;
  }
  if (!o->boot.empty() && o->gdb_port >= 0) {
    std::fprintf(stderr,
                 "orgsim run: --gdb with --boot is not supported (the boot ROM holds the core)\n");
    return false;
  }
  if (!o->firmware.empty() && !o->boot.empty()) {
    std::fprintf(stderr, "orgsim run: --firmware and --boot exclude each other\n");
    return false;
  }
  return true;
}

}  // namespace

int cmd_run_module(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  // sc_stop()'s "simulation stopped by user" and other kernel notes.
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  RunOptions opt;
  if (!parse(argc, argv, &opt)) {
    std::fputs(kRunUsage, stderr);
    return isa::kExitUsage;
  }
  isa::ElfImage image;
  if (!opt.firmware.empty()) {
    std::string error;
    if (!isa::read_elf_file(opt.firmware, &image, &error)) {
      std::fprintf(stderr, "orgsim run: %s\n", error.c_str());
      return isa::kExitLoad;
    }
  }
  std::vector<uint8_t> boot_image;
  if (!opt.boot.empty()) {
    std::FILE* f = std::fopen(opt.boot.c_str(), "rb");
    if (!f) {
      std::fprintf(stderr, "orgsim run: cannot read the boot image %s\n", opt.boot.c_str());
      return isa::kExitLoad;
    }
    uint8_t buf[65536];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
      boot_image.insert(boot_image.end(), buf, buf + n);
    }
    std::fclose(f);
  }
  sc_core::sc_time until = sc_core::SC_ZERO_TIME;
  if (!opt.until.empty()) {
    try {
      until = models::parse_time(opt.until);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orgsim run: --until: %s\n", e.what());
      return isa::kExitUsage;
    }
  }
  if (!opt.out_dir.empty()) {
    mkdir(opt.out_dir.c_str(), 0777);
    struct stat st {};
    if (stat(opt.out_dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      std::fprintf(stderr, "orgsim run: cannot create the output folder %s\n", opt.out_dir.c_str());
      return isa::kExitUsage;
    }
  }

  std::unique_ptr<Bf537Module> module;
  std::unique_ptr<models::Profiler> profiler;
  try {
    module = std::make_unique<Bf537Module>("module");
    profiler = std::make_unique<models::Profiler>("profile", *module);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orgsim run: %s\n", e.what());
    return isa::kExitUsage;
  }
  if (opt.list_properties) {
    for (const models::PropertyInfo& p : PropertyStore::global().declared()) {
      std::printf("%-36s %-16s %s\n", p.key.c_str(), p.value.c_str(), p.description.c_str());
    }
    return 0;
  }
  const std::vector<std::string> errors = PropertyStore::global().unused_errors();
  if (!errors.empty()) {
    for (const std::string& e : errors) std::fprintf(stderr, "orgsim run: %s\n", e.c_str());
    return isa::kExitUsage;
  }
  bool virtual_env = opt.environment == "virtual";
  if (opt.environment == "auto") {
    uint32_t v = 0;
    virtual_env = !image.lookup("_orgsim_runtime_version", &v);
  }
  std::vector<std::string> program_argv{opt.firmware};
  for (const std::string& a : opt.program_args) program_argv.push_back(a);
  try {
    if (!opt.boot.empty()) {
      module->boot(boot_image);
    } else {
      module->load_elf(image, virtual_env, program_argv);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orgsim run: %s: %s\n",
                 (opt.boot.empty() ? opt.firmware : opt.boot).c_str(), e.what());
    return isa::kExitLoad;
  }
  profiler->start();
  std::unique_ptr<models::GdbServer> gdb;
  if (opt.gdb_port >= 0) {
    try {
      gdb = std::make_unique<models::GdbServer>(*module, uint16_t(opt.gdb_port));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orgsim run: %s\n", e.what());
      return isa::kExitUsage;
    }
    std::fprintf(stderr, "orgsim run: waiting for gdb on 127.0.0.1:%u\n", gdb->port());
    try {
      gdb->wait_for_client();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orgsim run: %s\n", e.what());
      return isa::kExitUsage;
    }
  }
  // One module alone: its end is the end of the simulation.
  module->core.on_finish = [] { sc_core::sc_stop(); };

  signal(SIGINT, on_sigint);
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_progress = wall0;
  const bool progress = isatty(STDERR_FILENO) && !opt.quiet;
  // Slices of simulated time: SIGINT and --until are looked at between them.
  const sc_core::sc_time slice(1, sc_core::SC_MS);
  bool starved = false;
  std::string failure;
  try {
    while (!module->core.finished() && !g_interrupted) {
      sc_core::sc_time step = slice;
      if (until != sc_core::SC_ZERO_TIME) {
        if (sc_core::sc_time_stamp() >= until) break;
        if (until - sc_core::sc_time_stamp() < step) step = until - sc_core::sc_time_stamp();
      }
      sc_core::sc_start(step);
      if (module->core.finished()) break;
      if (!sc_core::sc_pending_activity()) {
        starved = true;
        break;
      }
      if (progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_progress >= std::chrono::seconds(1)) {
          last_progress = now;
          const double wall = std::chrono::duration<double>(now - wall0).count();
          const double sim = sc_core::sc_time_stamp().to_seconds();
          std::fprintf(stderr, "\r[orgsim] simulated %.3f s, %.3f sim-s/s, %.1f MIPS   ", sim,
                       sim / wall, double(module->core.cpu().stats().instructions) / wall / 1e6);
        }
      }
    }
  } catch (const std::exception& e) {
    failure = e.what();
  }
  if (progress) std::fprintf(stderr, "\r%*s\r", 72, "");
  std::fflush(stdout);
  profiler->flush();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  isa::Cpu& cpu = module->core.cpu();
  const double sim_s = sc_core::sc_time_stamp().to_seconds();
  const models::CoreUsage usage = module->core.usage();
  const uint64_t total = usage.busy_cycles + usage.idle_cycles;
  const double usage_pct = total ? 100.0 * double(usage.busy_cycles) / double(total) : 0.0;
  const double mips = wall > 0 ? double(cpu.stats().instructions) / wall / 1e6 : 0.0;

  int status = 0;
  std::string end;
  auto report_fault = [&](const std::string& what, uint32_t pc) {
    const std::string where = isa::describe_address(image, pc);
    std::fprintf(stderr, "orgsim run: %s at PC 0x%08x%s%s%s\n", what.c_str(), pc,
                 where.empty() ? "" : " <", where.c_str(), where.empty() ? "" : ">");
    std::fprintf(stderr, "  insn: %s\n", module->core.describe_pc(pc).c_str());
    std::fputs(module->core.register_dump().c_str(), stderr);
  };
  if (!module->bootrom.error().empty()) {
    std::fprintf(stderr, "orgsim run: %s: boot failed: %s\n", opt.boot.c_str(),
                 module->bootrom.error().c_str());
    status = models::BootRom::kBootErrorExit;
    end = "boot failed";
  } else if (!failure.empty()) {
    std::fprintf(stderr, "orgsim run: simulation error: %s\n", failure.c_str());
    report_fault("stopped", cpu.pc());
    status = isa::kExitTrap;
    end = "error";
  } else if (module->core.finished()) {
    const isa::StopReason r = module->core.stop_reason();
    end = models::stop_reason_name(r);
    switch (r) {
      case isa::StopReason::Exited: status = module->core.exit_code() & 0xFF; break;
      case isa::StopReason::Killed:
        std::fprintf(stderr, "orgsim run: %s\n", cpu.stop_message().c_str());
        status = module->core.exit_code();
        break;
      case isa::StopReason::Fault:
        report_fault(cpu.stop_message(), cpu.fault_pc());
        status = isa::fault_exit_code(cpu.fault_excause());
        break;
      default:
        report_fault(models::stop_reason_name(r), cpu.pc());
        status = isa::kExitTrap;
        break;
    }
  } else if (starved) {
    end = "idle forever";
    report_fault("IDLE with nothing that can wake the core", cpu.pc());
    status = isa::kExitIdle;
  } else if (g_interrupted) {
    end = "interrupted";
    std::fprintf(stderr, "orgsim run: interrupted at %.6f s simulated\n", sim_s);
    status = 130;
  } else {
    end = "time limit";
  }

  if (!opt.out_dir.empty()) {
    if (std::FILE* f = std::fopen((opt.out_dir + "/usage.csv").c_str(), "w")) {
      models::Profiler::write_csv_header(f);
      profiler->write_csv(f, "module");
      std::fclose(f);
    }
    if (std::FILE* f = std::fopen((opt.out_dir + "/summary.json").c_str(), "w")) {
      std::fprintf(
          f,
          "{\n  \"firmware\": \"%s\",\n  \"end\": \"%s\",\n  \"exit_status\": %d,\n"
          "  \"simulated_seconds\": %.9f,\n  \"wall_seconds\": %.3f,\n"
          "  \"instructions\": %" PRIu64 ",\n  \"cycles\": %" PRIu64
          ",\n  \"busy_cycles\": %" PRIu64 ",\n  \"idle_cycles\": %" PRIu64
          ",\n  \"processor_usage_percent\": %.3f,\n  \"cclk_hz\": %.0f,\n"
          "  \"sclk_hz\": %.0f,\n  \"markers\": %zu\n}\n",
          testbench::TraceWriter::escape(opt.boot.empty() ? opt.firmware : opt.boot).c_str(),
          end.c_str(), status, sim_s, wall, cpu.stats().instructions, cpu.stats().cycles,
          usage.busy_cycles, usage.idle_cycles, usage_pct, module->clocks.cclk_hz(),
          module->clocks.sclk_hz(), module->simctl.markers().size());
      std::fclose(f);
    }
  }
  if (!opt.quiet) {
    std::fprintf(stderr,
                 "orgsim run: %s; simulated %.6f s in %.2f s wall, %s instructions, %.1f MIPS, "
                 "processor usage %.1f %%\n",
                 end.c_str(), sim_s, wall, with_commas(cpu.stats().instructions).c_str(), mips,
                 usage_pct);
  }
  return status;
}

}  // namespace orgsim::cli
