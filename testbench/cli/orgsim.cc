// orgsim: the command-line front end of the platform. Subcommands:
//   orgsim run [orgsim-run options] prog.elf [args...]   run one ELF on the ISS
//   orgsim demo                                           the main job (see --help)
//   orgsim help | --help, orgsim version
// `run` hands over to orgsim-run, installed beside this binary, so both tools
// behave identically.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: orgsim <command> [options]\n"
    "\n"
    "commands:\n"
    "  run [--environment virtual|operating] [--sandbox DIR] [--max-insns N]\n"
    "      [--trace FILE] prog.elf [args...]\n"
    "                 run a bfin-elf program on the simulated BF537 core\n"
    "  demo [--bfin-dir DIR]\n"
    "                 the main job: the cross-compiled demo programs on the\n"
    "                 simulated core, with their output\n"
    "  version        print the version\n"
    "  help           this text\n"
    "\n"
    "Exit status: that of the simulated program, or orgsim-run's fault codes\n"
    "(see `orgsim-run --help` and docs/isa.md).\n";

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  buf[n] = 0;
  std::string path(buf);
  return path.substr(0, path.rfind('/'));
}

std::string orgsim_run_path() {
  // Build tree: testbench/orgsim and isa/orgsim-run; install: side by side.
  const std::string dir = self_dir();
  for (const std::string& candidate : {dir + "/orgsim-run", dir + "/../isa/orgsim-run"}) {
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "orgsim-run";
}

int run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid < 0) {
    std::perror("orgsim: fork");
    return 125;
  }
  if (pid == 0) {
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "orgsim: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 125;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

int cmd_run(int argc, char** argv) {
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
  const int status = run_child({orgsim_run_path(), "--max-insns", "100000000", hello});
  std::printf("orgsim demo: program exited with status %d\n", status);
  return status;
}

}  // namespace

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
  std::fprintf(stderr, "orgsim: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
  return 125;
}
