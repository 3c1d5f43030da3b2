/* One firmware for every module of the organism (docs/firmware.md
 * "organism_node"): configured from its command line,
 *
 *   id=N role=ROLE [mac=3a:15:02:56:44:4N] [master=1] [ROLE ARGS]
 *
 * it joins the organism (firmware/organism: breathing, the neighbour table,
 * messages) and then plays its role:
 *   camera  captures QVGA YUV 4:2:2 frames from the OV7670 (TWI, PPI,
 *           DMA0, as firmware/apps/camera_capture) and sends each whole
 *           frame to module send_to= (default 2) as one message; frames=
 *           (default 1, 0: no end) frames, period_ms= between capture
 *           starts (default 0: as fast as they are delivered);
 *   worker  receives images and reports the CRC-32 of each;
 *   busy    computes without pause (CRC-32 passes over 64 KB) while it
 *           breathes: a fully loaded core, for speed measurements;
 *   other   (idle, relay, ...) breathes and keeps its table.
 * Every module prints its neighbour table once a simulated second. The
 * program never ends by itself (a role that fails says so and the module
 * keeps breathing): the organism's run ends it. Exit code 2: a bad
 * command line, 1: org_start failed. */
#include <orgsim/organism.h>
#include <orgsim/runtime.h>
#include <stdio.h>
#include <string.h>

#define OV7670 0x21
#define WIDTH 320
#define HEIGHT 240

static uint16_t frame[WIDTH * HEIGHT] __attribute__((aligned(32)));

static int sensor_setup(void) {
  static const uint8_t regs[][2] = {
      {0x12, 0x10}, /* COM7: QVGA, YUV */
      {0x3A, 0x04}, /* TSLB: YUYV with COM13 UV swap off */
      {0x3D, 0xC0}, /* COM13: gamma, UV saturation auto, no UV swap */
      {0x40, 0xC0}, /* COM15: output range 00..FF */
  };
  if (sccb_write(OV7670, 0x12, 0x80)) return -1; /* COM7 reset */
  rt_delay_us(2000);                             /* >= 1 ms after reset */
  uint8_t pid = 0, ver = 0;
  if (sccb_read(OV7670, 0x0A, &pid) || sccb_read(OV7670, 0x0B, &ver)) return -1;
  if (pid != 0x76) return -1; /* PID of the OV7670 (datasheet: 0x76, VER 0x73) */
  for (unsigned k = 0; k < sizeof regs / sizeof regs[0]; ++k) {
    if (sccb_write(OV7670, regs[k][0], regs[k][1])) return -1;
  }
  printf("camera: sensor PID 0x%02x VER 0x%02x\n", pid, ver);
  return 0;
}

static void line_start(void) { org_print_time(org_now_ms()); }

/* Role busy: a core that never waits (the load of the MPI speed benchmark,
 * docs/scale.md): CRC-32 over a 64 KB buffer in SDRAM, again and again,
 * while the organism's interrupts breathe; a marker per 16 passes. */
static void run_busy(void) {
  static uint8_t work[65536];
  for (uint32_t k = 0; k < sizeof work; ++k) work[k] = (uint8_t)(k * 131u + 7u);
  uint32_t crc = 0;
  for (uint32_t pass = 0;; ++pass) {
    crc ^= org_crc32(work, sizeof work);
    work[pass % sizeof work] = (uint8_t)crc;
    if ((pass & 15u) == 15u) org_marker("busy_passes", pass + 1);
  }
}

static int run_camera(const struct org_config *cfg, uint8_t send_to, uint32_t frames,
                      uint32_t period_ms) {
  (void)cfg;
  twi_init(100, 1);
  if (sensor_setup()) {
    printf("camera: no sensor answers at 0x%02x\n", OV7670);
    return 1;
  }
  ppi_pins_enable();
  /* The sensor needs a frame to apply the new mode: the first capture is
   * thrown away, the next ones are whole QVGA frames. */
  if (ppi_capture_frame(frame, WIDTH, HEIGHT)) {
    printf("camera: capture failed, PPI_STATUS 0x%04x\n", ppi_status());
    return 1;
  }
  if (org_wait_active(send_to, org_now_ms() + 5000u)) {
    line_start();
    printf(" camera: module %u not active, nothing sent\n", send_to);
    return 0;
  }
  uint32_t next_start = org_now_ms();
  for (uint32_t k = 0; frames == 0 || k < frames; ++k) {
    if (period_ms) {
      org_sleep_until(next_start);
      next_start += period_ms;
    }
    if (ppi_capture_frame(frame, WIDTH, HEIGHT)) {
      printf("camera: capture failed, PPI_STATUS 0x%04x\n", ppi_status());
      return 1;
    }
    org_marker("capture_done", k);
    const uint32_t crc = org_crc32(frame, sizeof frame);
    const uint32_t t0 = org_now_ms();
    const int h = org_send(send_to, ORG_MSG_IMAGE_YUV422, frame, sizeof frame);
    uint32_t retransmits = 0;
    const int state = org_send_wait(h, &retransmits);
    line_start();
    if (state == ORG_SEND_DONE) {
      org_marker("image_sent", k);
      printf(" camera: sent frame=%lu to=%u len=%lu crc32=%08lx ms=%lu retransmits=%lu\n",
             (unsigned long)k, send_to, (unsigned long)sizeof frame, (unsigned long)crc,
             (unsigned long)(org_now_ms() - t0), (unsigned long)retransmits);
    } else {
      printf(" camera: frame=%lu to=%u failed (handle %d)\n", (unsigned long)k, send_to, h);
      if (org_wait_active(send_to, UINT32_MAX)) return 1;
    }
  }
  return 0;
}

static void run_worker(void) {
  struct org_message m;
  for (uint32_t k = 0;; ++k) {
    org_receive(&m, UINT32_MAX);
    const uint32_t crc = org_crc32(m.data, m.len);
    org_marker("image_crc", crc);
    org_print_time(m.at_ms);
    printf(" worker: received n=%lu from=%u type=%u len=%lu crc32=%08lx\n", (unsigned long)k, m.src,
           m.type, (unsigned long)m.len, (unsigned long)crc);
    org_release(&m);
  }
}

int main(int argc, char **argv) {
  struct org_config cfg;
  char err[96];
  if (org_parse_args(argc, argv, &cfg, err, sizeof err)) {
    printf("organism_node: %s\n", err);
    return 2;
  }
  int bad = 0;
  const uint32_t send_to = org_arg_uint(argc, argv, "send_to", 2, &bad);
  const uint32_t frames = org_arg_uint(argc, argv, "frames", 1, &bad);
  const uint32_t period_ms = org_arg_uint(argc, argv, "period_ms", 0, &bad);
  const int camera = strcmp(cfg.role, "camera") == 0;
  if (bad || send_to < 1 || send_to > 255 || (camera && send_to == cfg.id)) {
    printf("organism_node: send_to=, frames=, period_ms= need numbers (send_to 1-255, not id)\n");
    return 2;
  }
  if (org_start(&cfg)) return 1;
  int rc = 0;
  if (camera) {
    rc = run_camera(&cfg, (uint8_t)send_to, frames, period_ms);
  } else if (strcmp(cfg.role, "worker") == 0) {
    run_worker();
  } else if (strcmp(cfg.role, "busy") == 0) {
    run_busy();
  }
  if (rc) {
    /* The role could not go on (no sensor, a capture failed): said on the
     * console; the module stays in the organism, breathing. */
    org_marker("role_failed", (uint32_t)rc);
    printf("organism_node: role %s stopped\n", cfg.role);
  }
  /* Nothing (more) to do: breathe and keep the table. */
  org_sleep_until(UINT32_MAX);
  return 0;
}
