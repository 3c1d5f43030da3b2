/* Example (e), docs/firmware.md: a PLL change from 500 to 250 MHz halves
 * the speed of CCLK-timed work. The same fixed loop (a zero-overhead
 * hardware loop of one-cycle instructions in L1 instruction SRAM) runs
 * three times; CYCLES counts its core cycles and GP timer 0, free-running
 * on SCLK, its duration:
 *   1. CCLK 500 MHz, SCLK 100 MHz (the runtime's boot clocks);
 *   2. CCLK 250 MHz, SCLK 100 MHz: CSEL 1, a divider change without relock;
 *   3. CCLK 250 MHz, SCLK 50 MHz: MSEL 10, CSEL 0, SSEL 5 through the
 *      relock sequence (IDLE until the PLL wake-up).
 * The cycles stay the same; the time doubles (the timer's ticks double in
 * 2 and stay in 3, where SCLK halved too). tests/firmware checks the
 * numbers against the clocks. */
#include <orgsim/runtime.h>
#include <stdio.h>

#define WORK_ITERATIONS 100000u

RT_L1_TEXT __attribute__((noinline)) static void work(uint32_t n) {
  __asm__ volatile(
      "LSETUP (1f, 1f) LC1 = %0;\n"
      "1: NOP;\n" ::"a"(n)
      : "LC1", "LT1", "LB1");
}

static void measure(const char *phase) {
  gptimer_free_run(0);
  gptimer_enable(1u << 0);
  const uint32_t t0 = gptimer_counter(0);
  const uint32_t c0 = rt_cycles();
  work(WORK_ITERATIONS);
  const uint32_t c1 = rt_cycles();
  const uint32_t t1 = gptimer_counter(0);
  gptimer_disable(1u << 0);
  orgsim_marker(phase, c1 - c0);
  printf("pll: %s cclk %lu sclk %lu cycles %lu ticks %lu\n", phase, (unsigned long)rt_cclk_hz(),
         (unsigned long)rt_sclk_hz(), (unsigned long)(c1 - c0), (unsigned long)(t1 - t0));
}

int main(void) {
  measure("boot");
  if (rt_pll_set(RT_BOOT_MSEL, 1, RT_BOOT_SSEL)) return 1;
  measure("csel1");
  if (rt_pll_set(10, 0, 5)) return 1;
  printf("pll: relocked %s\n", (mmr_read16(PLL_STAT) & PLL_STAT_PLL_LOCKED) ? "yes" : "no");
  measure("msel10");
  printf("pll: done\n");
  return 0;
}
