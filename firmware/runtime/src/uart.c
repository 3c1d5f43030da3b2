/* UART0/1 driver, polled (ADSP-BF537 Hardware Reference, "UART Port
 * Controllers"): divisor = SCLK / (16 * baud), rounded. */
#include <orgsim/bf537.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/uart.h>

static uint32_t uart_bauds[2];

static uint32_t base(unsigned n) { return n ? UART1_BASE : UART0_BASE; }

int uart_enabled(unsigned n) { return (mmr_read16(base(n) + UART_GCTL) & UART_GCTL_UCEN) != 0; }

uint32_t uart_baud(unsigned n) { return uart_bauds[n & 1]; }

void uart_set_baud(unsigned n, uint32_t baud) {
  const uint32_t b = base(n);
  uint32_t div = (rt_sclk_hz() + 8 * baud) / (16 * baud);
  if (div == 0) div = 1;
  if (div > 0xFFFF) div = 0xFFFF;
  const uint16_t lcr = mmr_read16(b + UART_LCR) & (uint16_t)~UART_LCR_DLAB;
  mmr_write16(b + UART_LCR, lcr | UART_LCR_DLAB);
  mmr_write16(b + UART_DLL, (uint16_t)(div & 0xFF));
  mmr_write16(b + UART_DLH, (uint16_t)(div >> 8));
  mmr_write16(b + UART_LCR, lcr);
  rt_ssync();
  uart_bauds[n & 1] = baud;
}

void uart_init(unsigned n, uint32_t baud) {
  const uint32_t b = base(n);
  mmr_write16(b + UART_GCTL, UART_GCTL_UCEN);
  mmr_write16(b + UART_LCR, UART_LCR_WLS_8);
  uart_set_baud(n, baud);
  mmr_write16(b + UART_IER, 0);
  /* Discard whatever the receiver holds from before. */
  while (mmr_read16(b + UART_LSR) & UART_LSR_DR) (void)mmr_read16(b + UART_RBR);
}

void uart_putc(unsigned n, char c) {
  const uint32_t b = base(n);
  while (!(mmr_read16(b + UART_LSR) & UART_LSR_THRE)) {
  }
  mmr_write16(b + UART_THR, (uint8_t)c);
}

void uart_write(unsigned n, const char *s, unsigned len) {
  for (unsigned k = 0; k < len; ++k) uart_putc(n, s[k]);
}

int uart_getc(unsigned n) {
  const uint32_t b = base(n);
  if (!(mmr_read16(b + UART_LSR) & UART_LSR_DR)) return -1;
  return mmr_read16(b + UART_RBR) & 0xFF;
}

void uart_drain(unsigned n) {
  const uint32_t b = base(n);
  while (!(mmr_read16(b + UART_LSR) & UART_LSR_TEMT)) {
  }
}

void uart_irq_enable(unsigned n, uint16_t ier_bits) { mmr_write16(base(n) + UART_IER, ier_bits); }

static void console_ready(void) {
  if (!uart_enabled(0)) uart_init(0, RT_CONSOLE_BAUD);
}

void rt_console_puts(const char *s) {
  console_ready();
  while (*s) uart_putc(0, *s++);
}

void rt_console_hex(uint32_t v) {
  char buf[11] = "0x";
  for (int k = 0; k < 8; ++k) buf[2 + k] = "0123456789abcdef"[(v >> (28 - 4 * k)) & 0xF];
  buf[10] = 0;
  rt_console_puts(buf);
}

void rt_console_dec(uint32_t v) {
  char buf[11];
  int k = 10;
  buf[k] = 0;
  do {
    buf[--k] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  rt_console_puts(buf + k);
}
