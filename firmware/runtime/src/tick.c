/* The periodic tick from the core timer (TCNTL/TPERIOD/TSCALE, IVTMR): the
 * timer counts CCLK cycles (TSCALE 0), reloads itself (TAUTORLD) and latches
 * IVG6 at every expiry. */
#include <orgsim/bf537.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/runtime.h>

#include "internal.h"

static volatile uint32_t tick_count RT_L1_BSS;
static uint32_t tick_hz RT_L1_BSS;
static rt_tick_fn tick_fn RT_L1_BSS;

static void program_period(void) {
  const uint32_t period = rt_cclk_hz() / tick_hz;
  mmr_write32(TCNTL, TCNTL_TMPWR);
  mmr_write32(TSCALE, 0);
  mmr_write32(TPERIOD, period);
  mmr_write32(TCOUNT, period);
  mmr_write32(TCNTL, TCNTL_TMPWR | TCNTL_TMREN | TCNTL_TAUTORLD);
  rt_csync();
}

void rt_tick_start(uint32_t hz, rt_tick_fn fn) {
  if (hz == 0) return;
  const uint32_t imask = rt_irq_save();
  tick_hz = hz;
  tick_fn = fn;
  program_period();
  rt_irq_restore(imask | 1u << 6);
}

void rt_tick_stop(void) {
  const uint32_t imask = rt_irq_save();
  mmr_write32(TCNTL, 0);
  tick_hz = 0;
  rt_irq_restore(imask & ~(1u << 6));
}

void rt_tick_clocks_changed(void) {
  if (tick_hz) program_period();
}

uint32_t rt_ticks(void) { return tick_count; }

void rt_tick_interrupt(void) {
  /* TINT is sticky: clear it by rewriting TCNTL without it. */
  mmr_write32(TCNTL, TCNTL_TMPWR | TCNTL_TMREN | TCNTL_TAUTORLD);
  const uint32_t n = tick_count + 1;
  tick_count = n;
  if (tick_fn) tick_fn(n);
}

void rt_tick_wait(uint32_t n) {
  const uint32_t start = tick_count;
  while (tick_count - start < n) __asm__ volatile("idle;");
}
