/* Example (a), docs/firmware.md: the OV7670 on the camera connector is
 * programmed over the TWI in SCCB mode (7-bit address 0x21, i.e. 0x42 /
 * 0x43) for QVGA YUV 4:2:2 (COM7), YUYV byte order (TSLB, COM13) and full
 * range (COM15); one 320 x 240 frame comes in through the PPI (8-bit data,
 * HREF on FS1, VSYNC on FS2) and DMA channel 0 in 2D into SDRAM. The
 * program prints the sensor's IDs and the CRC-32 of the frame;
 * tests/firmware compares it with the host's conversion of the same image
 * (camera_expect, the camera model's scaling and YUV functions). */
#include <orgsim/runtime.h>
#include <stdio.h>

#define WIDTH 320
#define HEIGHT 240

static uint16_t frame[WIDTH * HEIGHT] __attribute__((aligned(32)));

static int sensor_setup(void) {
  uint8_t pid = 0, ver = 0;
  if (ov7670_setup_qvga_yuv(OV7670_TSLB_YUYV, &pid, &ver)) return -1;
  printf("camera: sensor PID 0x%02x VER 0x%02x\n", pid, ver);
  uint8_t com7 = 0;
  if (sccb_read(OV7670_SCCB_ADDR, 0x12, &com7)) return -1;
  printf("camera: COM7 0x%02x\n", com7);
  return 0;
}

int main(void) {
  twi_init(100, 1);
  if (sensor_setup()) {
    printf("camera: no sensor answers at 0x%02x\n", OV7670_SCCB_ADDR);
    return 1;
  }
  ppi_pins_enable();
  /* The sensor needs a frame to apply the new mode; the second capture is
   * the first whole QVGA frame. */
  for (int k = 0; k < 2; ++k) {
    orgsim_marker("capture start", (uint32_t)k);
    if (ppi_capture_frame(frame, WIDTH, HEIGHT)) {
      printf("camera: capture %d failed, PPI_STATUS 0x%04x DMA0 0x%04x\n", k, ppi_status(),
             dma_irq_status(0));
      return 1;
    }
    orgsim_marker("capture done", (uint32_t)k);
  }
  printf("camera: frame %dx%d crc32 %08lx\n", WIDTH, HEIGHT,
         (unsigned long)rt_crc32(frame, sizeof frame));
  return 0;
}
