// Helpers shared by the orgsim subcommands (cli.h).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli.h"

namespace orgsim::cli {

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  buf[n] = 0;
  std::string path(buf);
  return path.substr(0, path.rfind('/'));
}

std::string orgsim_run_path() {
  // ORGSIM_RUN overrides (another build of the ISS; `orgsim demo` and
  // `orgsim run` without --firmware start it).
  if (const char* env = std::getenv("ORGSIM_RUN"); env && *env) return env;
  // Build tree: testbench/orgsim and isa/orgsim-run; install: side by side.
  const std::string dir = self_dir();
  for (const std::string& candidate : {dir + "/orgsim-run", dir + "/../isa/orgsim-run"}) {
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "orgsim-run";
}

int run_child(const std::vector<std::string>& args, std::string* out) {
  int fds[2] = {-1, -1};
  if (out && pipe(fds) != 0) {
    std::perror("orgsim: pipe");
    return 125;
  }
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
    if (out) {
      close(fds[0]);
      dup2(fds[1], 1);
      close(fds[1]);
    }
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "orgsim: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  if (out) {
    close(fds[1]);
    char buf[4096];
    for (;;) {
      const ssize_t n = read(fds[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      out->append(buf, size_t(n));
    }
    close(fds[0]);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 125;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

std::string with_commas(uint64_t v) {
  std::string d = std::to_string(v), r;
  for (size_t k = 0; k < d.size(); ++k) {
    if (k && (d.size() - k) % 3 == 0) r += ',';
    r += d[k];
  }
  return r;
}

bool make_temp_file(const std::string& stem, std::string* path, int* fd) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string base = std::string(tmp && *tmp ? tmp : "/tmp") + "/" + stem + "-XXXXXX";
  std::vector<char> p(base.begin(), base.end());
  p.push_back(0);
  *fd = mkstemp(p.data());
  if (*fd < 0) return false;
  *path = p.data();
  return true;
}

bool read_whole_file(const std::string& path, std::string* text) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text->append(buf, n);
  std::fclose(f);
  return true;
}

Option split_option(const std::string& arg) {
  Option o;
  o.name = arg;
  const size_t eq = arg.find('=');
  if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
    o.name = arg.substr(0, eq);
    o.value = arg.substr(eq + 1);
    o.inline_value = true;
  }
  return o;
}

bool option_value(const char* cmd, Option& option, int argc, char** argv, int* k) {
  if (option.inline_value) return true;
  if (*k + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n", cmd, option.name.c_str());
    return false;
  }
  option.value = argv[++*k];
  return true;
}

}  // namespace orgsim::cli
