/* Runtime-internal interfaces between the start-up, the event handlers and
 * the services. */
#ifndef ORGSIM_RT_INTERNAL_H
#define ORGSIM_RT_INTERNAL_H

#include <stdint.h>

/* boot.c (L1) */
void rt_reset_init(void);
void rt_pll_program(uint16_t pll_ctl, uint16_t pll_div, uint16_t sdrrc);

/* irq.c, called from vectors.S */
void rt_event_dispatch(unsigned ivg);
void rt_exception_entry(uint32_t seqstat, uint32_t retx);
void rt_hwerror_entry(uint32_t seqstat, uint32_t reti);
void rt_nmi_entry(uint32_t retn);

/* tick.c: the core timer interrupt; the period after a CCLK change. */
void rt_tick_interrupt(void);
void rt_tick_clocks_changed(void);

/* console.c: stdio's output (polled or through the ring) and the way to
 * empty it by polling from any context (exit, the PLL's divisor change). */
void rt_console_write(const char *s, unsigned len);
void rt_console_flush_polled(void);

/* startup.c, from crt0.S at IVG15 */
void rt_main(void) __attribute__((noreturn));

/* R0 at reset (crt0 saves it): the loader's command line, if any. */
extern uint32_t __rt_boot_r0;

#endif /* ORGSIM_RT_INTERNAL_H */
