/* UART0/UART1 (16550-style, ADSP-BF537 Hardware Reference "UART Port
 * Controllers"): polled 8N1. UART0 is the console. */
#ifndef ORGSIM_RT_UART_H
#define ORGSIM_RT_UART_H

#include <stdint.h>

#define RT_CONSOLE_BAUD 115200u

/* Enables UART n (0/1) at `baud` from the current SCLK, 8 data bits, no
 * parity, 1 stop bit; no interrupts. */
void uart_init(unsigned n, uint32_t baud);
/* Recomputes the divisor after an SCLK change. */
void uart_set_baud(unsigned n, uint32_t baud);
uint32_t uart_baud(unsigned n);
int uart_enabled(unsigned n);
void uart_putc(unsigned n, char c);
void uart_write(unsigned n, const char *s, unsigned len);
/* A received byte, or -1 when none is waiting. */
int uart_getc(unsigned n);
/* Waits until the transmitter is empty (LSR.TEMT): every byte is out. */
void uart_drain(unsigned n);
/* Enables / disables UART n's interrupt sources (UART_IER_* bits). */
void uart_irq_enable(unsigned n, uint16_t ier_bits);

/* The console (UART0) without stdio, usable from fault handlers. */
void rt_console_puts(const char *s);
void rt_console_hex(uint32_t v);
void rt_console_dec(uint32_t v);

#endif /* ORGSIM_RT_UART_H */
