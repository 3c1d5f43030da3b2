#include "orgsim/isa/syscalls.h"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "orgsim/isa/cpu.h"

namespace orgsim::isa {

namespace {

constexpr unsigned kMaxGuestFds = 64;
constexpr uint32_t kMaxPath = 4096;
constexpr uint32_t kChunk = 16384;

// newlib's open flags (newlib/libc/include/sys/_default_fcntl.h).
constexpr uint32_t NL_O_APPEND = 0x0008, NL_O_CREAT = 0x0200, NL_O_TRUNC = 0x0400,
                   NL_O_EXCL = 0x0800, NL_O_SYNC = 0x2000, NL_O_NONBLOCK = 0x4000,
                   NL_O_NOCTTY = 0x8000;

int host_open_flags(uint32_t f) {
  int h = int(f & 3);  // O_RDONLY/O_WRONLY/O_RDWR agree
  if (f & NL_O_APPEND) h |= O_APPEND;
  if (f & NL_O_CREAT) h |= O_CREAT;
  if (f & NL_O_TRUNC) h |= O_TRUNC;
  if (f & NL_O_EXCL) h |= O_EXCL;
  if (f & NL_O_SYNC) h |= O_SYNC;
  if (f & NL_O_NONBLOCK) h |= O_NONBLOCK;
  if (f & NL_O_NOCTTY) h |= O_NOCTTY;
  return h;
}

const char* call_name(uint32_t nr) {
  switch (nr) {
    case GLOSS_exit: return "exit";
    case GLOSS_open: return "open";
    case GLOSS_close: return "close";
    case GLOSS_read: return "read";
    case GLOSS_write: return "write";
    case GLOSS_lseek: return "lseek";
    case GLOSS_unlink: return "unlink";
    case GLOSS_getpid: return "getpid";
    case GLOSS_kill: return "kill";
    case GLOSS_fstat: return "fstat";
    case GLOSS_argvlen: return "argvlen";
    case GLOSS_argv: return "argv";
    case GLOSS_stat: return "stat";
    case GLOSS_time: return "time";
    case GLOSS_gettimeofday: return "gettimeofday";
    case GLOSS_times: return "times";
    case GLOSS_argc: return "argc";
    case GLOSS_argnlen: return "argnlen";
    case GLOSS_argn: return "argn";
    default: return "unknown";
  }
}

void put32(uint8_t* p, uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = uint8_t(v >> (8 * k));
}
void put16(uint8_t* p, uint32_t v) {
  p[0] = uint8_t(v);
  p[1] = uint8_t(v >> 8);
}

// A path is acceptable to the lexical fallback when no component is "..".
bool lexically_beneath(const std::string& rel) {
  size_t start = 0;
  while (start <= rel.size()) {
    size_t end = rel.find('/', start);
    if (end == std::string::npos) end = rel.size();
    if (rel.compare(start, end - start, "..") == 0 && end - start == 2) return false;
    start = end + 1;
  }
  return true;
}

// Guest path -> path relative to the sandbox root ("" means the root).
std::string relative_path(const std::string& guest) {
  size_t k = 0;
  while (k < guest.size() && guest[k] == '/') ++k;
  std::string rel = guest.substr(k);
  return rel.empty() ? std::string(".") : rel;
}

}  // namespace

uint32_t to_newlib_errno(int e) {
  // Linux and newlib agree on 1..34 (EPERM..ERANGE); the rest differ.
  if (e >= 1 && e <= 34) return uint32_t(e);
  switch (e) {
    case EDEADLK: return 45;
    case ENAMETOOLONG: return 91;
    case ENOLCK: return 46;
    case ENOSYS: return 88;
    case ENOTEMPTY: return 90;
    case ELOOP: return 92;
    case ENOMSG: return 35;
    case EIDRM: return 36;
    case ENOSTR: return 60;
    case ENODATA: return 61;
    case ETIME: return 62;
    case ENOSR: return 63;
    case ENOLINK: return 67;
    case EPROTO: return 71;
    case EMULTIHOP: return 74;
    case EBADMSG: return 77;
    case EOVERFLOW: return 139;
    case EILSEQ: return 138;
    case ENOTSOCK: return 108;
    case EOPNOTSUPP: return 95;
    case ETIMEDOUT: return 116;
    case ECANCELED: return 140;
    default: return 5;  // EIO
  }
}

HostSyscalls::HostSyscalls(std::vector<std::string> argv, std::string sandbox)
    : argv_(std::move(argv)), sandbox_(std::move(sandbox)), fds_(kMaxGuestFds, -1) {
  fds_[0] = 0;
  fds_[1] = 1;
  fds_[2] = 2;
  if (!sandbox_.empty()) {
    root_fd_ = ::open(sandbox_.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
    if (root_fd_ < 0) error_ = "cannot open sandbox " + sandbox_ + ": " + std::strerror(errno);
  }
}

HostSyscalls::~HostSyscalls() {
  for (unsigned n = 3; n < fds_.size(); ++n) {
    if (fds_[n] >= 0) ::close(fds_[n]);
  }
  if (root_fd_ >= 0) ::close(root_fd_);
}

void HostSyscalls::attach(Cpu& cpu) {
  cpu.hooks().syscall_context = this;
  cpu.hooks().syscall = [](void* self, Cpu& c) {
    return static_cast<HostSyscalls*>(self)->handle(c);
  };
}

int HostSyscalls::host_fd(uint32_t guest_fd) const {
  return guest_fd < fds_.size() ? fds_[guest_fd] : -1;
}

bool HostSyscalls::guest_string(Cpu& cpu, uint32_t addr, std::string* out) {
  out->clear();
  for (uint32_t k = 0; k < kMaxPath; ++k) {
    uint8_t c;
    if (!cpu.mem.read_block(addr + k, &c, 1)) return false;
    if (c == 0) return true;
    out->push_back(char(c));
  }
  return false;
}

int HostSyscalls::open_beneath(const std::string& guest_path, int flags, unsigned mode) {
  if (root_fd_ < 0) {
    errno = EACCES;
    return -1;
  }
  const std::string rel = relative_path(guest_path);
  open_how how{};
  how.flags = uint64_t(flags | O_CLOEXEC);
  how.mode = (flags & O_CREAT) ? mode : 0;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  long fd = ::syscall(SYS_openat2, root_fd_, rel.c_str(), &how, sizeof how);
  if (fd >= 0 || errno != ENOSYS) {
    if (fd < 0 && errno == EXDEV) errno = EACCES;  // escape attempt
    return int(fd);
  }
  // Kernels without openat2: refuse ".." and symlinks in any component.
  if (!lexically_beneath(rel)) {
    errno = EACCES;
    return -1;
  }
  return ::openat(root_fd_, rel.c_str(), flags | O_CLOEXEC | O_NOFOLLOW, mode);
}

int HostSyscalls::open_parent(const std::string& guest_path, std::string* leaf) {
  std::string rel = relative_path(guest_path);
  while (rel.size() > 1 && rel.back() == '/') rel.pop_back();
  const size_t slash = rel.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : rel.substr(0, slash);
  *leaf = slash == std::string::npos ? rel : rel.substr(slash + 1);
  if (*leaf == ".." || *leaf == "." || leaf->empty()) {
    errno = EACCES;
    return -1;
  }
  return open_beneath(dir, O_PATH | O_DIRECTORY, 0);
}

bool HostSyscalls::handle(Cpu& cpu) {
  const uint32_t nr = cpu.preg(0);
  const uint32_t block = cpu.dreg(0);
  uint32_t a[6] = {};
  for (unsigned k = 0; k < 6; ++k) {
    uint8_t raw[4];
    if (cpu.mem.read_block(block + 4 * k, raw, 4)) {
      a[k] = uint32_t(raw[0]) | uint32_t(raw[1]) << 8 | uint32_t(raw[2]) << 16 |
             uint32_t(raw[3]) << 24;
    }
  }
  if (nr == GLOSS_exit) {
    if (trace_) std::fprintf(trace_, "syscall exit(%d)\n", int32_t(a[0]));
    std::fflush(stdout);
    cpu.stop(StopReason::Exited, int(a[0] & 0xFF), "exit(" + std::to_string(int32_t(a[0])) + ")");
  }
  if (nr == GLOSS_kill && a[0] == kGuestPid) {
    std::fflush(stdout);
    cpu.stop(StopReason::Killed, int(a[1] & 0x7F),
             "killed by signal " + std::to_string(a[1]) + " (kill of own pid)");
  }
  const Result r = dispatch(cpu, nr, a);
  const uint32_t err = r.value == -1 && r.host_errno ? to_newlib_errno(r.host_errno) : 0;
  if (trace_) {
    std::fprintf(trace_, "syscall %s(%#x, %#x, %#x) = %d (errno %u)\n", call_name(nr), a[0], a[1],
                 a[2], r.value, err);
  }
  cpu.set_dreg(0, uint32_t(r.value));
  cpu.set_dreg(1, uint32_t(r.value2));
  cpu.set_dreg(2, err);
  return true;
}

HostSyscalls::Result HostSyscalls::dispatch(Cpu& cpu, uint32_t nr, const uint32_t* a) {
  Result r;
  switch (nr) {
    case GLOSS_open: return do_open(cpu, a[0], a[1]);
    case GLOSS_close: {
      const int h = host_fd(a[0]);
      if (h < 0) {
        r.host_errno = EBADF;
      } else if (a[0] <= 2) {
        r.value = 0;  // the host's standard streams stay open
      } else {
        r.value = ::close(h);
        if (r.value < 0) r.host_errno = errno;
        fds_[a[0]] = -1;
      }
      return r;
    }
    case GLOSS_read: return do_read(cpu, a[0], a[1], a[2]);
    case GLOSS_write: return do_write(cpu, a[0], a[1], a[2]);
    case GLOSS_lseek: {
      const int h = host_fd(a[0]);
      if (h < 0) {
        r.host_errno = EBADF;
        return r;
      }
      const off_t pos = ::lseek(h, off_t(int32_t(a[1])), int(a[2]));
      if (pos < 0) {
        r.host_errno = errno;
      } else if (pos > 0x7FFFFFFF) {
        r.host_errno = EOVERFLOW;
      } else {
        r.value = int32_t(pos);
      }
      return r;
    }
    case GLOSS_unlink: return do_unlink(cpu, a[0]);
    case GLOSS_getpid: r.value = int32_t(kGuestPid); return r;
    case GLOSS_kill: r.host_errno = EPERM; return r;  // only the program itself may be killed
    case GLOSS_fstat: return do_fstat(cpu, a[0], a[1]);
    case GLOSS_stat: return do_stat(cpu, a[0], a[1]);
    case GLOSS_time: r.value = int32_t(std::time(nullptr)); return r;
    case GLOSS_gettimeofday: {
      timeval tv{};
      ::gettimeofday(&tv, nullptr);
      uint8_t buf[8];
      put32(buf, uint32_t(tv.tv_sec));
      put32(buf + 4, uint32_t(tv.tv_usec));
      if (a[0] && !cpu.mem.write_block(a[0], buf, 8)) {
        r.host_errno = EFAULT;
        return r;
      }
      put32(buf, 0);  // timezone: UTC, no DST
      put32(buf + 4, 0);
      if (a[1] && !cpu.mem.write_block(a[1], buf, 8)) {
        r.host_errno = EFAULT;
        return r;
      }
      r.value = 0;
      return r;
    }
    case GLOSS_times: {
      // clock ticks at 100 Hz of simulated time, with a 500 MHz core clock.
      const uint32_t ticks = uint32_t(cpu.stats().cycles / 5000000);
      uint8_t buf[16] = {};
      put32(buf, ticks);
      if (a[0] && !cpu.mem.write_block(a[0], buf, 16)) {
        r.host_errno = EFAULT;
        return r;
      }
      r.value = int32_t(ticks);
      return r;
    }
    case GLOSS_argc: r.value = int32_t(argv_.size()); return r;
    case GLOSS_argnlen:
      if (a[0] < argv_.size()) {
        r.value = int32_t(argv_[a[0]].size());
      } else {
        r.host_errno = EINVAL;
      }
      return r;
    case GLOSS_argn:
      if (a[0] >= argv_.size()) {
        r.host_errno = EINVAL;
      } else if (!cpu.mem.write_block(a[1], argv_[a[0]].c_str(),
                                      uint32_t(argv_[a[0]].size() + 1))) {
        r.host_errno = EINVAL;
      } else {
        r.value = int32_t(a[1]);
      }
      return r;
    case GLOSS_argvlen: {
      uint32_t len = 1 + 1;  // argv strings, NUL, (empty) environment, NUL
      for (const std::string& s : argv_) len += uint32_t(s.size() + 1);
      r.value = int32_t(len);
      return r;
    }
    case GLOSS_argv: return do_argv(cpu, a[0], a[1]);
    default: r.host_errno = ENOSYS; return r;  // chdir, chmod, utime, link, ...
  }
}

HostSyscalls::Result HostSyscalls::do_open(Cpu& cpu, uint32_t path_addr, uint32_t flags) {
  Result r;
  std::string path;
  if (!guest_string(cpu, path_addr, &path)) {
    r.host_errno = EFAULT;
    return r;
  }
  unsigned slot = 3;
  while (slot < fds_.size() && fds_[slot] >= 0) ++slot;
  if (slot == fds_.size()) {
    r.host_errno = EMFILE;
    return r;
  }
  const int fd = open_beneath(path, host_open_flags(flags), 0644);
  if (fd < 0) {
    r.host_errno = errno;
    return r;
  }
  fds_[slot] = fd;
  r.value = int32_t(slot);
  return r;
}

HostSyscalls::Result HostSyscalls::do_read(Cpu& cpu, uint32_t fd, uint32_t buf, uint32_t len) {
  Result r;
  const int h = host_fd(fd);
  if (h < 0) {
    r.host_errno = EBADF;
    return r;
  }
  std::vector<uint8_t> tmp(std::min(len, kChunk));
  uint32_t done = 0;
  while (done < len) {
    const uint32_t want = std::min<uint32_t>(len - done, kChunk);
    const ssize_t got = ::read(h, tmp.data(), want);
    if (got < 0) {
      if (done) break;
      r.host_errno = errno;
      return r;
    }
    if (got == 0) break;
    if (!cpu.mem.write_block(buf + done, tmp.data(), uint32_t(got))) {
      r.host_errno = EFAULT;
      return r;
    }
    done += uint32_t(got);
    if (uint32_t(got) < want) break;  // short read: terminal, pipe or end of file
  }
  r.value = int32_t(done);
  return r;
}

HostSyscalls::Result HostSyscalls::do_write(Cpu& cpu, uint32_t fd, uint32_t buf, uint32_t len) {
  Result r;
  const int h = host_fd(fd);
  if (h < 0) {
    r.host_errno = EBADF;
    return r;
  }
  std::vector<uint8_t> tmp(std::min(len, kChunk));
  uint32_t done = 0;
  while (done < len) {
    const uint32_t n = std::min<uint32_t>(len - done, kChunk);
    if (!cpu.mem.read_block(buf + done, tmp.data(), n)) {
      r.host_errno = EFAULT;
      return r;
    }
    if (h == 1 || h == 2) {
      // Keep ordering with console output (OUTC, DBG), which goes to stdout.
      std::fflush(stdout);
    }
    const ssize_t put = ::write(h, tmp.data(), n);
    if (put < 0) {
      if (done) break;
      r.host_errno = errno;
      return r;
    }
    done += uint32_t(put);
    if (uint32_t(put) < n) break;
  }
  r.value = int32_t(done);
  return r;
}

// libgloss's struct stat as the GNU simulator lays it out for bfin:
// dev:2 ino:2 mode:4 nlink:2 uid:2 gid:2 rdev:2 size:4 atime:4 pad:4
// mtime:4 pad:4 ctime:4 pad:4 blksize:4 blocks:4 pad:8 (60 bytes).
bool HostSyscalls::store_stat(Cpu& cpu, uint32_t addr, const void* host_stat) {
  const struct stat& st = *static_cast<const struct stat*>(host_stat);
  uint8_t b[60] = {};
  put16(b + 0, uint32_t(st.st_dev));
  put16(b + 2, uint32_t(st.st_ino));
  put32(b + 4, st.st_mode);
  put16(b + 8, uint32_t(st.st_nlink));
  put16(b + 10, st.st_uid);
  put16(b + 12, st.st_gid);
  put16(b + 14, uint32_t(st.st_rdev));
  put32(b + 16, uint32_t(st.st_size));
  put32(b + 20, uint32_t(st.st_atime));
  put32(b + 28, uint32_t(st.st_mtime));
  put32(b + 36, uint32_t(st.st_ctime));
  put32(b + 44, uint32_t(st.st_blksize));
  put32(b + 48, uint32_t(st.st_blocks));
  return cpu.mem.write_block(addr, b, sizeof b);
}

HostSyscalls::Result HostSyscalls::do_stat(Cpu& cpu, uint32_t path_addr, uint32_t buf) {
  Result r;
  std::string path;
  if (!guest_string(cpu, path_addr, &path)) {
    r.host_errno = EFAULT;
    return r;
  }
  struct stat st;
  const int fd = open_beneath(path, O_PATH, 0);
  if (fd < 0) {
    r.host_errno = errno;
    return r;
  }
  const int rc = ::fstat(fd, &st);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (rc < 0) {
    r.host_errno = errno;
  } else if (!store_stat(cpu, buf, &st)) {
    r.host_errno = EINVAL;
  } else {
    r.value = 0;
  }
  return r;
}

HostSyscalls::Result HostSyscalls::do_fstat(Cpu& cpu, uint32_t fd, uint32_t buf) {
  Result r;
  const int h = host_fd(fd);
  struct stat st;
  if (h < 0) {
    r.host_errno = EBADF;
  } else if (::fstat(h, &st) < 0) {
    r.host_errno = errno;
  } else if (!store_stat(cpu, buf, &st)) {
    r.host_errno = EINVAL;
  } else {
    r.value = 0;
  }
  return r;
}

HostSyscalls::Result HostSyscalls::do_unlink(Cpu& cpu, uint32_t path_addr) {
  Result r;
  std::string path, leaf;
  if (!guest_string(cpu, path_addr, &path)) {
    r.host_errno = EFAULT;
    return r;
  }
  const int dir = open_parent(path, &leaf);
  if (dir < 0) {
    r.host_errno = errno;
    return r;
  }
  r.value = ::unlinkat(dir, leaf.c_str(), 0);
  if (r.value < 0) r.host_errno = errno;
  ::close(dir);
  return r;
}

HostSyscalls::Result HostSyscalls::do_argv(Cpu& cpu, uint32_t buf, uint32_t size) {
  // argv strings one after the other, an empty string, then the (empty)
  // environment and another empty string; result argc, second result envc.
  Result r;
  std::string flat;
  for (const std::string& s : argv_) flat.append(s).push_back('\0');
  flat.push_back('\0');
  flat.push_back('\0');
  if (flat.size() > size) {
    r.host_errno = EFAULT;
  } else if (!cpu.mem.write_block(buf, flat.data(), uint32_t(flat.size()))) {
    r.host_errno = EINVAL;
  } else {
    r.value = int32_t(argv_.size());
    r.value2 = 0;
  }
  return r;
}

}  // namespace orgsim::isa
