/* RTC driver: RTC_STAT and RTC_ALARM 32-bit, the rest 16-bit. Writes cross
 * into the 32.768 kHz domain: RTC_ISTAT.WRITE_PENDING is set until they
 * land, WRITE_COMPLETE (W1C) after. */
#include <orgsim/bf537.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/rtc.h>

void rtc_sync(void) {
  while (mmr_read16(RTC_ISTAT) & RTC_WRITE_PENDING) {
  }
}

void rtc_enable(void) {
  rtc_sync();
  mmr_write16(RTC_PREN, RTC_PREN_EN);
  rtc_sync();
}

uint32_t rtc_seconds_from_stat(uint32_t stat) {
  const uint32_t sec = stat & RTC_SECONDS_MASK;
  const uint32_t min = (stat >> RTC_MINUTES_SHIFT) & 0x3F;
  const uint32_t hour = (stat >> RTC_HOURS_SHIFT) & 0x1F;
  const uint32_t day = stat >> RTC_DAYS_SHIFT;
  return ((day * 24 + hour) * 60 + min) * 60 + sec;
}

uint32_t rtc_stat_from_seconds(uint32_t s) {
  const uint32_t sec = s % 60, min = s / 60 % 60, hour = s / 3600 % 24, day = s / 86400;
  return day << RTC_DAYS_SHIFT | hour << RTC_HOURS_SHIFT | min << RTC_MINUTES_SHIFT | sec;
}

uint32_t rtc_seconds(void) { return rtc_seconds_from_stat(mmr_read32(RTC_STAT)); }

void rtc_set_seconds(uint32_t seconds) {
  rtc_sync();
  mmr_write32(RTC_STAT, rtc_stat_from_seconds(seconds));
  rtc_sync();
}

void rtc_stopwatch_start(uint16_t seconds) {
  rtc_sync();
  mmr_write16(RTC_SWCNT, seconds);
  rtc_sync();
}

void rtc_irq_enable(uint16_t events) {
  rtc_sync();
  mmr_write16(RTC_ICTL, events);
  rtc_sync();
}

uint16_t rtc_events(void) { return mmr_read16(RTC_ISTAT); }

void rtc_clear_events(uint16_t events) {
  mmr_write16(RTC_ISTAT, events);
  rt_ssync();
}

void rtc_wait_seconds(unsigned n) {
  rtc_clear_events(RTC_SECOND_EVENT);
  while (n--) {
    while (!(mmr_read16(RTC_ISTAT) & RTC_SECOND_EVENT)) {
    }
    rtc_clear_events(RTC_SECOND_EVENT);
  }
}
