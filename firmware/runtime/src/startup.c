/* IVG15 start of the C world: console, the command line as argc/argv, then
 * exit(main()); the end of a run. */
#include <orgsim/bf537.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>
#include <orgsim/runtime.h>
#include <stdlib.h>

#include "internal.h"

extern int main(int argc, char **argv);

/* R0 at reset, saved by crt0 before anything else (in .l1.data: loaded,
 * never cleared). */
uint32_t __rt_boot_r0 RT_L1_DATA = 0;

/* The command line, copied out of scratch SRAM (which .scratch data of the
 * app may use) and split in place. */
static char cmdline_copy[RT_CMDLINE_MAX];
static char *cmdline_argv[RT_ARGV_MAX + 2];

int rt_parse_cmdline(const char *line, size_t max, char *copy, size_t copy_size, char **argv,
                     int argv_max) {
  int argc = 0;
  argv[argc++] = "firmware";
  size_t n = 0;
  if (line) {
    while (n < max && line[n]) ++n;
    if (n == max) n = 0; /* no terminator within reach: not a command line */
  }
  if (n >= copy_size) n = copy_size - 1;
  for (size_t k = 0; k < n; ++k) copy[k] = line[k];
  copy[n] = 0;
  char *p = copy;
  while (*p && argc < argv_max + 1) {
    while (*p == ' ' || *p == '\t' || *p == '\n') *p++ = 0;
    if (!*p) break;
    argv[argc++] = p;
    while (*p && *p != ' ' && *p != '\t' && *p != '\n') ++p;
  }
  argv[argc] = 0;
  return argc;
}

void rt_main(void) {
  uart_init(0, RT_CONSOLE_BAUD);
  /* Only a pointer into scratch SRAM is a command line (on hardware R0 is
   * whatever the boot ROM left there). */
  const uint32_t r0 = __rt_boot_r0;
  const char *line = 0;
  size_t max = 0;
  if (r0 >= BF537_L1_SCRATCH && r0 < BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE) {
    line = (const char *)r0;
    max = BF537_L1_SCRATCH + BF537_L1_SCRATCH_SIZE - r0;
  }
  const int argc =
      rt_parse_cmdline(line, max, cmdline_copy, sizeof cmdline_copy, cmdline_argv, RT_ARGV_MAX);
  exit(main(argc, cmdline_argv));
}

void rt_halt(int code) {
  rt_console_flush_polled();
  /* The simulator ends the run here; hardware stays in the loop below. */
  mmr_write32(ORGSIM_CTL_EXIT, (uint32_t)code);
  rt_ssync();
  rt_irq_save();
  for (;;) __asm__ volatile("idle;");
}

void rt_delay_us(uint32_t us) {
  const uint32_t per_us = rt_cclk_hz() / 1000000u;
  const uint64_t end = rt_cycles64() + (uint64_t)per_us * us;
  while (rt_cycles64() < end) {
  }
}
