// `orgsim run CONFIG.yaml`: an organism of BF537 modules on Ethernet from a
// configuration file (docs/config.md), with its outputs in a folder.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/gdb/gdb_server.h"
#include "orgsim/testbench/config.h"
#include "orgsim/testbench/organism.h"

namespace orgsim::cli {
namespace {

constexpr const char* kUsage =
    "usage: orgsim run CONFIG.yaml [--until TIME] [--out DIR] [--seed N] [--set KEY=VALUE ...]\n"
    "\n"
    "Runs an organism: the modules, links, switch and faults CONFIG.yaml describes\n"
    "(docs/config.md), and writes trace.json, ethernet.pcap, usage.csv, console-m<id>.txt,\n"
    "summary.txt and summary.json into DIR (default out/<configuration name>).\n"
    "  --until TIME          simulated time to run (organism.until)\n"
    "  --seed N              seed of frame loss and corruption (organism.seed)\n"
    "  --set KEY=VALUE       a configuration key (modules.2.cclk=250MHz, links.l1.drop=0.01)\n"
    "                        or a model property (m1.core.quantum=500ns)\n"
    "  --sync-quantum TIME   organism synchronisation window (organism.sync_quantum)\n"
    "  --firmware-dir DIR    where firmware names are looked up after the configuration's\n"
    "                        folder (default: the build's bfin-elf firmware folder)\n"
    "  --gdb ID=PORT         wait for bfin-elf-gdb on 127.0.0.1:PORT for module ID before\n"
    "                        running (repeatable); while gdb holds a core, simulated time\n"
    "                        stops for the whole organism\n"
    "  --check               read and check the configuration, build the models, run nothing\n"
    "  --quiet               no summary on stderr\n"
    "Exit status: 0; 125 for a bad configuration or option; a module's fault code when one "
    "faults;\n"
    "130 when interrupted (outputs are still written).\n";

volatile std::sig_atomic_t g_interrupted = 0;
void on_sigint(int) { g_interrupted = 1; }

bool make_dirs(const std::string& path) {
  std::string partial;
  for (size_t k = 0; k <= path.size(); ++k) {
    if (k == path.size() || path[k] == '/') {
      if (!partial.empty()) mkdir(partial.c_str(), 0777);
    }
    if (k < path.size()) partial += path[k];
  }
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

int cmd_run_organism(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  std::string file, out_dir;
  bool quiet = false, check_only = false;
  testbench::ParseOptions options;
  std::vector<std::pair<unsigned, int>> gdb_ports;
  options.firmware_dirs.push_back(std::string(ORGSIM_DEFAULT_BFIN_DIR) + "/firmware");
  for (int k = 0; k < argc; ++k) {
    std::string a = argv[k];
    std::string value;
    const size_t eq = a.find('=');
    const bool inline_value = a.rfind("--", 0) == 0 && eq != std::string::npos;
    if (inline_value) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
    }
    auto need = [&]() {
      if (inline_value) return true;
      if (k + 1 >= argc) {
        std::fprintf(stderr, "orgsim run: %s needs a value\n", a.c_str());
        return false;
      }
      value = argv[++k];
      return true;
    };
    if (a == "--until") {
      if (!need()) return isa::kExitUsage;
      options.overrides.emplace_back("organism.until", value);
    } else if (a == "--seed") {
      if (!need()) return isa::kExitUsage;
      options.overrides.emplace_back("organism.seed", value);
    } else if (a == "--sync-quantum") {
      if (!need()) return isa::kExitUsage;
      options.overrides.emplace_back("organism.sync_quantum", value);
    } else if (a == "--out") {
      if (!need()) return isa::kExitUsage;
      out_dir = value;
    } else if (a == "--firmware-dir") {
      if (!need()) return isa::kExitUsage;
      options.firmware_dirs.insert(options.firmware_dirs.begin(), value);
    } else if (a == "--set") {
      if (!need()) return isa::kExitUsage;
      const size_t e = value.find('=');
      if (e == std::string::npos || e == 0) {
        std::fprintf(stderr, "orgsim run: --set takes KEY=VALUE, not '%s'\n", value.c_str());
        return isa::kExitUsage;
      }
      options.overrides.emplace_back(value.substr(0, e), value.substr(e + 1));
    } else if (a == "--gdb") {
      if (!need()) return isa::kExitUsage;
      unsigned id = 0;
      int port = -1;
      char tail = 0;
      if (std::sscanf(value.c_str(), "%u=%d%c", &id, &port, &tail) != 2 || port < 0 ||
          port > 65535) {
        std::fprintf(stderr, "orgsim run: --gdb takes MODULE_ID=PORT, not '%s'\n", value.c_str());
        return isa::kExitUsage;
      }
      gdb_ports.emplace_back(id, port);
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--check") {
      check_only = true;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a.rfind("--", 0) == 0 || !file.empty()) {
      std::fprintf(stderr, "orgsim run: unknown option %s\n%s", a.c_str(), kUsage);
      return isa::kExitUsage;
    } else {
      file = a;
    }
  }
  if (file.empty()) {
    std::fputs(kUsage, stderr);
    return isa::kExitUsage;
  }

  testbench::OrganismConfig config;
  try {
    config = testbench::load_config(file, options);
  } catch (const testbench::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    std::fprintf(stderr, "orgsim run: %zu problem%s in %s; nothing was simulated\n",
                 e.messages().size(), e.messages().size() == 1 ? "" : "s", file.c_str());
    return isa::kExitUsage;
  }
  if (out_dir.empty()) out_dir = "out/" + config.name;
  if (!make_dirs(out_dir)) {
    std::fprintf(stderr, "orgsim run: cannot create the output folder %s\n", out_dir.c_str());
    return isa::kExitUsage;
  }

  std::unique_ptr<testbench::Organism> organism;
  try {
    organism = std::make_unique<testbench::Organism>(config, out_dir);
  } catch (const testbench::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    std::fprintf(stderr, "orgsim run: %s: nothing was simulated\n", file.c_str());
    return isa::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orgsim run: %s: %s; nothing was simulated\n", file.c_str(), e.what());
    return isa::kExitUsage;
  }
  if (check_only) {
    std::printf("%s: %zu modules, %zu links%s, lookahead %s; configuration is valid\n",
                file.c_str(), config.modules.size(), config.links.size(),
                config.switch_config.present ? ", a switch" : "",
                organism->lookahead().to_string().c_str());
    return 0;
  }

  std::vector<std::unique_ptr<models::GdbServer>> debuggers;
  for (const auto& [id, port] : gdb_ports) {
    testbench::Organism::Module* m = organism->module(id);
    if (!m) {
      std::fprintf(stderr, "orgsim run: --gdb %u=%d: there is no module %u\n", id, port, id);
      return isa::kExitUsage;
    }
    try {
      debuggers.push_back(std::make_unique<models::GdbServer>(*m->model, uint16_t(port)));
      std::fprintf(stderr, "orgsim run: module %u waits for gdb on 127.0.0.1:%u\n", id,
                   debuggers.back()->port());
      debuggers.back()->wait_for_client();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orgsim run: --gdb %u=%d: %s\n", id, port, e.what());
      return isa::kExitUsage;
    }
  }

  signal(SIGINT, on_sigint);
  const auto wall0 = std::chrono::steady_clock::now();
  std::string failure;
  try {
    organism->run(&g_interrupted, isatty(STDERR_FILENO) && !quiet);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  int status = organism->finish(wall);
  if (!failure.empty()) {
    std::fprintf(stderr, "orgsim run: simulation error: %s\n", failure.c_str());
    status = isa::kExitTrap;
  }
  for (auto& m : organism->modules()) {
    if (m.fault) std::fprintf(stderr, "orgsim run: %s", m.fault_report.c_str());
  }
  if (g_interrupted) {
    std::fprintf(stderr, "orgsim run: interrupted at %.6f s simulated; outputs written\n",
                 sc_core::sc_time_stamp().to_seconds());
  }
  if (!quiet) {
    std::fputs(organism->summary_text().c_str(), stderr);
    std::fprintf(stderr, "orgsim run: outputs in %s\n", out_dir.c_str());
  }
  return status;
}

}  // namespace orgsim::cli
