// Host services for programs linked against newlib's libgloss (bfin): the
// "virtual environment" system calls. A program issues EXCPT 0 with P0 = call
// number (libgloss/syscall.h) and R0 = address of a block of 32-bit
// arguments; the result comes back in R0, a second result in R1 and the
// target (newlib) errno in R2.
//
// File access is confined to a sandbox directory: guest paths, absolute or
// relative, are resolved beneath it and any path that would leave it (a ".."
// component, a symlink pointing outside) is refused. Without a sandbox every
// path-based call fails with EACCES. Descriptors 0, 1 and 2 are the host's.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace orgsim::isa {

class Cpu;

// libgloss/syscall.h numbers.
enum LibglossSyscall : uint32_t {
  GLOSS_exit = 1,
  GLOSS_open = 2,
  GLOSS_close = 3,
  GLOSS_read = 4,
  GLOSS_write = 5,
  GLOSS_lseek = 6,
  GLOSS_unlink = 7,
  GLOSS_getpid = 8,
  GLOSS_kill = 9,
  GLOSS_fstat = 10,
  GLOSS_argvlen = 12,
  GLOSS_argv = 13,
  GLOSS_chdir = 14,
  GLOSS_stat = 15,
  GLOSS_chmod = 16,
  GLOSS_utime = 17,
  GLOSS_time = 18,
  GLOSS_gettimeofday = 19,
  GLOSS_times = 20,
  GLOSS_link = 21,
  GLOSS_argc = 22,
  GLOSS_argnlen = 23,
  GLOSS_argn = 24,
};

// The pid a guest sees; kill() of it ends the simulation as if by that signal.
constexpr uint32_t kGuestPid = 42;

class HostSyscalls {
 public:
  // `argv` is what the guest sees as argv (argv[0] = program name).
  // `sandbox` empty: no file system access.
  HostSyscalls(std::vector<std::string> argv, std::string sandbox);
  ~HostSyscalls();
  HostSyscalls(const HostSyscalls&) = delete;
  HostSyscalls& operator=(const HostSyscalls&) = delete;

  // Installs this object as the core's syscall hook.
  void attach(Cpu& cpu);
  // Serves the call described by the core's registers. Always returns true
  // (unknown calls fail with ENOSYS); exit and kill-self stop the core.
  bool handle(Cpu& cpu);

  // One line per call ("open("x", 0x0) = 3 (errno 0)") when set.
  void set_trace(std::FILE* trace) { trace_ = trace; }
  // False when the sandbox directory could not be opened; see error().
  bool ok() const { return root_fd_ >= 0 || sandbox_.empty(); }
  const std::string& error() const { return error_; }

 private:
  struct Result {
    int32_t value = -1;
    int32_t value2 = 0;
    int host_errno = 0;  // translated to newlib numbering when stored
  };
  Result dispatch(Cpu& cpu, uint32_t nr, const uint32_t* a);
  Result do_open(Cpu& cpu, uint32_t path, uint32_t flags);
  Result do_read(Cpu& cpu, uint32_t fd, uint32_t buf, uint32_t len);
  Result do_write(Cpu& cpu, uint32_t fd, uint32_t buf, uint32_t len);
  Result do_stat(Cpu& cpu, uint32_t path, uint32_t buf);
  Result do_fstat(Cpu& cpu, uint32_t fd, uint32_t buf);
  Result do_unlink(Cpu& cpu, uint32_t path);
  Result do_argv(Cpu& cpu, uint32_t buf, uint32_t size);
  bool guest_string(Cpu& cpu, uint32_t addr, std::string* out);
  bool store_stat(Cpu& cpu, uint32_t addr, const void* host_stat);
  // Opens `guest_path` beneath the sandbox; -1 with errno set on failure.
  int open_beneath(const std::string& guest_path, int flags, unsigned mode);
  // Opens the directory holding `guest_path`'s last component beneath the
  // sandbox and stores that component in *leaf.
  int open_parent(const std::string& guest_path, std::string* leaf);
  int host_fd(uint32_t guest_fd) const;

  std::vector<std::string> argv_;
  std::string sandbox_;
  std::string error_;
  int root_fd_ = -1;
  std::vector<int> fds_;  // guest fd -> host fd, -1 when free
  std::FILE* trace_ = nullptr;
};

// newlib errno value for a host errno.
uint32_t to_newlib_errno(int host_errno);

}  // namespace orgsim::isa
