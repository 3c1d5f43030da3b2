/* Example (a), docs/firmware.md: the OV7670 on the camera connector is
 * programmed over the TWI in SCCB mode (7-bit address 0x21, i.e. 0x42 /
 * 0x43) for QVGA YUV 4:2:2 (COM7), YUYV byte order (TSLB, COM13) and full
 * range (COM15); one 320 x 240 frame comes in through the PPI (8-bit data,
 * HREF on FS1, VSYNC on FS2) and DMA channel 0 in 2D into SDRAM. The
 * program prints the sensor's IDs and the CRC-32 of the frame;
 * tests/firmware compares it with the host's conversion of the same image
 * (camera_expect, the camera model's scaling and YUV functions).
 * Arguments: size=vga|qvga|qqvga (VGA; QVGA by COM7; QQVGA by the DCW
 * down-sampler, COM3/SCALING_DCWCTR) and sync=high|low (COM10 HREF and
 * VSYNC polarity, PPI POLS to match); tests/rtl compares the frames of the
 * TLM and RTL camera paths with them. */
#include <orgsim/rt/ov7670.h> /* rt_crc32 */
#include <orgsim/runtime.h>
#include <stdio.h>
#include <string.h>

#define OV7670 0x21
#define MAX_WIDTH 640
#define MAX_HEIGHT 480

/* The frame buffer (tests read it by this symbol). */
uint16_t frame[MAX_WIDTH * MAX_HEIGHT] __attribute__((aligned(32)));
static unsigned width = 320, height = 240;
static int sync_low;

static int sensor_setup(void) {
  const uint8_t com7 = width == 320 ? 0x10 : 0x00; /* QVGA, else VGA; YUV */
  const uint8_t regs[][2] = {
      {0x12, com7},
      {0x3A, 0x04},                       /* TSLB: YUYV with COM13 UV swap off */
      {0x3D, 0xC0},                       /* COM13: gamma, UV saturation auto, no UV swap */
      {0x40, 0xC0},                       /* COM15: output range 00..FF */
      {0x0C, width == 160 ? 0x04 : 0},    /* COM3: DCW enable for QQVGA */
      {0x72, width == 160 ? 0x22 : 0x11}, /* SCALING_DCWCTR: 1/4 per direction */
      {0x15, sync_low ? 0x0A : 0x00},     /* COM10: HREF and VSYNC negative */
  };
  if (sccb_write(OV7670, 0x12, 0x80)) return -1; /* COM7 reset */
  rt_delay_us(2000);                             /* >= 1 ms after reset */
  uint8_t pid = 0, ver = 0;
  if (sccb_read(OV7670, 0x0A, &pid) || sccb_read(OV7670, 0x0B, &ver)) return -1;
  printf("camera: sensor PID 0x%02x VER 0x%02x\n", pid, ver);
  for (unsigned k = 0; k < sizeof regs / sizeof regs[0]; ++k) {
    if (sccb_write(OV7670, regs[k][0], regs[k][1])) return -1;
  }
  uint8_t got = 0;
  if (sccb_read(OV7670, 0x12, &got)) return -1;
  printf("camera: COM7 0x%02x\n", got);
  return 0;
}

int main(int argc, char **argv) {
  for (int k = 1; k < argc; ++k) {
    if (!strcmp(argv[k], "size=vga")) {
      width = 640, height = 480;
    } else if (!strcmp(argv[k], "size=qvga")) {
      width = 320, height = 240;
    } else if (!strcmp(argv[k], "size=qqvga")) {
      width = 160, height = 120;
    } else if (!strcmp(argv[k], "sync=low")) {
      sync_low = 1;
    } else if (!strcmp(argv[k], "sync=high")) {
      sync_low = 0;
    } else {
      printf("camera: unknown argument '%s' (size=vga|qvga|qqvga sync=high|low)\n", argv[k]);
      return 2;
    }
  }
  twi_init(100, 1);
  if (sensor_setup()) {
    printf("camera: no sensor answers at 0x%02x\n", OV7670);
    return 1;
  }
  ppi_pins_enable();
  /* The sensor needs a frame to apply the new mode; the second capture is
   * the first whole QVGA frame. */
  for (int k = 0; k < 2; ++k) {
    orgsim_marker("capture start", (uint32_t)k);
    if (ppi_capture_frame_with(frame, (uint16_t)width, (uint16_t)height,
                               (uint16_t)(sync_low ? PPI_POLS_LOW : 0))) {
      printf("camera: capture %d failed, PPI_STATUS 0x%04x DMA0 0x%04x\n", k, ppi_status(),
             dma_irq_status(0));
      return 1;
    }
    orgsim_marker("capture done", (uint32_t)k);
  }
  printf("camera: frame %ux%u crc32 %08lx\n", width, height,
         (unsigned long)rt_crc32(frame, (size_t)width * height * 2));
  return 0;
}
