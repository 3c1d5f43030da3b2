// One bare-metal firmware run on a BF537 module of the platform (models/),
// for `orgsim trace` and `orgsim bench vision`: the module is built and run in this program's code,
// in a child process forked from it (SystemC elaborates one design per
// process, and a trace runs the cycle model on and off side by side). The
// child's console goes to a file; its totals come back over a pipe as
// numbers, not as text to parse.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>

#include "cli.h"
#include "orgsim/isa/elf.h"
#include "orgsim/isa/report.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/module/bf537_module.h"

namespace orgsim::cli {
namespace {

struct Totals {
  uint64_t cycles, bundles, instructions;
};

// The child: the module, the run, the exit status orgsim run would give.
[[noreturn]] void child_main(const PlatformRunSpec& spec, int totals_fd) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  int status = 0;
  try {
    isa::ElfImage image;
    std::string error;
    if (!isa::read_elf_file(spec.elf, &image, &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      _exit(isa::kExitLoad);
    }
    models::PropertyStore& props = models::PropertyStore::global();
    for (const auto& [key, value] : spec.properties) props.set(key, value);
    models::Bf537Module module("module");
    const std::vector<std::string> errors = props.unused_errors();
    if (!errors.empty()) {
      for (const std::string& e : errors) std::fprintf(stderr, "%s\n", e.c_str());
      _exit(isa::kExitUsage);
    }
    std::vector<std::string> argv{spec.elf};
    argv.insert(argv.end(), spec.args.begin(), spec.args.end());
    module.load_elf(image, /*virtual_env=*/false, argv);
    module.core.on_finish = [] { sc_core::sc_stop(); };
    const sc_core::sc_time slice(1, sc_core::SC_MS);
    while (!module.core.finished()) {
      sc_core::sc_start(slice);
      if (!module.core.finished() && !sc_core::sc_pending_activity()) {
        std::fprintf(stderr, "IDLE with nothing that can wake the core at PC 0x%08x\n",
                     module.core.cpu().pc());
        _exit(isa::kExitIdle);
      }
    }
    isa::Cpu& cpu = module.core.cpu();
    switch (module.core.stop_reason()) {
      case isa::StopReason::Exited: status = module.core.exit_code() & 0xFF; break;
      case isa::StopReason::Fault:
        std::fprintf(stderr, "%s at PC 0x%08x\n", cpu.stop_message().c_str(), cpu.fault_pc());
        status = isa::fault_exit_code(cpu.fault_excause());
        break;
      default:
        std::fprintf(stderr, "stopped (%s) at PC 0x%08x\n", cpu.stop_message().c_str(), cpu.pc());
        status = isa::kExitTrap;
        break;
    }
    const Totals t{cpu.stats().cycles, cpu.stats().bundles, cpu.stats().instructions};
    std::fflush(stdout);
    if (write(totals_fd, &t, sizeof t) != ssize_t(sizeof t)) status = isa::kExitTrap;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    status = isa::kExitTrap;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(status);
}

}  // namespace

bool platform_start(const PlatformRunSpec& spec, PlatformChild* c) {
  int fo = -1, fe = -1, pipe_fds[2];
  if (!make_temp_file("orgsim-platform", &c->out_path, &fo) ||
      !make_temp_file("orgsim-platform", &c->err_path, &fe) || pipe(pipe_fds) != 0) {
    std::perror("orgsim: platform run");
    return false;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  c->pid = fork();
  if (c->pid < 0) {
    std::perror("orgsim: fork");
    return false;
  }
  if (c->pid == 0) {
    close(pipe_fds[0]);
    dup2(fo, 1);
    dup2(fe, 2);
    close(fo);
    close(fe);
    child_main(spec, pipe_fds[1]);
  }
  close(pipe_fds[1]);
  close(fo);
  close(fe);
  c->totals_fd = pipe_fds[0];
  return true;
}

int platform_wait(PlatformChild* c, PlatformResult* r) {
  Totals t{};
  size_t got = 0;
  while (got < sizeof t) {
    const ssize_t n = read(c->totals_fd, reinterpret_cast<char*>(&t) + got, sizeof t - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += size_t(n);
  }
  close(c->totals_fd);
  int status = 0;
  const pid_t w = waitpid(c->pid, &status, 0);
  read_whole_file(c->out_path, &r->console);
  read_whole_file(c->err_path, &r->errors);
  unlink(c->out_path.c_str());
  unlink(c->err_path.c_str());
  r->have_totals = got == sizeof t;
  r->cycles = t.cycles;
  r->bundles = t.bundles;
  r->instructions = t.instructions;
  if (w < 0) return r->status = 125;
  r->status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r->status;
}

int platform_run(const PlatformRunSpec& spec, PlatformResult* r) {
  PlatformChild child;
  if (!platform_start(spec, &child)) {
    r->errors = "cannot start the platform run\n";
    return r->status = 125;
  }
  return platform_wait(&child, r);
}

}  // namespace orgsim::cli
