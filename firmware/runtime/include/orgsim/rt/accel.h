/* The FPGA Hessian-response accelerator on async bank 3 (rtl/accel/
 * hessian_accel.sv, docs/rtl.md "FPGA vision accelerator"): one response
 * layer of the SURF box-filter detector (vision/src/surf_fixed.c, det in
 * Q16 or trace in Q8) computed from the 8-bit image, fed and drained by
 * memory DMA (stream 0 in, stream 1 out), completion on a PF pin into the
 * SIC (interrupt A of port F).
 *
 * The register map and accel_norm() are plain C without the runtime, so
 * host testbenches include this header too. */
#ifndef ORGSIM_RT_ACCEL_H
#define ORGSIM_RT_ACCEL_H

#include <stddef.h>
#include <stdint.h>

/* AMS3: the CM-BF537E's flash occupies banks 0-1 (docs/platform.md). */
#define ACCEL_BASE 0x20300000u

/* 16-bit registers, byte offsets (decoded modulo 32 in the bank). */
#define ACCEL_ID 0x00u
#define ACCEL_CTRL 0x02u
#define ACCEL_STATUS 0x04u
#define ACCEL_WIDTH 0x06u
#define ACCEL_HEIGHT 0x08u
#define ACCEL_LOBE 0x0Au
#define ACCEL_STEP_LOG2 0x0Cu
#define ACCEL_M_LO 0x0Eu
#define ACCEL_M_HI 0x10u
#define ACCEL_MXY_LO 0x12u
#define ACCEL_MXY_HI 0x14u
#define ACCEL_SHIFTS 0x16u
#define ACCEL_DATA_IN 0x18u
#define ACCEL_DATA_OUT 0x1Au
#define ACCEL_SAMPLES_X 0x1Cu
#define ACCEL_SAMPLES_Y 0x1Eu

#define ACCEL_ID_VALUE 0xACC5u
#define ACCEL_CTRL_START 0x0001u
#define ACCEL_CTRL_IRQ_EN 0x0002u
#define ACCEL_CTRL_TRACE 0x0004u /* mode: trace (Q8) instead of det (Q16) */
#define ACCEL_CTRL_ABORT 0x0008u
#define ACCEL_CTRL_ODD 0x0010u /* rows start at the high byte of their first word */
#define ACCEL_STATUS_BUSY 0x0001u
#define ACCEL_STATUS_DONE 0x0002u
#define ACCEL_STATUS_ERR_CFG 0x0004u
#define ACCEL_STATUS_ERR_WRITE 0x0008u
#define ACCEL_STATUS_ERR_READ 0x0010u
#define ACCEL_STATUS_ERRORS 0x001Cu
/* accel_run's own flag in its result: no interrupt came (the job aborted) */
#define ACCEL_RUN_NO_IRQ 0x8000u
/* SIC_ISR polls accel_run waits at most for the interrupt */
#define ACCEL_IRQ_POLLS 100000

/* The synthesised block's limits (hessian_accel.sv parameters WMAX, LMAX). */
#define ACCEL_MAX_WIDTH 320
#define ACCEL_MAX_FILTER 51

/* Normalisation of filter size L as fx_norm_init in surf_fixed.c computes
 * it: D = (raw * m + 2^(sh-1)) >> sh with m in [2^30, 2^31), m = round(2^sh
 * 256 / L^2) for Dxx, Dyy and round(2^shxy 0.9 256 / L^2) for Dxy. */
typedef struct {
  uint32_t m, mxy;
  uint32_t sh, shxy;
} accel_norm_t;

static inline accel_norm_t accel_norm(int32_t L) {
  accel_norm_t n;
  const uint64_t L2 = (uint64_t)L * (uint64_t)L;
  uint32_t sh = 0;
  while ((((uint64_t)256 << sh) / L2) < ((uint64_t)1 << 30)) ++sh;
  n.sh = sh;
  n.m = (uint32_t)((((uint64_t)256 << sh) + L2 / 2) / L2);
  const uint64_t d = L2 * 10u;
  uint32_t shxy = 0;
  while ((((uint64_t)2304 << shxy) / d) < ((uint64_t)1 << 30)) ++shxy;
  n.shxy = shxy;
  n.mxy = (uint32_t)((((uint64_t)2304 << shxy) + d / 2) / d);
  return n;
}

#ifndef ORGSIM_ACCEL_HOST
/* A layer job: the w x h 8-bit image at `pixels` (rows `stride` bytes
 * apart, stride even; an odd address is fed from the byte below it), filter size L = 3 l (l odd, L <=
 * ACCEL_MAX_FILTER), sample step 1 << step_log2. The samples (rows i0..i1,
 * columns j0..j1 of osv__surf_range) go to `out`, row k at out + k *
 * out_stride int32 elements. */
typedef struct {
  const uint8_t *pixels;
  int32_t width, height, stride;
  int32_t filter, step_log2;
  int trace; /* 0: det (Q16), 1: Dxx + Dyy (Q8) */
  int32_t *out;
  int32_t out_stride;
} accel_job;

/* AMBCTL1's bank 3 half the driver programs: ARDY enabled, ready high
 * (RDYEN, RDYPOL), transition 1, setup 1, hold 1, read and write access 5
 * SCLK. The block holds ARDY until it has the data and drops it up to 3 of
 * its clocks after the strobe; hold + setup + access (7 SCLK, 70 ns at
 * SCLK 100 MHz) must exceed that before the next access samples ARDY, so
 * this timing serves FPGA clocks from 50 MHz (docs/rtl.md). */
#define ACCEL_AMBCTL_BANK3 0x5557u

/* Programs bank 3's timing and PF `irq_pin` as a level-sensitive input on
 * interrupt A (IRQ_PORTFG_A in the SIC); returns 0, or -1 when no
 * accelerator answers (ID). */
int accel_init(unsigned irq_pin);
/* Runs the job: the registers, then per sample row memory DMA of its
 * image rows into DATA_IN (stream 0) and of the previous row's samples
 * out of DATA_OUT (stream 1), so that neither stream waits on the other
 * (an ARDY-held access holds the bus). The image rows are written back
 * from the data cache first and the output rows invalidated after. Waits
 * for the interrupt (the PF pin's request in SIC_ISR, with DONE or an
 * error in STATUS), acknowledges it and returns the final STATUS:
 * ACCEL_STATUS_DONE, or with error bits (ACCEL_STATUS_ERR_READ also for a
 * DMA error, ACCEL_RUN_NO_IRQ when no interrupt came); -1 for a job the
 * block cannot take (size, filter, alignment). */
int accel_run(const accel_job *job);
/* The layer's sample grid: rows i0..i1, columns j0..j1 (osv__surf_range). */
void accel_range(int32_t n, int32_t step, int32_t filter, int32_t *lo, int32_t *hi);
#endif

#endif /* ORGSIM_RT_ACCEL_H */
