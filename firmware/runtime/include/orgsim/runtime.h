/* The orgsim bare-metal firmware runtime (docs/firmware.md): start-up,
 * event vectors and interrupt dispatch, clocks, caches, console, tick,
 * heap, trace markers and the drivers of the BF537 peripherals. An app
 * links orgsim_runtime (orgsim_bare_app() in firmware/runtime), defines
 * main() and includes this header; by the time main() runs:
 *   - the PLL runs CCLK 500 MHz / SCLK 100 MHz (CLKIN 25 MHz),
 *   - the SDRAM controller is set up for the CM-BF537E's 32 MB,
 *   - the instruction and data caches are on (CPLBs: L1, SDRAM
 *     cacheable, async memory, MMRs),
 *   - the core runs at IVG15 in supervisor mode with interrupts enabled,
 *   - UART0 is the console behind printf (115200 8N1),
 *   - malloc() takes memory from SDRAM after .bss.
 * Returning from main() or calling exit() flushes stdio, waits until UART0
 * has shifted out the last byte, writes ORGSIM_CTL_EXIT and idles forever. */
#ifndef ORGSIM_RUNTIME_H
#define ORGSIM_RUNTIME_H

#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/clocks.h>
#include <orgsim/rt/dma.h>
#include <orgsim/rt/emac.h>
#include <orgsim/rt/gpio.h>
#include <orgsim/rt/gptimer.h>
#include <orgsim/rt/irq.h>
#include <orgsim/rt/mmio.h>
#include <orgsim/rt/ov7670.h>
#include <orgsim/rt/ppi.h>
#include <orgsim/rt/rtc.h>
#include <orgsim/rt/spi.h>
#include <orgsim/rt/twi.h>
#include <orgsim/rt/uart.h>
#include <orgsim/rt/wdog.h>
#include <stddef.h>
#include <stdint.h>

/* Trace marker for the simulator ("frame start", value): one store to
 * ORGSIM_CTL_VALUE and one to ORGSIM_CTL_MARKER. The name must stay in
 * memory (a string literal). On hardware the stores go to a reserved MMR
 * area. */
static inline void orgsim_marker(const char *name, uint32_t value) {
  *(volatile uint32_t *)ORGSIM_CTL_VALUE = value;
  *(volatile uint32_t *)ORGSIM_CTL_MARKER = (uint32_t)name;
}

/* Ends the run with `code` without flushing stdio (exit() flushes). */
void rt_halt(int code) __attribute__((noreturn));

/* Periodic tick from the core timer (IVTMR). `hz` ticks per second of CCLK;
 * `fn` (may be NULL) runs in the interrupt at every tick. rt_pll_set()
 * keeps the rate. */
typedef void (*rt_tick_fn)(uint32_t ticks);
void rt_tick_start(uint32_t hz, rt_tick_fn fn);
void rt_tick_stop(void);
uint32_t rt_ticks(void);
/* Waits (IDLE between interrupts) until `n` more ticks have passed. */
void rt_tick_wait(uint32_t n);

/* Busy-waits about `us` microseconds of CCLK (CYCLES). */
void rt_delay_us(uint32_t us);

/* Console output (printf, write to fd 1/2): polled by default; with
 * rt_console_async(1) it goes into a 4 KB ring that UART0's transmit
 * interrupt (IRQ_UART0_TX) drains, and printf returns at once unless the
 * ring is full (then it sleeps in IDLE until there is room). exit() and
 * rt_pll_set() empty the ring first (polled). The fault reports still
 * write polled, past whatever the ring holds. */
void rt_console_async(int on);

/* The command line: main(argc, argv) gets argv[0] = "firmware" and then
 * the words of the string a loader left in scratch SRAM with R0 pointing
 * at it (the platform passes `orgsim run ... -- ARGS` and the organism's
 * per-module arguments that way), split at blanks; at most RT_ARGV_MAX
 * words of at most RT_CMDLINE_MAX - 1 characters in all. Without a valid
 * pointer (hardware, a cold boot) argc is 1. rt_parse_cmdline() is the
 * splitter: `line` up to `max` bytes (no NUL within: empty), copied to
 * `copy` and cut there; returns argc, argv[argc] = NULL. */
#define RT_CMDLINE_MAX 4096
#define RT_ARGV_MAX 64
int rt_parse_cmdline(const char *line, size_t max, char *copy, size_t copy_size, char **argv,
                     int argv_max);

/* Heap as newlib's malloc sees it: [start, end) and the current break. */
void rt_heap_bounds(uintptr_t *start, uintptr_t *end, uintptr_t *brk);

#endif /* ORGSIM_RUNTIME_H */
