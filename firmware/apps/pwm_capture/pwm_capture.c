/* Example (c), docs/firmware.md: GP timer 0 in PWM_OUT drives its TMR0 pin;
 * GP timer 1 in WDTH_CAP (PULSE_HI, PERIOD_CNT) measures the period and
 * the high time of that waveform on its TMR1 input (the two pins wired
 * together on the board). The captures arrive by interrupt (TIMIL1 at
 * IRQ_TIMER0 + 1, a handler registered with rt_irq_attach); the main loop
 * sleeps in IDLE meanwhile. Three settings; tests/firmware compares the
 * measured periods and widths with the programmed ones. */
#include <orgsim/runtime.h>
#include <stdio.h>

#define CAPTURES 4

static volatile unsigned captures;
static volatile uint32_t last_period, last_width;

static void on_capture(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  last_period = gptimer_period(1);
  last_width = gptimer_width(1);
  ++captures;
  gptimer_clear_status(TIMER_STATUS_TIMIL(1));
}

static void measure(uint32_t period, uint32_t width) {
  gptimer_disable(0x03);
  gptimer_clear_status(TIMER_STATUS_TIMIL(0) | TIMER_STATUS_TIMIL(1) | TIMER_STATUS_TOVF(0) |
                       TIMER_STATUS_TOVF(1));
  captures = 0;
  gptimer_wdth_cap(1, TIMER_PULSE_HI | TIMER_PERIOD_CNT | TIMER_IRQ_ENA);
  gptimer_pwm(0, period, width, TIMER_PULSE_HI);
  gptimer_enable(0x03);
  /* The first capture may start mid-period; the later ones are whole. */
  while (captures < CAPTURES) __asm__ volatile("idle;");
  gptimer_disable(0x03);
  printf("pwm: set period %lu width %lu measured period %lu width %lu\n", (unsigned long)period,
         (unsigned long)width, (unsigned long)last_period, (unsigned long)last_width);
}

int main(void) {
  rt_irq_attach(IRQ_TIMER0 + 1, on_capture, 0);
  measure(1000, 250);     /* 100 kHz, 25 % at SCLK 100 MHz */
  measure(100000, 99999); /* 1 kHz, one SCLK cycle low */
  measure(33333, 1);      /* one SCLK cycle high */
  rt_irq_detach(IRQ_TIMER0 + 1);
  printf("pwm: done\n");
  return 0;
}
