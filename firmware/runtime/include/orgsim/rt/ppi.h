/* Parallel peripheral interface (ADSP-BF537 Hardware Reference, "Parallel
 * Peripheral Interface"), receive for a camera: data on PPI0-7 (port G),
 * PPI_CLK, frame syncs on port F; DMA channel 0. */
#ifndef ORGSIM_RT_PPI_H
#define ORGSIM_RT_PPI_H

#include <stdint.h>

/* PPI_CONTROL for 8-bit receive with 2 or 3 external frame syncs
 * (PORT_CFG 10, XFR_TYPE 11), optionally packed (two bytes per 16-bit DMA
 * word). */
#define PPI_RX_EXT_FS23 (0x0020u | 0x000Cu)

/* Assigns PPI_CLK, FS1, FS2 and PPI0-7 to the PPI (PORTF_FER/PORTG_FER). */
void ppi_pins_enable(void);
/* Programs receive: PPI_COUNT = samples per line - 1, PPI_DELAY,
 * PPI_FRAME = lines, PPI_CONTROL = `control` without PORT_EN. */
void ppi_configure(uint16_t control, uint16_t samples_per_line, uint16_t delay, uint16_t lines);
void ppi_enable(void);
void ppi_disable(void);
uint16_t ppi_status(void);
void ppi_clear_status(uint16_t bits);

/* Captures one frame of `width` x `height` 16-bit samples (YUV422: two
 * bytes per pixel, packed 8-bit PPI data) into `buf` with DMA0 in 2D, then
 * stops the PPI. Sleeps in IDLE meanwhile, woken by DMA0's interrupt
 * (handlers on IRQ_PPI and IRQ_DMA_ERROR for the time of the capture).
 * Returns 0, or -1 on a DMA error or a PPI overrun/underrun/line error. */
int ppi_capture_frame(void *buf, uint16_t width, uint16_t height);
/* The same with further PPI_CONTROL bits, e.g. PPI_POLS_LOW for a sensor
 * whose HREF and VSYNC are active low. */
int ppi_capture_frame_with(void *buf, uint16_t width, uint16_t height, uint16_t control);
/* PPI_CONTROL POLS: frame syncs active low. */
#define PPI_POLS_LOW 0x8000u

#endif /* ORGSIM_RT_PPI_H */
