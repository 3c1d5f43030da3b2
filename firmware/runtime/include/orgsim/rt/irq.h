/* Events and interrupts: the core event controller (EVT0-15, IMASK) and the
 * system interrupt controller (SIC_IMASK, SIC_IAR0-3). Peripheral interrupt
 * IDs are the IRQ_* numbers of orgsim/bf537.h. */
#ifndef ORGSIM_RT_IRQ_H
#define ORGSIM_RT_IRQ_H

#include <stdint.h>

/* A handler for a peripheral interrupt ID; it must clear the cause in the
 * peripheral (the SIC inputs are level-sensitive). */
typedef void (*rt_irq_fn)(unsigned id, void *arg);

/* Registers fn for peripheral interrupt `id` (0-31), unmasks it in
 * SIC_IMASK and unmasks its core level (IVG7-15 from SIC_IARx) in IMASK. */
void rt_irq_attach(unsigned id, rt_irq_fn fn, void *arg);
/* Masks `id` in SIC_IMASK and forgets the handler. */
void rt_irq_detach(unsigned id);
/* Core level (7-15) a peripheral ID is routed to / reroutes it. */
unsigned rt_irq_ivg(unsigned id);
void rt_irq_set_ivg(unsigned id, unsigned ivg);

/* A handler for a core event level with no peripheral behind it (IVG14,
 * or IVG7-13 used with RAISE). */
typedef void (*rt_ivg_fn)(unsigned ivg);
void rt_ivg_attach(unsigned ivg, rt_ivg_fn fn);

/* An exception handler: returns nonzero when it handled the exception
 * (execution resumes at RETX, the instruction after EXCPT n for the user
 * exceptions 0-15). Returning 0 gets the default: EXCAUSE, RETX and
 * SEQSTAT on the console and the end of the run. */
typedef int (*rt_exception_fn)(unsigned excause, uint32_t retx, uint32_t seqstat);
void rt_exception_attach(rt_exception_fn fn);

/* Exit codes of the default handlers (the run ends with them). */
#define RT_EXIT_EXCEPTION 0x70
#define RT_EXIT_HWERROR 0x71
#define RT_EXIT_NMI 0x72
#define RT_EXIT_UNHANDLED_IRQ 0x73

#endif /* ORGSIM_RT_IRQ_H */
