/* IVG15 start of the C world: console, then exit(main()); the end of a run. */
#include <orgsim/bf537.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>
#include <orgsim/runtime.h>
#include <stdlib.h>

#include "internal.h"

extern int main(int argc, char **argv);

void rt_main(void) {
  uart_init(0, RT_CONSOLE_BAUD);
  exit(main(0, 0));
}

void rt_halt(int code) {
  if (uart_enabled(0)) uart_drain(0);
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
