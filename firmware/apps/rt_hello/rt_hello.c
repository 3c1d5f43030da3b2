/* Smoke test of the firmware runtime (docs/firmware.md): boot state,
 * printf on the UART0 console, the heap (including an allocation that
 * cannot succeed), a trace marker, the core-timer tick, a user exception
 * handled by a registered handler, a software interrupt at IVG14, and the
 * exit code. tests/firmware checks the output. */
#include <orgsim/runtime.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static volatile unsigned excpt_seen, ivg14_seen;

static int on_exception(unsigned excause, uint32_t retx, uint32_t seqstat) {
  (void)retx;
  (void)seqstat;
  if (excause != 5) return 0;
  ++excpt_seen;
  return 1;
}

static void on_ivg14(unsigned ivg) {
  (void)ivg;
  ++ivg14_seen;
}

int main(int argc, char **argv) {
  /* The command line (`orgsim run ... -- ARGS`), one word per line. */
  printf("rt_hello: argc %d\n", argc);
  for (int k = 0; k < argc; ++k) printf("rt_hello: argv[%d] '%s'\n", k, argv[k]);
  printf("rt_hello: cclk %lu MHz sclk %lu MHz\n", (unsigned long)(rt_cclk_hz() / 1000000),
         (unsigned long)(rt_sclk_hz() / 1000000));
  uint32_t ipend = mmr_read32(IPEND);
  printf("rt_hello: ipend 0x%04lx caches %s\n", (unsigned long)(ipend & ~0x10u),
         rt_caches_enabled() ? "on" : "off");

  char *p = malloc(1 << 20);
  if (!p) return 1;
  memset(p, 0x5A, 1 << 20);
  uintptr_t start, end, brk;
  rt_heap_bounds(&start, &end, &brk);
  printf("rt_hello: malloc 1 MB %s, heap in SDRAM %s\n", p ? "ok" : "failed",
         (start < 0x02000000 && end == 0x02000000) ? "yes" : "no");
  void *huge = malloc(64u << 20);
  printf("rt_hello: malloc 64 MB %s\n", huge ? "succeeded (wrong)" : "returned NULL");
  free(p);

  orgsim_marker("rt_hello marker", 42);

  rt_tick_start(1000, 0);
  const uint32_t c0 = rt_cycles();
  rt_tick_wait(5);
  const uint32_t c1 = rt_cycles();
  rt_tick_stop();
  printf("rt_hello: 5 ticks of 1 ms took %lu us\n",
         (unsigned long)((c1 - c0) / (rt_cclk_hz() / 1000000)));

  rt_exception_attach(on_exception);
  __asm__ volatile("EXCPT 5;");
  printf("rt_hello: EXCPT 5 handled %u time(s)\n", excpt_seen);

  rt_ivg_attach(14, on_ivg14);
  __asm__ volatile("RAISE 14;");
  __asm__ volatile("csync;");
  printf("rt_hello: IVG14 handled %u time(s)\n", ivg14_seen);

  printf("rt_hello: done\n");
  return 3;
}
