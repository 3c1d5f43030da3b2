// `orgsim run CONFIG.yaml`: an organism of BF537 modules on Ethernet from a
// configuration file (docs/config.md), with its outputs in a folder.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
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
#include "orgsim/testbench/mpi_exchange.h"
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
    "  --ranks N             split the organism over N MPI ranks (starts mpirun; the outputs\n"
    "                        are the same bytes as one process's, docs/scale.md)\n"
    "  --check               read and check the configuration, build the models, run nothing\n"
    "  --quiet               no summary on stderr\n"
    "Exit status: 0; 125 for a bad configuration or option; a module's fault code when one "
    "faults;\n"
    "130 when interrupted (outputs are still written); 3 when a rank was lost.\n";

// A rank of a distributed run was lost (killed, crashed).
constexpr int kExitRankLost = 3;

volatile std::sig_atomic_t g_interrupted = 0;
void on_sigint(int) { g_interrupted = 1; }

// A rank that mpirun terminates (because another rank was lost) leaves a
// mark, so the launcher can tell the lost rank from the ones stopped after it.
char g_terminated_path[4096];
void on_sigterm(int) {
  const int fd = open(g_terminated_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) close(fd);
  _exit(143);
}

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

std::string pid_path(const std::string& out_dir, int rank) {
  return out_dir + "/pid.rank" + std::to_string(rank) + ".part";
}

// Which process is which rank (the tests kill one; the launcher names it).
void write_pid_file(const std::string& out_dir, int rank) {
  if (std::FILE* f = std::fopen(pid_path(out_dir, rank).c_str(), "w")) {
    std::fprintf(f, "%d\n", int(getpid()));
    std::fclose(f);
  }
}

// `orgsim run CONFIG --ranks N`: starts mpirun with this program as its N
// ranks, with the options a container or CI needs (root allowed,
// oversubscription, shared memory only), and when a rank did not finish,
// merges what every rank had completed and names the lost rank.
int launch_ranks(int ranks, int argc, char** argv, const testbench::OrganismConfig& config,
                 const std::string& out_dir, bool quiet) {
  testbench::Partition partition;
  try {
    partition = testbench::make_partition(config, ranks);
  } catch (const testbench::ConfigError& e) {
    for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
    return isa::kExitUsage;
  }
  for (int r = 0; r < ranks; ++r) std::remove(pid_path(out_dir, r).c_str());
  std::vector<std::string> args{"mpirun",
                                "-n",
                                std::to_string(ranks),
                                "--oversubscribe",
                                "--bind-to",
                                "none",
                                "--mca",
                                "btl",
                                "self,vader",
                                "--mca",
                                "btl_vader_single_copy_mechanism",
                                "none",
                                self_dir() + "/orgsim",
                                "run"};
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--ranks") {
      ++k;
      continue;
    }
    if (a.rfind("--ranks=", 0) == 0) continue;
    args.push_back(a);
  }
  if (std::find(args.begin(), args.end(), "--out") == args.end()) {
    args.push_back("--out");
    args.push_back(out_dir);
  }
  // Open MPI refuses root unless told twice; orgsim says it, not the user.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  setenv("OMPI_MCA_btl_base_warn_component_unused", "0", 1);
  const int status = run_child(args);
  // A run whose ranks all finished leaves no part files behind. A rank that
  // did not finish and was not terminated by mpirun is the one lost.
  std::vector<int> unfinished, terminated;
  for (int r = 0; r < ranks; ++r) {
    auto exists = [&](const char* what) {
      struct stat st {};
      return stat((out_dir + "/" + what + ".rank" + std::to_string(r) + ".part").c_str(), &st) == 0;
    };
    if (!exists("progress") || exists("summary")) continue;
    (exists("terminated") ? terminated : unfinished).push_back(r);
  }
  if (unfinished.empty() && terminated.empty()) return status;
  if (unfinished.empty()) unfinished = terminated;
  // A rank was lost: the outputs up to what every rank had completed.
  sc_core::sc_time complete = sc_core::sc_max_time();
  for (int r = 0; r < ranks; ++r) {
    if (std::FILE* f =
            std::fopen((out_dir + "/progress.rank" + std::to_string(r) + ".part").c_str(), "r")) {
      unsigned long long ps = 0;
      if (std::fscanf(f, "%llu", &ps) == 1 && sc_core::sc_time::from_value(ps) < complete) {
        complete = sc_core::sc_time::from_value(ps);
      }
      std::fclose(f);
    } else {
      complete = sc_core::SC_ZERO_TIME;
    }
  }
  std::string lost;
  for (int r : unfinished) {
    std::string ids;
    for (const testbench::ModuleConfig& m : config.modules) {
      if (partition.module_rank.at(m.id) == r)
        ids += (ids.empty() ? "" : ", ") + std::to_string(m.id);
    }
    if (config.switch_config.present && partition.switch_rank == r) {
      ids += (ids.empty() ? "" : ", ") + std::string("switch ") + config.switch_config.name;
    }
    lost += (lost.empty() ? "" : "; ") + std::string("rank ") + std::to_string(r) + " (modules " +
            (ids.empty() ? "none" : ids) + ")";
  }
  std::fprintf(stderr,
               "orgsim run: the run ended without %s (mpirun exit status %d); the outputs hold "
               "what every rank had completed, up to %.6f s simulated\n",
               lost.c_str(), status, complete.to_seconds());
  partition.rank = -1;  // merge only
  try {
    testbench::Organism merger(config, out_dir, partition, nullptr);
    std::string error;
    merger.merge_parts(ranks, 0, complete, "lost " + lost, &error);
    if (!error.empty()) std::fprintf(stderr, "orgsim run: merge: %s\n", error.c_str());
    if (!quiet) std::fputs(merger.summary_text().c_str(), stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orgsim run: merging the parts failed: %s\n", e.what());
  }
  for (int r = 0; r < ranks; ++r) {
    std::remove(pid_path(out_dir, r).c_str());
    std::remove((out_dir + "/terminated.rank" + std::to_string(r) + ".part").c_str());
  }
  return kExitRankLost;
}

}  // namespace

int cmd_run_organism(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  std::string file, out_dir;
  bool quiet = false, check_only = false;
  int ranks = 1;
  testbench::ParseOptions options;
  std::vector<std::pair<unsigned, int>> gdb_ports;
  options.firmware_dirs.push_back(std::string(ORGSIM_DEFAULT_BFIN_DIR) + "/firmware");
  for (int k = 0; k < argc; ++k) {
    std::string a = argv[k];
    Option option = split_option(a);
    a = option.name;
    std::string& value = option.value;
    auto need = [&]() { return option_value("orgsim run", option, argc, argv, &k); };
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
    } else if (a == "--ranks") {
      if (!need()) return isa::kExitUsage;
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (!end || *end || n < 1 || n > 1024) {
        std::fprintf(stderr, "orgsim run: --ranks takes a number of MPI ranks, not '%s'\n",
                     value.c_str());
        return isa::kExitUsage;
      }
      ranks = int(n);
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

  if (ranks > 1) return launch_ranks(ranks, argc, argv, config, out_dir, quiet);

  // Under mpirun: this process is one rank of a distributed run.
  std::unique_ptr<testbench::MpiExchange> mpi;
  testbench::Partition partition;
  if (testbench::MpiExchange::launched_by_mpirun()) {
    mpi = std::make_unique<testbench::MpiExchange>(nullptr, nullptr);
    if (mpi->size() > 1) {
      try {
        partition = testbench::make_partition(config, mpi->size());
      } catch (const testbench::ConfigError& e) {
        if (mpi->rank() == 0) {
          for (const std::string& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
        }
        return isa::kExitUsage;
      }
      partition.rank = mpi->rank();
      write_pid_file(out_dir, mpi->rank());
      std::snprintf(g_terminated_path, sizeof g_terminated_path, "%s/terminated.rank%d.part",
                    out_dir.c_str(), mpi->rank());
      std::remove(g_terminated_path);
      signal(SIGTERM, on_sigterm);
    }
  }
  const bool distributed = partition.distributed();
  const bool rank0 = partition.rank == 0;

  std::unique_ptr<testbench::Organism> organism;
  std::string build_error;
  try {
    organism = std::make_unique<testbench::Organism>(config, out_dir, partition,
                                                     distributed ? mpi.get() : nullptr);
  } catch (const testbench::ConfigError& e) {
    for (const std::string& m : e.messages()) build_error += m + "\n";
  } catch (const std::exception& e) {
    build_error = std::string(e.what()) + "\n";
  }
  // Every rank builds its part; all go on only if all could.
  const bool all_built = distributed ? mpi->all_ok(build_error.empty()) : build_error.empty();
  if (!all_built) {
    if (!build_error.empty()) {
      std::fprintf(stderr, "%s", build_error.c_str());
      std::fprintf(stderr, "orgsim run: %s: nothing was simulated\n", file.c_str());
    }
    return isa::kExitUsage;
  }
  if (check_only) {
    if (rank0) {
      std::printf("%s: %zu modules, %zu links%s, lookahead %s; configuration is valid\n",
                  file.c_str(), config.modules.size(), config.links.size(),
                  config.switch_config.present ? ", a switch" : "",
                  organism->lookahead().to_string().c_str());
    }
    return 0;
  }

  std::vector<std::unique_ptr<models::GdbServer>> debuggers;
  for (const auto& [id, port] : gdb_ports) {
    testbench::Organism::Module* m = organism->module(id);
    if (!m) {
      std::fprintf(stderr, "orgsim run: --gdb %u=%d: there is no module %u\n", id, port, id);
      return isa::kExitUsage;
    }
    if (!m->local) continue;  // its rank serves it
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
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  int status = organism->finish(wall);
  if (!failure.empty()) {
    std::fprintf(stderr, "orgsim run: %ssimulation error: %s\n",
                 distributed ? ("rank " + std::to_string(partition.rank) + ": ").c_str() : "",
                 failure.c_str());
    return isa::kExitTrap;  // a distributed run: the launcher merges what was complete
  }
  if (distributed) {
    mpi->barrier();  // every rank's parts are complete
    wall = mpi->max_over_ranks(wall);
    if (rank0) {
      std::string error;
      status = organism->merge_parts(partition.ranks, wall, sc_core::sc_max_time(),
                                     organism->ending(), &error);
      if (!error.empty()) std::fprintf(stderr, "orgsim run: merge: %s\n", error.c_str());
      std::remove(pid_path(out_dir, 0).c_str());
    }
    std::remove(pid_path(out_dir, partition.rank).c_str());
    status = mpi->broadcast_status(status);
  }
  for (auto& m : organism->modules()) {
    if (m.local && m.fault) std::fprintf(stderr, "orgsim run: %s", m.fault_report.c_str());
  }
  if (g_interrupted && rank0) {
    std::fprintf(stderr, "orgsim run: interrupted at %.6f s simulated; outputs written\n",
                 sc_core::sc_time_stamp().to_seconds());
  }
  if (!quiet && rank0) {
    std::fputs(organism->summary_text().c_str(), stderr);
    std::fprintf(stderr, "orgsim run: outputs in %s\n", out_dir.c_str());
  }
  return status;
}

}  // namespace orgsim::cli
