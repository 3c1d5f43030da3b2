/* Real-time clock (ADSP-BF537 Hardware Reference, "Real-Time Clock"): runs
 * from the 32.768 kHz crystal, 1 Hz after the prescaler (RTC_PREN). Writes
 * to the RTC take effect after a sync (RTC_ISTAT write pending/complete). */
#ifndef ORGSIM_RT_RTC_H
#define ORGSIM_RT_RTC_H

#include <stdint.h>

/* Enables the prescaler (1 Hz counting) and waits until the write synced. */
void rtc_enable(void);
/* Time as RTC_STAT counts it, in seconds (days, hours, minutes, seconds). */
uint32_t rtc_seconds(void);
void rtc_set_seconds(uint32_t seconds);
uint32_t rtc_stat_from_seconds(uint32_t seconds);
uint32_t rtc_seconds_from_stat(uint32_t stat);
/* Stopwatch: counts down one per second, event at 0. */
void rtc_stopwatch_start(uint16_t seconds);
/* Enables RTC_ICTL event bits (RTC_*_EVENT). */
void rtc_irq_enable(uint16_t events);
uint16_t rtc_events(void);
void rtc_clear_events(uint16_t events);
/* Waits until every pending RTC write has completed. */
void rtc_sync(void);
/* Blocks until `n` RTC seconds have passed (second events). */
void rtc_wait_seconds(unsigned n);

#endif /* ORGSIM_RT_RTC_H */
