/* Watchdog driver: WDOG_CTL 16-bit, WDOG_CNT and WDOG_STAT 32-bit. */
#include <orgsim/bf537.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/wdog.h>

void wdog_start(uint32_t sclk_cycles, uint16_t event) {
  mmr_write16(WDOG_CTL, WDOG_DISABLE | WDOG_WDRO);
  mmr_write32(WDOG_CNT, sclk_cycles);
  /* Any WDEN value other than 0xAD enables it (Hardware Reference). */
  mmr_write16(WDOG_CTL, (uint16_t)(event & WDOG_WDEV_NONE));
  rt_ssync();
}

void wdog_kick(void) {
  mmr_write32(WDOG_STAT, 0);
  rt_ssync();
}

void wdog_stop(void) {
  mmr_write16(WDOG_CTL, WDOG_DISABLE);
  rt_ssync();
}

uint32_t wdog_remaining(void) { return mmr_read32(WDOG_STAT); }
int wdog_expired(void) { return (mmr_read16(WDOG_CTL) & WDOG_WDRO) != 0; }

void wdog_clear_expired(void) {
  mmr_write16(WDOG_CTL, mmr_read16(WDOG_CTL) | WDOG_WDRO);
  rt_ssync();
}
