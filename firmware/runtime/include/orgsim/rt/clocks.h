/* PLL and clocks: CCLK = VCO >> CSEL, SCLK = VCO / SSEL, VCO = (CLKIN >> DF)
 * * MSEL (ADSP-BF537 Hardware Reference, "Dynamic Power Management"). */
#ifndef ORGSIM_RT_CLOCKS_H
#define ORGSIM_RT_CLOCKS_H

#include <stdint.h>

/* The board's CLKIN (CM-BF537E: 25 MHz). */
#define RT_CLKIN_HZ 25000000u
/* What the runtime's start-up programs: MSEL 20, CSEL 0, SSEL 5 =
 * CCLK 500 MHz, SCLK 100 MHz (the SRV-1's 500 MHz core). */
#define RT_BOOT_MSEL 20u
#define RT_BOOT_CSEL 0u
#define RT_BOOT_SSEL 5u

/* Clocks from the current PLL_CTL / PLL_DIV. */
uint32_t rt_cclk_hz(void);
uint32_t rt_sclk_hz(void);

/* Reprograms the PLL: MSEL (1-64), CSEL (0-3), SSEL (1-15). A PLL_CTL
 * change goes through the Hardware Reference's relock sequence (SIC_IWR =
 * PLL wake-up only, interrupts off, IDLE until the PLL has locked, SDRAM
 * in self-refresh meanwhile); a divider-only change takes effect at once.
 * Then the SDRAM refresh rate, the console baud divisor and the tick period
 * follow the new clocks. Returns 0, or -1 for parameters out of range. */
int rt_pll_set(unsigned msel, unsigned csel, unsigned ssel);

/* SDRAM refresh divisor (EBIU_SDRRC) for `sclk_hz`: 64 ms / 8192 rows of
 * the CM-BF537E's SDRAM, less tRAS + tRP of the runtime's EBIU_SDGCTL. */
uint32_t rt_sdram_rdiv(uint32_t sclk_hz);

#endif /* ORGSIM_RT_CLOCKS_H */
