/* camera_bench: the load of the RTL camera speed measurement (docs/rtl.md,
 * `ninja bench_rtl_camera`). The OV7670 streams VGA YUV 4:2:2 at 30 frames
 * per second into SDRAM through the PPI and DMA channel 0 in autobuffer
 * mode (no gap between frames, no core involvement), while the core runs
 * vision kernels on the latest frame without pause: UYVY to grey, Sobel and
 * the L1 gradient magnitude of the vision library (as vision_bench times
 * them). Arguments: frames=N (default 30: one simulated second).
 * Prints the frames captured, kernel passes and the PPI status at the end. */
#include <orgsim/runtime.h>
#include <orgsim/vision/color.h>
#include <orgsim/vision/gradient.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OV7670 0x21
#define W 640
#define H 480

static uint16_t frame[W * H] __attribute__((aligned(32)));
static uint8_t grey[W * H] __attribute__((aligned(32)));
static int16_t gx[W * H] __attribute__((aligned(32)));
static int16_t gy[W * H] __attribute__((aligned(32)));
static uint16_t mag[W * H] __attribute__((aligned(32)));
static volatile unsigned frames_done;

static void on_frame(unsigned id, void *arg) {
  (void)id;
  (void)arg;
  dma_clear_irq(0, DMA_DONE);
  ++frames_done;
}

int main(int argc, char **argv) {
  unsigned frames = 30;
  for (int k = 1; k < argc; ++k) {
    if (!strncmp(argv[k], "frames=", 7)) frames = (unsigned)atoi(argv[k] + 7);
  }
  twi_init(100, 1);
  if (sccb_write(OV7670, 0x12, 0x80)) {
    printf("camera_bench: no sensor\n");
    return 1;
  }
  rt_delay_us(2000);
  /* VGA YUV (COM7 0), YUYV, full range. */
  if (sccb_write(OV7670, 0x12, 0x00) || sccb_write(OV7670, 0x3A, 0x04) ||
      sccb_write(OV7670, 0x3D, 0xC0) || sccb_write(OV7670, 0x40, 0xC0)) {
    return 1;
  }
  ppi_pins_enable();
  rt_irq_attach(IRQ_PPI, on_frame, 0);
  /* One 2D work unit per frame, restarting by itself (FLOW autobuffer). */
  dma_start(0, frame, (uint16_t)(WNR | WDSIZE_16 | DMA2D | DI_EN | FLOW_AUTO), W, 2, H, 2);
  ppi_configure((uint16_t)(PPI_RX_EXT_FS23 | PPI_PACK_EN), 2 * W, 0, H);
  ppi_enable();
  osv_u8 src = {(uint8_t *)frame, 2 * W, H, 2 * W};
  osv_u8 g = {grey, W, H, W};
  osv_s16 x = {gx, W, H, W}, y = {gy, W, H, W};
  osv_u16 m = {mag, W, H, W};
  unsigned passes = 0;
  while (frames_done < frames) {
    osv_uyvy_to_grey(&src, &g);
    osv_sobel(&g, &x, &y);
    osv_grad_mag_l1(&x, &y, &m);
    ++passes;
  }
  ppi_disable();
  dma_stop(0);
  printf("camera_bench: frames %u passes %u ppi_status 0x%04x\n", frames_done, passes,
         ppi_status());
  return 0;
}
