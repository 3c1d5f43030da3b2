/* vision_camera: the vision benchmark's kernels (firmware/apps/vision_bench)
 * on camera frames instead of the synthetic scene (docs/vision.md "Camera
 * frames"). The OV7670 is programmed over the TWI in SCCB mode for QVGA
 * YUV 4:2:2 in the UYVY byte order the kernels take (COM7 QVGA/YUV, TSLB[3]
 * with COM13[0] clear: UYVY; COM15 full range), and two consecutive frames
 * come in through the PPI and DMA channel 0 (2D) into SDRAM, as
 * firmware/apps/camera_capture does. Frame 0 feeds every kernel, frame 1 is
 * the "next" frame of the optical-flow kernels. Then vision_bench.c (built
 * with VB_CAMERA) runs every kernel at 320 x 240 with its buffers in SDRAM
 * (VB_CAMERA_CMDLINE)
 * and prints its result lines ("vb KERNEL 320x240 sdram cycles N rc RC l1 B
 * ext B out HASH") through OUTC.
 *
 * Printed first (OUTC, so that the lines never interleave with the
 * benchmark's): "vbc sensor PID 0x.. VER 0x..", then "vbc frame K crc32 X"
 * for the two frames (CRC-32 of the UYVY bytes), which tells the host which
 * pictures of the camera source were captured. tests/firmware runs the
 * same kernels on the host's conversion of those pictures
 * (vision_camera_host) and compares every output digest. Exit status 0, or
 * 1 when the sensor does not answer, a capture fails or vb_main fails. */
#include <orgsim/runtime.h>
#include <stdio.h>
#include <stdlib.h>

#include "vb_camera.h"

#define WIDTH 320
#define HEIGHT 240
/* What vb_main may allocate from (frames, buffers of every kernel at
 * 320 x 240: about 3 MB); SDRAM is 32 MB. */
#define HEAP_BYTES (8u << 20)

vb_memory_map vb_memory;

static void out_line(const char *s) {
  while (*s) __asm__ volatile("OUTC %0;" ::"d"((int)*s++));
}

static int sensor_setup(void) {
  uint8_t pid = 0, ver = 0;
  if (ov7670_setup_qvga_yuv(OV7670_TSLB_UYVY, &pid, &ver)) return -1;
  char line[64];
  snprintf(line, sizeof line, "vbc sensor PID 0x%02x VER 0x%02x\n", pid, ver);
  out_line(line);
  return 0;
}

static int capture(uint8_t *buf, int k) {
  if (ppi_capture_frame(buf, WIDTH, HEIGHT) == 0) return 0;
  char line[96];
  snprintf(line, sizeof line, "vbc capture %d failed, PPI_STATUS 0x%04x DMA0 0x%04x\n", k,
           ppi_status(), dma_irq_status(0));
  out_line(line);
  return -1;
}

/* vb_main's frames: the sensor's next two whole QVGA frames. The first
 * capture after the mode change only lets the sensor apply it. */
int vb_camera_frames(int32_t w, int32_t h, uint8_t *uyvy0, uint8_t *uyvy1) {
  if (w != WIDTH || h != HEIGHT) {
    out_line("vbc the camera delivers 320x240 only\n");
    return -1;
  }
  if (capture(uyvy0, 0) || capture(uyvy0, 1) || (uyvy1 && capture(uyvy1, 2))) return -1;
  uint8_t *frames[2] = {uyvy0, uyvy1};
  for (int k = 0; k < 2 && frames[k]; ++k) {
    char line[64];
    snprintf(line, sizeof line, "vbc frame %d crc32 %08lx\n", k,
             (unsigned long)rt_crc32(frames[k], (size_t)w * (size_t)h * 2));
    out_line(line);
  }
  return 0;
}

int main(void) {
  twi_init(100, 1);
  if (sensor_setup()) {
    out_line("vbc no sensor answers at 0x21\n");
    return 1;
  }
  ppi_pins_enable();
  uint8_t *heap = malloc(HEAP_BYTES);
  if (!heap) {
    out_line("vbc no heap\n");
    return 1;
  }
  vb_memory.heap_start = (uintptr_t)heap;
  vb_memory.heap_end = ((uintptr_t)heap + HEAP_BYTES) & ~(uintptr_t)31;
  /* No L1 regions: at 320 x 240 no input frame fits in L1 data SRAM, so
   * the "l1" placement would be skipped anyway; only "sdram" is run. */
  return vb_main(VB_CAMERA_CMDLINE) ? 1 : 0;
}
