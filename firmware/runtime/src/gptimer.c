/* GP timer driver: TIMERn_CONFIG 16-bit, COUNTER/PERIOD/WIDTH 32-bit,
 * TIMER_ENABLE/DISABLE 16-bit (write 1 to enable / disable), TIMER_STATUS
 * 32-bit (TIMILn and TOVF_ERRn write-1-to-clear). */
#include <orgsim/bf537.h>
#include <orgsim/rt/gptimer.h>
#include <orgsim/rt/mmio.h>

uint32_t gptimer_reg(unsigned t, uint32_t offset) {
  return TIMER0_CONFIG + (t & 7) * TIMER_STRIDE + offset;
}

void gptimer_pwm(unsigned t, uint32_t period, uint32_t width, uint16_t flags) {
  mmr_write16(gptimer_reg(t, TIMER_CONFIG), TMODE_PWM_OUT | TIMER_PERIOD_CNT | flags);
  mmr_write32(gptimer_reg(t, TIMER_PERIOD), period);
  mmr_write32(gptimer_reg(t, TIMER_WIDTH), width);
}

void gptimer_wdth_cap(unsigned t, uint16_t flags) {
  mmr_write16(gptimer_reg(t, TIMER_CONFIG), TMODE_WDTH_CAP | flags);
}

void gptimer_ext_clk(unsigned t, uint32_t period, uint16_t flags) {
  mmr_write16(gptimer_reg(t, TIMER_CONFIG), TMODE_EXT_CLK | flags);
  mmr_write32(gptimer_reg(t, TIMER_PERIOD), period);
}

void gptimer_free_run(unsigned t) { gptimer_pwm(t, 0xFFFFFFFFu, 0xFFFFFFFEu, TIMER_OUT_DIS); }

void gptimer_enable(uint16_t mask) {
  mmr_write16(TIMER_ENABLE, mask);
  rt_ssync();
}

void gptimer_disable(uint16_t mask) {
  mmr_write16(TIMER_DISABLE, mask);
  rt_ssync();
}

int gptimer_running(unsigned t) { return (mmr_read32(TIMER_STATUS) & TIMER_STATUS_TRUN(t)) != 0; }
uint32_t gptimer_counter(unsigned t) { return mmr_read32(gptimer_reg(t, TIMER_COUNTER)); }
uint32_t gptimer_period(unsigned t) { return mmr_read32(gptimer_reg(t, TIMER_PERIOD)); }
uint32_t gptimer_width(unsigned t) { return mmr_read32(gptimer_reg(t, TIMER_WIDTH)); }
uint32_t gptimer_status(void) { return mmr_read32(TIMER_STATUS); }

void gptimer_clear_status(uint32_t bits) {
  mmr_write32(TIMER_STATUS, bits);
  rt_ssync();
}

int gptimer_interrupted(unsigned t) {
  return (mmr_read32(TIMER_STATUS) & TIMER_STATUS_TIMIL(t)) != 0;
}

int gptimer_error(unsigned t) { return (mmr_read32(TIMER_STATUS) & TIMER_STATUS_TOVF(t)) != 0; }
