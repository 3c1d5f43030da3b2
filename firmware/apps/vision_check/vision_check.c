/* vision_check: the vision kernels on the simulated BF537 (newlib -msim).
 *
 *   vision_check.elf [-i INDIR] [-o OUTDIR] GROUP[,GROUP...]|all WxH...
 *
 * Reads the inputs of each size from INDIR (default "in") and writes one
 * output file per kernel to OUTDIR (default "out"); run it with
 * `orgsim-run --sandbox DIR` so those are directories under DIR. Its host
 * twin is tests/vision_bfin/vision_check_host.cc (same suite, vc_suite.c).
 * For each kernel it prints the CYCLES delta of the calls (the simulator's
 * cycle counter: one count per bundle plus the simulator's fixed extra cycles
 * of a few control-flow instructions; not a hardware timing model). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vc_suite.h"

/* newlib's simulator start-up (-msim) leaves the cycle counter off. */
static void enable_cycles(void) {
  __asm__ volatile("R0 = SYSCFG; BITSET(R0, 1); SYSCFG = R0; CSYNC;" ::: "R0");
}

static uint64_t read_cycles(void) {
  uint32_t lo, hi;
  /* reading CYCLES latches CYCLES2 */
  __asm__ volatile("%0 = CYCLES; %1 = CYCLES2;" : "=d"(lo), "=d"(hi));
  return ((uint64_t)hi << 32) | lo;
}

int main(int argc, char **argv) {
  const char *indir = "in", *outdir = "out";
  int i = 1;
  for (; i + 1 < argc && argv[i][0] == '-'; i += 2) {
    if (strcmp(argv[i], "-i") == 0) indir = argv[i + 1];
    else if (strcmp(argv[i], "-o") == 0) outdir = argv[i + 1];
    else break;
  }
  if (argc - i < 2) {
    fprintf(stderr, "usage: vision_check.elf [-i INDIR] [-o OUTDIR] GROUP[,GROUP...]|all WxH...\ngroups:");
    for (const char *const *g = vc_groups; *g; ++g) fprintf(stderr, " %s", *g);
    fprintf(stderr, "\n");
    return 1;
  }
  const char *group = argv[i++];
  int rc = 0;
  enable_cycles();
  for (; i < argc && rc == 0; ++i) {
    int w = 0, h = 0;
    if (sscanf(argv[i], "%dx%d", &w, &h) != 2) {
      fprintf(stderr, "vision_check: bad size '%s'\n", argv[i]);
      return 1;
    }
    rc = vc_run(group, indir, outdir, w, h, read_cycles, stdout);
  }
  fflush(stdout);
  return rc;
}
