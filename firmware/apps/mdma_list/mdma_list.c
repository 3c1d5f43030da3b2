/* Example (d), docs/firmware.md: a memory-DMA copy driven by descriptor
 * lists. 12 KB of pseudo-random data (xorshift32) in SDRAM move on MDMA
 * stream 0 as three work units, each a large-model descriptor on the source
 * and on the destination channel:
 *   1. 32-bit words, 1D, into L1 data bank A;
 *   2. 16-bit words, read in order as a 64 x 32 matrix and written
 *      transposed (destination 2D with a negative Y_MODIFY) into SDRAM;
 *   3. bytes, written in reverse order (X_MODIFY -1) into SDRAM.
 * The program prints the CRC-32 of each destination; tests/firmware
 * computes the same from the same data on the host. */
#include <orgsim/rt/ov7670.h> /* rt_crc32 */
#include <orgsim/runtime.h>
#include <stdio.h>
#include <string.h>

#define WORDS 3072u /* 12 KB of source */
#define SEED 0x1234567u

static uint32_t src[WORDS] __attribute__((aligned(32)));
static uint32_t dst1[1024] RT_L1_BSS __attribute__((aligned(32)));
static uint16_t dst2[32][64] __attribute__((aligned(32)));
static uint8_t dst3[4096] __attribute__((aligned(32)));
static struct dma_desc_large sd[3], dd[3];

int main(void) {
  uint32_t x = SEED;
  for (unsigned k = 0; k < WORDS; ++k) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    src[k] = x;
  }
  memset(dst1, 0, sizeof dst1);
  memset(dst2, 0, sizeof dst2);
  memset(dst3, 0, sizeof dst3);

  const uint16_t next = FLOW_LARGE | DMA_NDSIZE(9) | DMAEN;
  const uint16_t last = FLOW_STOP | DMAEN;
  /* Source: three contiguous pieces of src. */
  dma_desc_large_set(&sd[0], &sd[1], &src[0], next | WDSIZE_32, 1024, 4, 0, 0);
  dma_desc_large_set(&sd[1], &sd[2], &src[1024], next | WDSIZE_16, 2048, 2, 0, 0);
  dma_desc_large_set(&sd[2], 0, &src[2048], last | WDSIZE_8, 4096, 1, 0, 0);
  /* Destination: element (i, j) of the 64 x 32 source matrix goes to
   * dst2[j][i]: X walks down a column (32 rows of 128 bytes), Y steps back
   * to the top of the next column. */
  dma_desc_large_set(&dd[0], &dd[1], dst1, next | WNR | WDSIZE_32, 1024, 4, 0, 0);
  dma_desc_large_set(&dd[1], &dd[2], dst2, next | WNR | WDSIZE_16 | DMA2D, 32, 128, 64,
                     (int16_t)(2 - 31 * 128));
  dma_desc_large_set(&dd[2], 0, &dst3[4095], last | WNR | WDSIZE_8 | DI_EN, 4096, -1, 0, 0);

  rt_dcache_flush(src, sizeof src);
  rt_dcache_flush(sd, sizeof sd);
  rt_dcache_flush(dd, sizeof dd);
  rt_dcache_invalidate(dst2, sizeof dst2);
  rt_dcache_invalidate(dst3, sizeof dst3);

  orgsim_marker("mdma start", 0);
  const uint32_t c0 = rt_cycles();
  mdma_start_lists(0, sd, dd, FLOW_LARGE | DMA_NDSIZE(9), FLOW_LARGE | DMA_NDSIZE(9));
  const int r = mdma_wait(0);
  const uint32_t c1 = rt_cycles();
  orgsim_marker("mdma done", c1 - c0);
  rt_dcache_invalidate(dst2, sizeof dst2);
  rt_dcache_invalidate(dst3, sizeof dst3);

  printf("mdma: status %s, s0 irq 0x%04x d0 irq 0x%04x\n", r ? "error" : "ok",
         dma_irq_status(DMA_CH_MDMA_S0), dma_irq_status(DMA_CH_MDMA_D0));
  printf("mdma: crc32 l1 %08lx transposed %08lx reversed %08lx\n",
         (unsigned long)rt_crc32(dst1, sizeof dst1), (unsigned long)rt_crc32(dst2, sizeof dst2),
         (unsigned long)rt_crc32(dst3, sizeof dst3));
  printf("mdma: %lu core cycles for 12 KB\n", (unsigned long)(c1 - c0));
  return r ? 1 : 0;
}
