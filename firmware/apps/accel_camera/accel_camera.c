/* accel_camera: the camera and the FPGA accelerator of one module together
 * (testbench/configs/single_rtl_camera_accel.yaml, docs/rtl.md). The
 * OV7670 (the RTL camera path when module.camera.model=rtl) sends QVGA YUV
 * 4:2:2 frames through the PPI and DMA channel 0. On the luma of each frame
 * the SURF detector runs twice: on the core alone (osv_surf_fixed_detect)
 * and with its response layers up to L = 51 on the accelerator
 * (module.accel.enabled; osv_surf_fixed_detect_layers, as surf_ladder's
 * step 7); the keypoints must be byte-identical. The trace mode is checked
 * too: the L = 15 trace layer against osv_surf_fixed_hessian on every 32nd
 * sample row. Prints per frame
 *   accel: frame F keypoints K kphash H same 0|1 detect_cycles S accel_detect_cycles A
 *   accel: frame F trace L 15 samples N mismatches M
 * and at the end "accel: done frames F mismatches M" (keypoint sets that
 * differ plus trace samples); exit status 0 when everything agreed, 1
 * otherwise (or without camera or accelerator). Arguments: frames=N
 * (default 1); other key=value arguments (the organism's id=...) are not
 * this program's and are ignored. */
#include <orgsim/rt/accel.h>
#include <orgsim/runtime.h>
#include <orgsim/vision/surf.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OV7670 0x21
#define W 320
#define H 240
#define IRQ_PIN 6 /* module.accel.irq_pin's default, PF6 */

static uint16_t frame[W * H] __attribute__((aligned(32)));
static uint8_t grey[W * H] __attribute__((aligned(32)));
static uint32_t iidata[(W + 1) * (H + 1)] __attribute__((aligned(32)));
static int32_t hw[W * H] __attribute__((aligned(32)));
/* the detector's 3 response layers (osv_surf_detect_scratch_bytes) */
static uint8_t scratch[3 * W * H * 4 + 256] __attribute__((aligned(32)));

static int sensor_setup(void) {
  /* QVGA YUV (COM7), YUYV (TSLB, COM13), full range (COM15) */
  const uint8_t regs[][2] = {{0x12, 0x10}, {0x3A, 0x04}, {0x3D, 0xC0}, {0x40, 0xC0}};
  if (sccb_write(OV7670, 0x12, 0x80)) return -1;
  rt_delay_us(2000);
  for (unsigned k = 0; k < sizeof regs / sizeof regs[0]; ++k) {
    if (sccb_write(OV7670, regs[k][0], regs[k][1])) return -1;
  }
  return 0;
}

static uint32_t fnv(const void *p, size_t n) {
  const uint8_t *s = (const uint8_t *)p;
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < n; ++i) h = (h ^ s[i]) * 16777619u;
  return h;
}

/* osv_surf_layer_fn: layers up to the block's filter limit on the FPGA. */
static int fpga_layer(void *ctx, const osv_u32 *ii, int32_t L, int32_t step, int32_t i0, int32_t i1,
                      int32_t j0, int32_t j1, int32_t *lay, int32_t cols) {
  (void)ctx;
  (void)ii;
  (void)i0;
  (void)i1;
  (void)j0;
  (void)j1;
  if (L > ACCEL_MAX_FILTER) return 0;
  int32_t lg = 0;
  while ((1 << lg) < step) ++lg;
  const accel_job job = {grey, W, H, W, L, lg, 0, lay, cols};
  return accel_run(&job) == ACCEL_STATUS_DONE ? 1 : -1;
}

#define CAP 512
static osv_surf_kp soft_kps[CAP], fpga_kps[CAP];

/* The detector both ways; returns 0 when the keypoints agree, 1 when not,
 * -1 on an error. */
static int detect_both(unsigned f) {
  const osv_u32 ii = osv_u32_view(iidata, W + 1, H + 1, W + 1);
  osv_surf_params p;
  osv_surf_default_params(&p);
  int32_t ns = 0, nf = 0;
  if (osv_surf_detect_scratch_bytes(W, H, &p) > sizeof scratch) {
    printf("accel: scratch too small\n");
    return -1;
  }
  const uint32_t t0 = rt_cycles();
  if (osv_surf_fixed_detect(&ii, &p, soft_kps, CAP, &ns, scratch, sizeof scratch) != OSV_OK)
    return -1;
  const uint32_t t1 = rt_cycles();
  if (osv_surf_fixed_detect_layers(&ii, &p, fpga_kps, CAP, &nf, scratch, sizeof scratch, fpga_layer,
                                   NULL) != OSV_OK) {
    printf("accel: frame %u: the accelerator failed\n", f);
    return -1;
  }
  const uint32_t t2 = rt_cycles();
  const int same = ns == nf && !memcmp(soft_kps, fpga_kps, (size_t)ns * sizeof(osv_surf_kp));
  printf(
      "accel: frame %u keypoints %ld kphash %08lx same %d detect_cycles %lu "
      "accel_detect_cycles %lu\n",
      f, (long)nf, (unsigned long)fnv(fpga_kps, (size_t)nf * sizeof(osv_surf_kp)), same,
      (unsigned long)(t1 - t0), (unsigned long)(t2 - t1));
  return same ? 0 : 1;
}

/* The trace layer of L = 15 on the FPGA against osv_surf_fixed_hessian on
 * every 32nd sample row; returns the mismatches or -1. */
static int32_t trace_layer(unsigned f) {
  const int32_t L = 15;
  int32_t i0, i1, j0, j1;
  accel_range(H, 1, L, &i0, &i1);
  accel_range(W, 1, L, &j0, &j1);
  const accel_job job = {grey, W, H, W, L, 0, 1, hw, W};
  if (accel_run(&job) != ACCEL_STATUS_DONE) return -1;
  const osv_u32 ii = osv_u32_view(iidata, W + 1, H + 1, W + 1);
  int32_t bad = 0, n = 0;
  for (int32_t i = i0; i <= i1; i += 32) {
    for (int32_t j = j0; j <= j1; ++j, ++n) {
      int32_t det = 0, tr = 0;
      osv_surf_fixed_hessian(&ii, j, i, L, &det, &tr);
      if (hw[i * W + j] != tr) ++bad;
    }
  }
  printf("accel: frame %u trace L %ld samples %ld mismatches %ld\n", f, (long)L, (long)n,
         (long)bad);
  return bad;
}

int main(int argc, char **argv) {
  unsigned frames = 1;
  for (int k = 1; k < argc; ++k) {
    if (!strncmp(argv[k], "frames=", 7)) {
      frames = (unsigned)atoi(argv[k] + 7);
    } else if (!strchr(argv[k], '=')) {
      printf("accel: unknown argument '%s' (frames=N)\n", argv[k]);
      return 2;
    } /* key=value arguments of the organism (id=...) are not ours */
  }
  twi_init(100, 1);
  if (sensor_setup()) {
    printf("accel: no camera answers at 0x%02x\n", OV7670);
    return 1;
  }
  if (accel_init(IRQ_PIN)) {
    printf("accel: no accelerator on AMS3 (module.accel.enabled)\n");
    return 1;
  }
  ppi_pins_enable();
  int32_t mismatches = 0;
  /* the first capture applies the new mode; the frames after it count */
  for (unsigned f = 0; f <= frames; ++f) {
    if (ppi_capture_frame_with(frame, W, H, 0)) {
      printf("accel: capture %u failed, PPI_STATUS 0x%04x\n", f, ppi_status());
      return 1;
    }
    if (f == 0) continue;
    const uint8_t *yuyv = (const uint8_t *)frame;
    for (int32_t k = 0; k < W * H; ++k) grey[k] = yuyv[2 * k];
    const osv_u8 src = osv_u8_view(grey, W, H, W);
    const osv_u32 ii = osv_u32_view(iidata, W + 1, H + 1, W + 1);
    osv_surf_integral(&src, &ii);
    const int d = detect_both(f);
    const int32_t t = trace_layer(f);
    if (d < 0 || t < 0) return 1;
    mismatches += d + t;
  }
  printf("accel: done frames %u mismatches %ld\n", frames, (long)mismatches);
  return mismatches ? 1 : 0;
}
