/* Console output behind stdio: polled (the default) or, after
 * rt_console_async(1), through a ring that UART0's transmit interrupt
 * drains one character at a time, so a printf costs the copy and not the
 * 87 us per character of 115200 baud in a busy-wait (the processor usage
 * then shows the program's work, not the serial line's). */
#include <orgsim/bf537.h>
#include <orgsim/rt/irq.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>
#include <orgsim/runtime.h>

#include "internal.h"

#define RING 4096u

static char ring[RING];
static volatile unsigned ring_head, ring_tail; /* write at head, send from tail */
static volatile int async_on;

static void tx_irq_set(int on) {
  mmr_write16(UART0_BASE + UART_IER, on ? UART_IER_ETBEI : 0);
  rt_ssync();
}

static void on_tx_empty(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  if (ring_tail == ring_head) {
    tx_irq_set(0); /* nothing left: THR empty stays quiet */
    return;
  }
  mmr_write16(UART0_BASE + UART_THR, (uint8_t)ring[ring_tail]);
  ring_tail = (ring_tail + 1) % RING;
}

void rt_console_async(int on) {
  if (on && !async_on) {
    if (!uart_enabled(0)) uart_init(0, RT_CONSOLE_BAUD);
    async_on = 1;
    rt_irq_attach(IRQ_UART0_TX, on_tx_empty, 0);
  } else if (!on && async_on) {
    rt_console_flush_polled();
    rt_irq_detach(IRQ_UART0_TX);
    async_on = 0;
  }
}

void rt_console_write(const char *s, unsigned len) {
  if (!async_on) {
    uart_write(0, s, len);
    return;
  }
  for (unsigned k = 0; k < len; ++k) {
    for (;;) {
      const uint32_t imask = rt_irq_save();
      const unsigned next = (ring_head + 1) % RING;
      if (next != ring_tail) {
        ring[ring_head] = s[k];
        ring_head = next;
        tx_irq_set(1);
        rt_irq_restore(imask);
        break;
      }
      /* Full: sleep until the transmitter takes a character. */
      __asm__ volatile("idle;");
      rt_irq_restore(imask);
    }
  }
}

void rt_console_flush_polled(void) {
  if (async_on) {
    const uint32_t imask = rt_irq_save();
    tx_irq_set(0);
    while (ring_tail != ring_head) {
      uart_putc(0, ring[ring_tail]);
      ring_tail = (ring_tail + 1) % RING;
    }
    rt_irq_restore(imask);
  }
  if (uart_enabled(0)) uart_drain(0);
}
