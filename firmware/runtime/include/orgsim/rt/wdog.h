/* Watchdog timer (ADSP-BF537 Hardware Reference, "Watchdog Timer"): counts
 * SCLK cycles down from WDOG_CNT; at zero the event WDEV selects. */
#ifndef ORGSIM_RT_WDOG_H
#define ORGSIM_RT_WDOG_H

#include <stdint.h>

/* Starts it with `sclk_cycles` and the roll-over event (WDOG_WDEV_*). */
void wdog_start(uint32_t sclk_cycles, uint16_t event);
/* Reloads the count (a write to WDOG_STAT). */
void wdog_kick(void);
void wdog_stop(void);
uint32_t wdog_remaining(void);
/* Whether it has rolled over (WDRO) / clears the latch. */
int wdog_expired(void);
void wdog_clear_expired(void);

#endif /* ORGSIM_RT_WDOG_H */
