/* Event dispatch (the C side of vectors.S) and the default handlers. */
#include <orgsim/bf537.h>
#include <orgsim/rt/irq.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>
#include <orgsim/runtime.h>

#include "internal.h"

struct irq_slot {
  rt_irq_fn fn;
  void *arg;
};

/* In L1 data: read at every interrupt. */
static struct irq_slot irq_slots[32] RT_L1_BSS;
static rt_ivg_fn ivg_handlers[16] RT_L1_BSS;
static rt_exception_fn exception_handler RT_L1_BSS;

unsigned rt_irq_ivg(unsigned id) {
  id &= 31;
  const uint32_t iar = mmr_read32(SIC_IAR0 + 4 * (id / 8));
  const unsigned n = (iar >> (4 * (id % 8))) & 0xF;
  return 7 + (n > 8 ? 8 : n);
}

void rt_irq_set_ivg(unsigned id, unsigned ivg) {
  if (ivg < 7 || ivg > 15) return;
  id &= 31;
  const uint32_t reg = SIC_IAR0 + 4 * (id / 8);
  const unsigned shift = 4 * (id % 8);
  const uint32_t imask = rt_irq_save();
  mmr_write32(reg, (mmr_read32(reg) & ~(0xFu << shift)) | (uint32_t)(ivg - 7) << shift);
  rt_ssync();
  rt_irq_restore(imask | 1u << ivg);
}

void rt_irq_attach(unsigned id, rt_irq_fn fn, void *arg) {
  id &= 31;
  const uint32_t imask = rt_irq_save();
  irq_slots[id].fn = fn;
  irq_slots[id].arg = arg;
  mmr_write32(SIC_IMASK, mmr_read32(SIC_IMASK) | 1u << id);
  rt_ssync();
  rt_irq_restore(imask | 1u << rt_irq_ivg(id));
}

void rt_irq_detach(unsigned id) {
  id &= 31;
  const uint32_t imask = rt_irq_save();
  mmr_write32(SIC_IMASK, mmr_read32(SIC_IMASK) & ~(1u << id));
  rt_ssync();
  irq_slots[id].fn = 0;
  rt_irq_restore(imask);
}

void rt_ivg_attach(unsigned ivg, rt_ivg_fn fn) {
  if (ivg < 7 || ivg > 14) return;
  const uint32_t imask = rt_irq_save();
  ivg_handlers[ivg] = fn;
  rt_irq_restore(fn ? imask | 1u << ivg : imask & ~(1u << ivg));
}

void rt_exception_attach(rt_exception_fn fn) { exception_handler = fn; }

static void report_and_halt(const char *what, const char *r1, uint32_t v1, const char *r2,
                            uint32_t v2, int code) __attribute__((noreturn));
static void report_and_halt(const char *what, const char *r1, uint32_t v1, const char *r2,
                            uint32_t v2, int code) {
  rt_console_puts("\n*** ");
  rt_console_puts(what);
  rt_console_puts(r1);
  rt_console_hex(v1);
  rt_console_puts(r2);
  rt_console_hex(v2);
  rt_console_puts("\n");
  rt_halt(code);
}

void rt_event_dispatch(unsigned ivg) {
  if (ivg == 6) {
    rt_tick_interrupt();
    return;
  }
  /* Every unmasked, asserted peripheral routed to this level, lowest ID
   * first (the SIC's priority within a level). */
  uint32_t pending = mmr_read32(SIC_ISR) & mmr_read32(SIC_IMASK);
  int served = 0;
  while (pending) {
    const unsigned id = (unsigned)__builtin_ctz(pending);
    pending &= pending - 1;
    if (rt_irq_ivg(id) != ivg) continue;
    if (!irq_slots[id].fn) {
      report_and_halt("unhandled interrupt: peripheral ID ", "", id, " at IVG", ivg,
                      RT_EXIT_UNHANDLED_IRQ);
    }
    irq_slots[id].fn(id, irq_slots[id].arg);
    served = 1;
  }
  if (!served && ivg_handlers[ivg]) ivg_handlers[ivg](ivg);
}

void rt_exception_entry(uint32_t seqstat, uint32_t retx) {
  const unsigned excause = seqstat & SEQSTAT_EXCAUSE_MASK;
  if (exception_handler && exception_handler(excause, retx, seqstat)) return;
  rt_console_puts("\n*** unexpected exception: EXCAUSE ");
  rt_console_hex(excause);
  rt_console_puts(" RETX ");
  rt_console_hex(retx);
  rt_console_puts(" SEQSTAT ");
  rt_console_hex(seqstat);
  if (excause == 0x26 || excause == 0x23 || excause == 0x27) {
    rt_console_puts(" DCPLB_FAULT_ADDR ");
    rt_console_hex(mmr_read32(DCPLB_FAULT_ADDR));
  } else if (excause == 0x2C || excause == 0x2B || excause == 0x2D) {
    rt_console_puts(" ICPLB_FAULT_ADDR ");
    rt_console_hex(mmr_read32(ICPLB_FAULT_ADDR));
  }
  rt_console_puts("\n");
  rt_halt(RT_EXIT_EXCEPTION);
}

void rt_hwerror_entry(uint32_t seqstat, uint32_t reti) {
  report_and_halt("hardware error: HWERRCAUSE ", "",
                  (seqstat & SEQSTAT_HWERRCAUSE_MASK) >> SEQSTAT_HWERRCAUSE_SHIFT, " RETI ", reti,
                  RT_EXIT_HWERROR);
}

void rt_nmi_entry(uint32_t retn) { report_and_halt("NMI", "", 0, " RETN ", retn, RT_EXIT_NMI); }
