/* General-purpose timers 0-7 (ADSP-BF537 Hardware Reference, "General-
 * Purpose Timers"): PWM_OUT, WDTH_CAP, EXT_CLK; counters run on SCLK. */
#ifndef ORGSIM_RT_GPTIMER_H
#define ORGSIM_RT_GPTIMER_H

#include <stdint.h>

#define GPTIMER_COUNT 8

uint32_t gptimer_reg(unsigned t, uint32_t offset); /* TIMERn_CONFIG + offset */

/* PWM_OUT: period and width in SCLK cycles; `flags` adds TIMER_PULSE_HI,
 * TIMER_IRQ_ENA, TIMER_OUT_DIS, ... (PERIOD_CNT is always set). Does not
 * enable the timer. */
void gptimer_pwm(unsigned t, uint32_t period, uint32_t width, uint16_t flags);
/* WDTH_CAP: measures the pulses on the timer's input; with PERIOD_CNT the
 * period and width registers latch at each period (TIMILn). */
void gptimer_wdth_cap(unsigned t, uint16_t flags);
/* EXT_CLK: the counter counts edges on the timer's input. */
void gptimer_ext_clk(unsigned t, uint32_t period, uint16_t flags);
/* A free-running SCLK counter: PWM_OUT, output off, maximal period. */
void gptimer_free_run(unsigned t);

void gptimer_enable(uint16_t mask); /* bit n = timer n, together */
void gptimer_disable(uint16_t mask);
int gptimer_running(unsigned t);
uint32_t gptimer_counter(unsigned t);
uint32_t gptimer_period(unsigned t);
uint32_t gptimer_width(unsigned t);
uint32_t gptimer_status(void);
void gptimer_clear_status(uint32_t bits); /* W1C TIMILn / TOVF_ERRn */
/* Interrupt latched (TIMILn), overflow/error (TOVF_ERRn). */
int gptimer_interrupted(unsigned t);
int gptimer_error(unsigned t);

#endif /* ORGSIM_RT_GPTIMER_H */
