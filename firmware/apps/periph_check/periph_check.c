/* The GPIO, watchdog and RTC drivers on the modelled board
 * (docs/firmware.md "Examples"):
 *   - port F pins 4-8 as outputs: set, clear, toggle, read back; pin 8
 *     with MASKA raises port F interrupt A from software (the data register
 *     drives the request), its handler clears the pin;
 *   - the watchdog with a 1 ms count and the general-purpose interrupt
 *     event, its roll-over handled by interrupt;
 *   - the RTC with its 1 Hz prescaler: two second events by interrupt
 *     (IDLE in between), RTC_STAT advancing by 2 in 2 s of CCLK.
 * tests/firmware checks the printed values. */
#include <orgsim/runtime.h>
#include <stdio.h>

static volatile int gpio_irqs, wdog_fired, rtc_seconds_seen;
static volatile uint32_t wdog_cycles;

static void on_port_f_a(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  ++gpio_irqs;
  gpio_clear(GPIO_PORT_F, 1u << 8);
}

static void on_watchdog(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  wdog_cycles = rt_cycles();
  wdog_stop();
  wdog_clear_expired();
  wdog_fired = 1;
}

static void on_rtc(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  if (rtc_events() & RTC_SECOND_EVENT) {
    rtc_clear_events(RTC_SECOND_EVENT);
    ++rtc_seconds_seen;
  }
}

/* IDLE until *flag reaches `value`; checked with interrupts off so the
 * last interrupt cannot slip in between (its SIC line wakes the core). */
static void wait_for(volatile int *flag, int value) {
  for (;;) {
    const uint32_t imask = rt_irq_save();
    if (*flag >= value) {
      rt_irq_restore(imask);
      return;
    }
    __asm__ volatile("idle;");
    rt_irq_restore(imask);
  }
}

int main(void) {
  gpio_set_output(GPIO_PORT_F, 0x01F0);
  gpio_clear(GPIO_PORT_F, 0x01F0);
  gpio_set(GPIO_PORT_F, 0x0030);
  gpio_toggle(GPIO_PORT_F, 0x0090);
  printf("gpio: port F data 0x%04x\n", gpio_read(GPIO_PORT_F) & 0x01F0);
  rt_irq_attach(IRQ_PORTFG_A, on_port_f_a, 0);
  mmr_write16(gpio_reg(GPIO_PORT_F, PORTIO_MASKA_SET), 1u << 8);
  gpio_set(GPIO_PORT_F, 1u << 8);
  rt_ssync();
  wait_for(&gpio_irqs, 1);
  printf("gpio: software interrupt %d time(s), pin 8 now %d\n", gpio_irqs,
         (gpio_read(GPIO_PORT_F) >> 8) & 1);
  rt_irq_detach(IRQ_PORTFG_A);

  rt_irq_attach(IRQ_WATCHDOG, on_watchdog, 0);
  const uint32_t w0 = rt_cycles();
  wdog_start(rt_sclk_hz() / 1000, WDOG_WDEV_GPI);
  wait_for(&wdog_fired, 1);
  rt_irq_detach(IRQ_WATCHDOG);
  printf("wdog: expired after %lu us\n",
         (unsigned long)((wdog_cycles - w0 + rt_cclk_hz() / 2000000) / (rt_cclk_hz() / 1000000)));

  /* The event enable is written while the prescaler is still off (every
   * RTC clock a tick, so the write lands within 31 us); the events before
   * the 1 Hz ticks start are discarded. */
  rtc_irq_enable(RTC_SECOND_EVENT);
  rt_irq_attach(IRQ_RTC, on_rtc, 0);
  rtc_enable();
  const uint32_t imask = rt_irq_save();
  rtc_clear_events(RTC_SECOND_EVENT);
  rtc_seconds_seen = 0;
  rt_irq_restore(imask);
  wait_for(&rtc_seconds_seen, 1);
  const uint32_t s0 = rtc_seconds(), c0 = rt_cycles();
  wait_for(&rtc_seconds_seen, 3);
  const uint32_t s1 = rtc_seconds(), c1 = rt_cycles();
  rt_irq_detach(IRQ_RTC);
  printf("rtc: %lu seconds in %lu ms\n", (unsigned long)(s1 - s0),
         (unsigned long)((c1 - c0) / (rt_cclk_hz() / 1000)));
  printf("periph: done\n");
  return 0;
}
