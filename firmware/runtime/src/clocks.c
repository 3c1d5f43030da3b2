/* Clocks from the PLL registers and run-time PLL changes. */
#include <orgsim/bf537.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>

#include "internal.h"

static uint32_t vco_hz(void) {
  const uint16_t ctl = mmr_read16(PLL_CTL);
  uint32_t msel = (ctl & PLL_CTL_MSEL_MASK) >> PLL_CTL_MSEL_SHIFT;
  if (msel == 0) msel = 64;
  const uint32_t clkin = (ctl & PLL_CTL_DF) ? RT_CLKIN_HZ / 2 : RT_CLKIN_HZ;
  return (ctl & PLL_CTL_BYPASS) ? clkin : clkin * msel;
}

uint32_t rt_cclk_hz(void) {
  const uint16_t div = mmr_read16(PLL_DIV);
  return vco_hz() >> ((div & PLL_DIV_CSEL_MASK) >> PLL_DIV_CSEL_SHIFT);
}

uint32_t rt_sclk_hz(void) {
  uint32_t ssel = mmr_read16(PLL_DIV) & PLL_DIV_SSEL_MASK;
  if (ssel == 0) ssel = 1;
  const uint32_t sclk = vco_hz() / ssel;
  const uint32_t cclk = rt_cclk_hz();
  return sclk > cclk ? cclk : sclk;
}

int rt_pll_set(unsigned msel, unsigned csel, unsigned ssel) {
  if (msel < 1 || msel > 64 || csel > 3 || ssel < 1 || ssel > 15) return -1;
  const uint16_t ctl =
      (uint16_t)((mmr_read16(PLL_CTL) & ~PLL_CTL_MSEL_MASK) | ((msel & 63u) << PLL_CTL_MSEL_SHIFT));
  const uint16_t div = (uint16_t)(csel << PLL_DIV_CSEL_SHIFT | ssel);
  uint32_t clkin = (ctl & PLL_CTL_DF) ? RT_CLKIN_HZ / 2 : RT_CLKIN_HZ;
  const uint32_t new_sclk = clkin * msel / ssel;
  /* The console must not lose a byte half-sent at the old baud rate. */
  const int console = uart_enabled(0);
  const uint32_t baud = console ? uart_baud(0) : 0;
  if (console) rt_console_flush_polled();
  rt_pll_program(ctl, div, (uint16_t)rt_sdram_rdiv(new_sclk));
  if (console) uart_set_baud(0, baud);
  rt_tick_clocks_changed();
  return 0;
}
