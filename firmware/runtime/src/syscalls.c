/* newlib's system calls (the libgloss layer) on the bare board: stdout and
 * stderr go to the UART0 console, stdin reads from it, the heap is SDRAM
 * between __heap_start and __heap_end (runtime.ld), exit ends the run. */
#include <errno.h>
#include <orgsim/rt/uart.h>
#include <orgsim/runtime.h>
#include <stddef.h>
#include <stdint.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/times.h>

#include "internal.h"

#undef errno
extern int errno;

extern char _heap_start[], _heap_end[]; /* __heap_start, __heap_end */
static char *heap_brk;

void *_sbrk(ptrdiff_t incr) {
  if (!heap_brk) heap_brk = _heap_start;
  char *prev = heap_brk;
  if (incr > 0 ? (uintptr_t)(_heap_end - heap_brk) < (uintptr_t)incr
               : (uintptr_t)(heap_brk - _heap_start) < (uintptr_t)-incr) {
    errno = ENOMEM;
    return (void *)-1;
  }
  heap_brk += incr;
  return prev;
}

void rt_heap_bounds(uintptr_t *start, uintptr_t *end, uintptr_t *brk) {
  if (start) *start = (uintptr_t)_heap_start;
  if (end) *end = (uintptr_t)_heap_end;
  if (brk) *brk = (uintptr_t)(heap_brk ? heap_brk : _heap_start);
}

int _write(int fd, const void *buf, size_t len) {
  if (fd != 1 && fd != 2) {
    errno = EBADF;
    return -1;
  }
  rt_console_write((const char *)buf, (unsigned)len);
  return (int)len;
}

int _read(int fd, void *buf, size_t len) {
  if (fd != 0) {
    errno = EBADF;
    return -1;
  }
  char *out = (char *)buf;
  size_t n = 0;
  while (n < len) {
    const int c = uart_getc(0);
    if (c < 0) {
      if (n) break;
      continue; /* block for the first byte */
    }
    out[n++] = (char)c;
    if (c == '\n') break;
  }
  return (int)n;
}

void _exit(int code) { rt_halt(code); }

int _close(int fd) {
  (void)fd;
  return 0;
}

int _fstat(int fd, struct stat *st) {
  (void)fd;
  st->st_mode = S_IFCHR;
  return 0;
}

int _isatty(int fd) { return fd >= 0 && fd <= 2; }

int _lseek(int fd, int offset, int whence) {
  (void)fd;
  (void)offset;
  (void)whence;
  errno = ESPIPE;
  return -1;
}

int _open(const char *path, int flags, int mode) {
  (void)path;
  (void)flags;
  (void)mode;
  errno = ENOSYS;
  return -1;
}

int _unlink(const char *path) {
  (void)path;
  errno = ENOSYS;
  return -1;
}

int _link(const char *from, const char *to) {
  (void)from;
  (void)to;
  errno = ENOSYS;
  return -1;
}

int _getpid(void) { return 1; }

/* abort() and raise() end the run as a signal would (128 + signal). */
int _kill(int pid, int sig) {
  if (pid == 1) rt_halt(128 + sig);
  errno = EINVAL;
  return -1;
}

/* Time since reset from CYCLES at the current CCLK. */
int _gettimeofday(struct timeval *tv, void *tz) {
  (void)tz;
  const uint64_t cycles = rt_cycles64();
  const uint32_t hz = rt_cclk_hz();
  tv->tv_sec = (time_t)(cycles / hz);
  tv->tv_usec = (suseconds_t)((cycles % hz) * 1000000u / hz);
  return 0;
}

clock_t _times(struct tms *t) {
  const clock_t ticks = (clock_t)rt_ticks();
  t->tms_utime = ticks;
  t->tms_stime = 0;
  t->tms_cutime = 0;
  t->tms_cstime = 0;
  return ticks;
}
