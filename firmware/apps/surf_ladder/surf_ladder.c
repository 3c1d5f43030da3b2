/* surf_ladder: the SURF object recogniser of the thesis (Ch. 6) on the
 * simulated BF537, one build per step of the optimisation ladder
 * (docs/vision.md "SURF on the simulated BF537: the ladder"; traces/README.md).
 *
 * Bare metal (crt0.S, surf_ladder.ld), run as
 *   orgsim-run --environment operating --caches all surf_ladder_stepN.elf
 * The step is fixed at build time (SL_STEP and the SL_* switches below).
 *
 * Start-up ("train"): the object model, SURF keypoints and descriptors of
 * box.png, computed with the fixed-point pipeline (the feature library the
 * robot carries; trained once, not part of a frame's time). The float steps
 * use the same descriptors converted to float (Q14 / 16384).
 *
 * Per frame (sl_frames.c: windows of box_in_scene.png): the frame is copied
 * into the capture buffer and the data cache is flushed and invalidated over
 * all SDRAM in use (a new frame arrives by DMA, nothing of the last frame's
 * work is cached), then the stages run, each timed with the CYCLES counter:
 *   downscale   (half-resolution steps) 2x2 mean of the frame
 *   integral    integral image
 *   detect      Hessian responses, non-maximum suppression, interpolation
 *   orient      orientation of each keypoint
 *   describe    64-value descriptors
 *   match       model descriptors against the frame's (ratio test 0.75,
 *               equal Laplacian sign)
 *   ransac      homography (RANSAC + refit), projected box corners, checks
 * The object is recognised (ID 1) if the homography has at least
 * SL_MIN_INLIERS inliers and the projected corners form a sane quadrilateral.
 * Everything lives in SDRAM (cached), except in the data-flow steps
 * (SL_DATAFLOW): the frame's keypoints, descriptors, matches and RANSAC
 * points go to L1 data SRAM (the smallest bank they fit in, else SDRAM) and
 * the stack to the 4 KB scratchpad (linked with __sl_stack_in_scratch). The
 * results are the same; only the memory traffic differs.
 *
 * Output through OUTC, one record per line (parsed by `orgsim trace record`):
 *   sl setting KEY VALUE
 *   sl train cycles N keypoints K kphash H deschash H
 *   sl frame F stage NAME cycles N
 *   sl frame F digest keypoints K kphash H deschash H matches M inliers I
 *     id ID expect E corners X0 Y0 X1 Y1 X2 Y2 X3 Y3
 *   sl frame F total cycles N
 *   sl stack bytes N          (the stack's high-water mark)
 *   sl end
 * (hashes: FNV-1a over the keypoint structs / the descriptor bytes; corners
 * Q16 pixels, 0 when no homography). Exit status 0, or 1 on an error.
 * Step 6 (SL_WINDOWS) instead, per frame:
 *   sl frame F stage downscale|windows cycles N
 *   sl frame F.wK stage NAME cycles N   (each window K processed)
 *   sl frame F digest windows N tried T pixels P window K region R id ID
 *     expect E corners ...              (full-frame pixels)
 *   sl frame F.wK digest region R far 0|1 rect x X y Y w W h H count C
 *     cx_q8 X cy_q8 Y base_y B tried 0|1 [keypoints ... recognised ID
 *     corners ...]                      (window pixels)
 *   sl frame F total cycles N
 * and one "sl setting windows ..." line (osv_surf_pre_params).
 * Step 7 (SL_ACCEL): step 6 with the detector's Hessian response layers
 * (filter sizes up to ACCEL_MAX_FILTER) computed by the FPGA accelerator on
 * async bank 3 (rt/accel.h, docs/rtl.md), fed and drained by memory DMA;
 * the rest of the detector (non-maximum suppression, interpolation, the
 * larger filters) on the core (osv_surf_fixed_detect_layers): the same
 * keypoints, and one more "sl setting accel ..." line. */
#include <stdint.h>
#include <string.h>

#include "orgsim/vision/color.h"
#include "orgsim/vision/surf.h"
#include "sl_frames.h"

/* ---- build configuration ------------------------------------------------ */
#ifndef SL_STEP
#error "SL_STEP (1..6) must be defined"
#endif
/* float pipeline (steps 1, 2) or fixed point (3 ...) */
#ifndef SL_FLOAT
#define SL_FLOAT (SL_STEP <= 2)
#endif
/* data-flow optimisation: placement of the hot buffers in L1 (step 4 ...) */
#ifndef SL_DATAFLOW
#define SL_DATAFLOW (SL_STEP >= 4)
#endif
/* memory DMA of the image rows into L1 (the data-flow steps): the rows the
 * downscale and integral stages read come from SDRAM by MDMA stream 0 into
 * two L1 row buffers, the next chunk streaming in while the core works on
 * the last (the thesis' double buffering). Needs the platform's DMA
 * controller: these steps run on `orgsim run --firmware` (orgsim trace). */
#ifndef SL_DMA
#define SL_DMA SL_DATAFLOW
#endif
/* frame scaled down by 2 before SURF (step 5 ...) */
#ifndef SL_HALF
#define SL_HALF (SL_STEP >= 5)
#endif

/* Harris windows + resolution switching (step 6): 640 x 480 frames
 * (mkframes.py --vga), osv_surf_pre_windows on the half frame, SURF on the
 * windows, middle first (surf_pre.h; steps 1-5 are compiled unchanged) */
#ifndef SL_WINDOWS
#define SL_WINDOWS (SL_STEP >= 6)
#endif
#if SL_WINDOWS
#include "orgsim/vision/surf_pre.h"
#endif

/* FPGA offload of the Hessian response layers (step 7): needs the
 * platform's accelerator (module.accel.enabled, `orgsim trace` sets it) */
#ifndef SL_ACCEL
#define SL_ACCEL (SL_STEP >= 7)
#endif
#if SL_ACCEL
#include <orgsim/rt/accel.h>
/* the accelerator's interrupt: PF6 (module.accel.irq_pin's default) */
#define SL_ACCEL_IRQ_PIN 6
#endif

#ifndef SL_CFLAGS
#define SL_CFLAGS "?"
#endif

#define SL_CAP 512        /* keypoints kept per image */
#define SL_THRESHOLD 100  /* det(H) threshold (OpenCV's hessianThreshold scale) */
#define SL_MIN_INLIERS 10 /* OpenCV's feature-homography tutorial: MIN_MATCH_COUNT = 10 */
#define SL_MIN_AREA 400   /* projected object at least 20 x 20 pixels */

/* ---- console, cycle counter, cache --------------------------------------- */
static void out_ch(int c) { __asm__ volatile("OUTC %0;" ::"d"(c)); }
static void out_str(const char *s) {
  while (*s) out_ch(*s++);
}
static void out_u64(uint64_t v) {
  char buf[24];
  int n = 0;
  do {
    uint64_t q = v / 10u;
    buf[n++] = (char)('0' + (int)(v - q * 10u));
    v = q;
  } while (v);
  while (n) out_ch(buf[--n]);
}
static void out_int(int32_t v) {
  if (v < 0) {
    out_ch('-');
    out_u64((uint64_t)(-(int64_t)v));
  } else {
    out_u64((uint64_t)v);
  }
}
static void out_hex32(uint32_t v) {
  for (int k = 28; k >= 0; k -= 4) out_ch("0123456789abcdef"[(v >> k) & 15]);
}
static void out_kv(const char *k, int32_t v) {
  out_ch(' ');
  out_str(k);
  out_ch(' ');
  out_int(v);
}
static void out_kh(const char *k, uint32_t v) {
  out_ch(' ');
  out_str(k);
  out_ch(' ');
  out_hex32(v);
}
static void setting(const char *k, const char *v) {
  out_str("sl setting ");
  out_str(k);
  out_ch(' ');
  out_str(v);
  out_ch('\n');
}
static void setting_int(const char *k, int32_t v) {
  out_str("sl setting ");
  out_str(k);
  out_ch(' ');
  out_int(v);
  out_ch('\n');
}

static inline uint64_t sl_cycles(void) {
  uint32_t lo, hi;
  /* reading CYCLES latches CYCLES2 */
  __asm__ volatile("%0 = CYCLES; %1 = CYCLES2;" : "=d"(lo), "=d"(hi));
  return ((uint64_t)hi << 32) | lo;
}

static void flush_invalidate(uintptr_t lo, uintptr_t hi) {
  lo &= ~(uintptr_t)31;
  for (uintptr_t a = lo; a < hi; a += 32) __asm__ volatile("FLUSHINV [%0];" ::"a"(a) : "memory");
  __asm__ volatile("SSYNC;" ::: "memory");
}

static uint32_t fnv(uint32_t h, const void *p, size_t n) {
  const uint8_t *s = (const uint8_t *)p;
  for (size_t i = 0; i < n; ++i) h = (h ^ s[i]) * 16777619u;
  return h;
}
#define FNV0 2166136261u

/* ---- memory --------------------------------------------------------------- */
extern uint8_t _heap_start[], _heap_end[];
extern uint8_t _l1_a_start[], _l1_a_end[], _l1_b_start[], _l1_b_end[];

typedef struct {
  uintptr_t base, cur, end;
} region;

static region sdram, l1a, l1b;
static int out_of_memory;

static void *take(region *r, size_t n) {
  n = (n + 31u) & ~(size_t)31u;
  if (r->end - r->cur < n) {
    out_of_memory = 1;
    return NULL;
  }
  void *p = (void *)r->cur;
  r->cur += n;
  return p;
}

/* Data-flow steps: a buffer of n bytes in L1 data SRAM (the smallest bank
 * it fits in) when it fits, else the SDRAM buffer given. The L1 regions
 * are reset per frame. */
static void *place(size_t n, void *sdram_buffer) {
#if SL_DATAFLOW
  n = (n + 31u) & ~(size_t)31u;
  region *best = NULL;
  region *banks[2] = {&l1a, &l1b};
  for (int k = 0; k < 2; ++k)
    if (banks[k]->end - banks[k]->cur >= n &&
        (!best || banks[k]->end - banks[k]->cur < best->end - best->cur))
      best = banks[k];
  if (best) return take(best, n);
#else
  (void)n;
#endif
  return sdram_buffer;
}

/* ---- image rows by memory DMA (SL_DMA) ----------------------------------- */
#if SL_DMA
#include <orgsim/bf537.h>
#include <orgsim/rt/cache.h>
#include <orgsim/rt/dma.h>

/* One chunk: as many whole rows as fit (8 of a 320-pixel row, 4 of a
 * 640-pixel one); two buffers. */
#define SL_CHUNK_BYTES 2560
static uint8_t *row_buf[2]; /* L1 data SRAM, reserved once in setup() */

typedef struct {
  const uint8_t *next;         /* first row of the next chunk to fetch */
  int32_t width, stride, rows; /* the view */
  int32_t chunk_rows, fetched; /* rows per chunk, rows fetched or in flight */
  int32_t in_buf[2];           /* rows each buffer holds or receives */
  int cur;                     /* the buffer the transfer in flight fills */
} sl_rows;

/* Starts the transfer of the next chunk into row_buf[s->cur]: 2D on both
 * channels of MDMA stream 0, the widest word size the view's alignment
 * allows (32-bit for whole frames), the source's Y_MODIFY skipping to the
 * next row, the destination contiguous. */
static void rows_fetch(sl_rows *s) {
  const int32_t n = s->rows - s->fetched < s->chunk_rows ? s->rows - s->fetched : s->chunk_rows;
  const uintptr_t align = (uintptr_t)s->next | (uintptr_t)s->stride | (uintptr_t)s->width;
  const int32_t ws = (align & 3) == 0 ? 4 : (align & 1) == 0 ? 2 : 1;
  const uint16_t wd = ws == 4 ? WDSIZE_32 : ws == 2 ? WDSIZE_16 : WDSIZE_8;
  const uint16_t x = (uint16_t)(s->width / ws);
  dma_clear_irq(DMA_CH_MDMA_D0, DMA_DONE | DMA_ERR);
  dma_clear_irq(DMA_CH_MDMA_S0, DMA_DONE | DMA_ERR);
  dma_start(DMA_CH_MDMA_D0, row_buf[s->cur], (uint16_t)(WNR | wd | DMA2D | DI_EN), x, (int16_t)ws,
            (uint16_t)n, (int16_t)ws);
  dma_start(DMA_CH_MDMA_S0, s->next, (uint16_t)(wd | DMA2D), x, (int16_t)ws, (uint16_t)n,
            (int16_t)(s->stride - s->width + ws));
  s->in_buf[s->cur] = n;
  s->next += (ptrdiff_t)n * s->stride;
  s->fetched += n;
}

/* Streams the rows of `v` in chunks of a multiple of `multiple` rows. The
 * view's lines are written back from the data cache first (the DMA reads
 * SDRAM, not the cache). */
static void rows_start(sl_rows *s, const osv_u8 *v, int32_t multiple) {
  if (v->stride == v->width) {
    rt_dcache_flush(v->data, (size_t)v->width * (size_t)v->height);
  } else {
    for (int32_t y = 0; y < v->height; ++y) rt_dcache_flush(osv_u8_row(*v, y), (size_t)v->width);
  }
  s->next = v->data;
  s->width = v->width;
  s->stride = v->stride;
  s->rows = v->height;
  s->chunk_rows = SL_CHUNK_BYTES / v->width / multiple * multiple;
  s->fetched = 0;
  s->cur = 0;
  rows_fetch(s);
}

/* Waits for the chunk in flight, starts the next one into the other
 * buffer, and returns the one that arrived with its row count in *n (NULL
 * on a DMA error). */
static const uint8_t *rows_next(sl_rows *s, int32_t *n) {
  if (mdma_wait(0)) return NULL;
  const uint8_t *ready = row_buf[s->cur];
  *n = s->in_buf[s->cur];
  s->cur ^= 1;
  if (s->fetched < s->rows) rows_fetch(s);
  return ready;
}
#endif

/* The integral image (osv_surf_integral's arithmetic), with SL_DMA from
 * rows streamed into L1. */
static int sl_integral(const osv_u8 *src, const osv_u32 *ii) {
#if SL_DMA
  const int32_t w = src->width, h = src->height;
  if (w > SL_CHUNK_BYTES || ii->width != w + 1 || ii->height != h + 1) return OSV_ERR_SIZE;
  sl_rows s;
  rows_start(&s, src, 1);
  memset(ii->data, 0, (size_t)ii->width * sizeof(uint32_t));
  for (int32_t y = 0; y < h;) {
    int32_t n = 0;
    const uint8_t *chunk = rows_next(&s, &n);
    if (!chunk) return OSV_ERR_ARG;
    for (int32_t k = 0; k < n; ++k, ++y) {
      const uint8_t *row = chunk + (ptrdiff_t)k * w;
      const uint32_t *up = ii->data + (ptrdiff_t)y * ii->stride;
      uint32_t *d = ii->data + (ptrdiff_t)(y + 1) * ii->stride;
      uint32_t sum = 0;
      d[0] = 0;
      for (int32_t x = 0; x < w; ++x) {
        sum += row[x];
        d[x + 1] = up[x + 1] + sum;
      }
    }
  }
  return OSV_OK;
#else
  return osv_surf_integral(src, ii);
#endif
}

/* 2x2 mean downscale (osv_downscale2_grey), with SL_DMA from pairs of
 * rows streamed into L1. */
__attribute__((unused)) static int sl_downscale(const osv_u8 *src, const osv_u8 *dst) {
#if SL_DMA
  if (src->width > SL_CHUNK_BYTES / 2 || (src->height & 1)) return OSV_ERR_SIZE;
  sl_rows s;
  rows_start(&s, src, 2);
  for (int32_t y = 0; y < dst->height;) {
    int32_t n = 0;
    const uint8_t *chunk = rows_next(&s, &n);
    if (!chunk) return OSV_ERR_ARG;
    const osv_u8 rows = osv_u8_view((uint8_t *)chunk, src->width, n, src->width);
    const osv_u8 half = osv_u8_window(*dst, 0, y, dst->width, n / 2, 1);
    const int rc = osv_downscale2_grey(&rows, &half);
    if (rc != OSV_OK) return rc;
    y += n / 2;
  }
  return OSV_OK;
#else
  return osv_downscale2_grey(src, dst);
#endif
}

/* ---- the recogniser ----------------------------------------------------- */
#if SL_FLOAT
typedef float desc_t;
#else
typedef int16_t desc_t;
#endif

typedef struct {
  osv_surf_kp *kps;
  desc_t *desc;
  int32_t n;
} features;

enum {
  ST_DOWNSCALE,
  ST_INTEGRAL,
  ST_DETECT,
  ST_ORIENT,
  ST_DESCRIBE,
  ST_MATCH,
  ST_RANSAC,
  ST_COUNT
};
static const char *const kStageName[ST_COUNT] = {"downscale", "integral", "detect", "orient",
                                                 "describe",  "match",    "ransac"};

typedef struct {
  uint64_t cycles[ST_COUNT];
  int ran[ST_COUNT];
  uint64_t total;
  int32_t keypoints, matches, inliers, id;
  uint32_t kphash, deschash;
  osv_pt corners[4];
} frame_result;

static osv_surf_params params;
static features model;

/* Work buffers of a frame, allocated once for the largest frame. */
static struct {
  uint8_t *capture; /* the frame as the camera DMA leaves it */
  uint8_t *half;    /* half-resolution copy */
  uint32_t *ii;
  void *detect_scratch;
  size_t detect_bytes;
  osv_surf_kp *kps;
  desc_t *desc;
  osv_match *matches;
  osv_pt *src, *dst;
  uint8_t *inliers;
} wk;

static uint64_t t_mark;
static void stage_begin(void) { t_mark = sl_cycles(); }
#if !SL_WINDOWS
static void stage_end(frame_result *r, int st) {
  uint64_t t = sl_cycles();
  r->cycles[st] += t - t_mark;
  r->ran[st] = 1;
}
#endif

#if !SL_WINDOWS
static int recognise(const sl_image *img, frame_result *r) {
  memset(r, 0, sizeof *r);
  int32_t w = img->width, h = img->height;
  memcpy(wk.capture, img->pix, (size_t)w * (size_t)h);
  flush_invalidate(sdram.base, sdram.cur);
  const uint64_t t0 = sl_cycles();

  l1a.cur = l1a.base;
  l1b.cur = l1b.base;
  osv_surf_kp *kps = (osv_surf_kp *)place(SL_CAP * sizeof(osv_surf_kp), wk.kps);

  osv_u8 src = osv_u8_view(wk.capture, w, h, w);
#if SL_HALF
  stage_begin();
  osv_u8 half = osv_u8_view(wk.half, w / 2, h / 2, w / 2);
  if (sl_downscale(&src, &half) != OSV_OK) return 1;
  src = half;
  w /= 2;
  h /= 2;
  stage_end(r, ST_DOWNSCALE);
#endif

  stage_begin();
  osv_u32 ii = osv_u32_view(wk.ii, w + 1, h + 1, w + 1);
  if (sl_integral(&src, &ii) != OSV_OK) return 1;
  stage_end(r, ST_INTEGRAL);

  int32_t n = 0;
  stage_begin();
#if SL_FLOAT
  int rc = osv_surf_float_detect(&ii, &params, kps, SL_CAP, &n, wk.detect_scratch, wk.detect_bytes);
#else
  int rc = osv_surf_fixed_detect(&ii, &params, kps, SL_CAP, &n, wk.detect_scratch, wk.detect_bytes);
#endif
  if (rc != OSV_OK) return 1;
  stage_end(r, ST_DETECT);

  stage_begin();
#if SL_FLOAT
  rc = osv_surf_float_orientation(&ii, kps, n);
#else
  rc = osv_surf_fixed_orientation(&ii, kps, n);
#endif
  if (rc != OSV_OK) return 1;
  stage_end(r, ST_ORIENT);

  desc_t *desc = (desc_t *)place((size_t)n * OSV_SURF_DESC * sizeof(desc_t), wk.desc);
  stage_begin();
#if SL_FLOAT
  rc = osv_surf_float_descriptors(&ii, kps, n, desc);
#else
  rc = osv_surf_fixed_descriptors(&ii, kps, n, desc);
#endif
  if (rc != OSV_OK) return 1;
  stage_end(r, ST_DESCRIBE);

  /* the model's keypoints are the queries: one match per model feature */
  const osv_match_params mp = {49152, 1}; /* ratio 0.75 (Lowe), equal Laplacian sign */
  int32_t nm = 0;
  osv_match *matches = (osv_match *)place((size_t)model.n * sizeof(osv_match), wk.matches);
  stage_begin();
#if SL_FLOAT
  rc = osv_surf_match_float(model.desc, model.kps, model.n, desc, kps, n, &mp, matches, model.n,
                            &nm);
#else
  rc = osv_surf_match_fixed(model.desc, model.kps, model.n, desc, kps, n, &mp, matches, model.n,
                            &nm);
#endif
  if (rc != OSV_OK) return 1;
  stage_end(r, ST_MATCH);

  stage_begin();
  int32_t ni = 0;
  int found = 0;
  osv_pt q[4];
  memset(q, 0, sizeof q);
  if (nm >= 4) {
    osv_pt *srcp = (osv_pt *)place((size_t)nm * sizeof(osv_pt), wk.src);
    osv_pt *dstp = (osv_pt *)place((size_t)nm * sizeof(osv_pt), wk.dst);
    uint8_t *inl = (uint8_t *)place((size_t)nm, wk.inliers);
    for (int32_t k = 0; k < nm; ++k) {
      const osv_surf_kp *a = &model.kps[matches[k].query], *b = &kps[matches[k].train];
      srcp[k].x_q16 = a->x_q16;
      srcp[k].y_q16 = a->y_q16;
      dstp[k].x_q16 = b->x_q16;
      dstp[k].y_q16 = b->y_q16;
    }
    const osv_ransac_params rp = {500, 50, 3 << 16, 12345};
    const osv_pt c[4] = {{0, 0},
                         {sl_model.width << 16, 0},
                         {sl_model.width << 16, sl_model.height << 16},
                         {0, sl_model.height << 16}};
#if SL_FLOAT
    float H[9];
    if (osv_homography_ransac_float(srcp, dstp, nm, &rp, H, inl, &ni) == OSV_OK) {
      found = 1;
      for (int k = 0; k < 4; ++k)
        if (osv_homography_float_project(H, c[k], &q[k]) != OSV_OK) found = 0;
    }
#else
    osv_homography_fixed H;
    if (osv_homography_ransac_fixed(srcp, dstp, nm, &rp, &H, inl, &ni) == OSV_OK) {
      found = 1;
      for (int k = 0; k < 4; ++k)
        if (osv_homography_fixed_project(&H, c[k], &q[k]) != OSV_OK) found = 0;
    }
#endif
    if (!found) memset(q, 0, sizeof q);
  }
  r->id = found && ni >= SL_MIN_INLIERS && osv_quad_is_sane(q, SL_MIN_AREA) ? 1 : 0;
  stage_end(r, ST_RANSAC);
  r->total = sl_cycles() - t0;

  r->keypoints = n;
  r->matches = nm;
  r->inliers = ni;
  r->kphash = fnv(FNV0, kps, (size_t)n * sizeof(osv_surf_kp));
  r->deschash = fnv(FNV0, desc, (size_t)n * OSV_SURF_DESC * sizeof(desc_t));
  memcpy(r->corners, q, sizeof q);
  return 0;
}
#endif

#if SL_ACCEL
/* ---- step 7: response layers on the FPGA --------------------------------- */
typedef struct {
  const osv_u8 *src; /* the image the integral image was made from */
} sl_accel_ctx;

/* osv_surf_layer_fn: the layer on the accelerator when the block takes it
 * (filter size, width), else 0: the detector computes it. */
static int sl_accel_layer(void *ctx, const osv_u32 *ii, int32_t L, int32_t step, int32_t i0,
                          int32_t i1, int32_t j0, int32_t j1, int32_t *layer, int32_t cols) {
  (void)ii;
  (void)i0;
  (void)i1;
  (void)j0;
  (void)j1;
  const osv_u8 *src = ((const sl_accel_ctx *)ctx)->src;
  if (L > ACCEL_MAX_FILTER || src->width > ACCEL_MAX_WIDTH) return 0;
  int32_t lg = 0;
  while ((1 << lg) < step) ++lg;
  const accel_job job = {src->data, src->width, src->height, src->stride, L, lg, 0, layer, cols};
  const int st = accel_run(&job);
  if (st != ACCEL_STATUS_DONE) {
    out_str("sl error accel");
    out_kv("status", st);
    out_kv("filter", L);
    out_ch('\n');
    return -1;
  }
  return 1;
}
#endif

#if SL_WINDOWS
/* ---- step 6: Harris windows + resolution switching ------------------------
 * Per frame (640 x 480): downscale (osv_downscale2_grey to 320 x 240),
 * windows (osv_surf_pre_windows: Harris on the half frame's bottom part,
 * per-region centroids, far windows cut from the full frame, near ones from
 * the half frame), then the fixed-point recogniser of steps 4-5 on each
 * window in the order middle, left, right until one recognises the box
 * (what osv_recognise_with_windows does, here with every stage timed). */
#if SL_FLOAT || !SL_DATAFLOW
#error "step 6 is fixed point with the data-flow placement"
#endif
static osv_surf_pre_params pre;
static void *pre_scratch;
static size_t pre_bytes;

typedef struct {
  uint64_t cycles[ST_COUNT];
  int ran[ST_COUNT];
  int32_t keypoints, matches, inliers, id;
  uint32_t kphash, deschash;
  osv_pt corners[4]; /* window pixels, Q16 */
} window_result;

typedef struct {
  uint64_t downscale, windows, total;
  osv_surf_window win[3];
  int32_t nwin, tried, window, region, pixels, id;
  osv_pt corners[4]; /* full-frame pixels, Q16 */
  window_result w[3];
} vga_result;

static void wstage_end(window_result *r, int st) {
  uint64_t t = sl_cycles();
  r->cycles[st] += t - t_mark;
  r->ran[st] = 1;
}

/* recognise()'s stages (fixed point, data-flow placement) on a view. */
static int recognise_window(const osv_u8 *src, window_result *r) {
  memset(r, 0, sizeof *r);
  const int32_t w = src->width, h = src->height;
  l1a.cur = l1a.base;
  l1b.cur = l1b.base;
  osv_surf_kp *kps = (osv_surf_kp *)place(SL_CAP * sizeof(osv_surf_kp), wk.kps);

  stage_begin();
  osv_u32 ii = osv_u32_view(wk.ii, w + 1, h + 1, w + 1);
  if (sl_integral(src, &ii) != OSV_OK) return 1;
  wstage_end(r, ST_INTEGRAL);

  int32_t n = 0;
  stage_begin();
#if SL_ACCEL
  sl_accel_ctx actx = {src};
  if (osv_surf_fixed_detect_layers(&ii, &params, kps, SL_CAP, &n, wk.detect_scratch,
                                   wk.detect_bytes, sl_accel_layer, &actx) != OSV_OK)
    return 1;
#else
  if (osv_surf_fixed_detect(&ii, &params, kps, SL_CAP, &n, wk.detect_scratch, wk.detect_bytes) !=
      OSV_OK)
    return 1;
#endif
  wstage_end(r, ST_DETECT);

  stage_begin();
  if (osv_surf_fixed_orientation(&ii, kps, n) != OSV_OK) return 1;
  wstage_end(r, ST_ORIENT);

  desc_t *desc = (desc_t *)place((size_t)n * OSV_SURF_DESC * sizeof(desc_t), wk.desc);
  stage_begin();
  if (osv_surf_fixed_descriptors(&ii, kps, n, desc) != OSV_OK) return 1;
  wstage_end(r, ST_DESCRIBE);

  const osv_match_params mp = {49152, 1}; /* ratio 0.75 (Lowe), equal Laplacian sign */
  int32_t nm = 0;
  osv_match *matches = (osv_match *)place((size_t)model.n * sizeof(osv_match), wk.matches);
  stage_begin();
  if (osv_surf_match_fixed(model.desc, model.kps, model.n, desc, kps, n, &mp, matches, model.n,
                           &nm) != OSV_OK)
    return 1;
  wstage_end(r, ST_MATCH);

  stage_begin();
  int32_t ni = 0;
  int found = 0;
  osv_pt q[4];
  memset(q, 0, sizeof q);
  if (nm >= 4) {
    osv_pt *srcp = (osv_pt *)place((size_t)nm * sizeof(osv_pt), wk.src);
    osv_pt *dstp = (osv_pt *)place((size_t)nm * sizeof(osv_pt), wk.dst);
    uint8_t *inl = (uint8_t *)place((size_t)nm, wk.inliers);
    for (int32_t k = 0; k < nm; ++k) {
      const osv_surf_kp *a = &model.kps[matches[k].query], *b = &kps[matches[k].train];
      srcp[k].x_q16 = a->x_q16;
      srcp[k].y_q16 = a->y_q16;
      dstp[k].x_q16 = b->x_q16;
      dstp[k].y_q16 = b->y_q16;
    }
    const osv_ransac_params rp = {500, 50, 3 << 16, 12345};
    const osv_pt c[4] = {{0, 0},
                         {sl_model.width << 16, 0},
                         {sl_model.width << 16, sl_model.height << 16},
                         {0, sl_model.height << 16}};
    osv_homography_fixed H;
    if (osv_homography_ransac_fixed(srcp, dstp, nm, &rp, &H, inl, &ni) == OSV_OK) {
      found = 1;
      for (int k = 0; k < 4; ++k)
        if (osv_homography_fixed_project(&H, c[k], &q[k]) != OSV_OK) found = 0;
    }
    if (!found) memset(q, 0, sizeof q);
  }
  r->id = found && ni >= SL_MIN_INLIERS && osv_quad_is_sane(q, SL_MIN_AREA) ? 1 : 0;
  wstage_end(r, ST_RANSAC);

  r->keypoints = n;
  r->matches = nm;
  r->inliers = ni;
  r->kphash = fnv(FNV0, kps, (size_t)n * sizeof(osv_surf_kp));
  r->deschash = fnv(FNV0, desc, (size_t)n * OSV_SURF_DESC * sizeof(desc_t));
  memcpy(r->corners, q, sizeof q);
  return 0;
}

static int recognise_vga(const sl_image *img, vga_result *r) {
  memset(r, 0, sizeof *r);
  r->window = r->region = -1;
  const int32_t w = img->width, h = img->height;
  memcpy(wk.capture, img->pix, (size_t)w * (size_t)h);
  flush_invalidate(sdram.base, sdram.cur);
  const uint64_t t0 = sl_cycles();

  osv_u8 full = osv_u8_view(wk.capture, w, h, w);
  osv_u8 half = osv_u8_view(wk.half, w / 2, h / 2, w / 2);
  if (sl_downscale(&full, &half) != OSV_OK) return 1;
  const uint64_t t1 = sl_cycles();
  r->downscale = t1 - t0;

  if (osv_surf_pre_windows(&full, &half, &pre, r->win, &r->nwin, pre_scratch, pre_bytes) != OSV_OK)
    return 1;
  r->windows = sl_cycles() - t1;

  for (int32_t i = 0; i < r->nwin; ++i) {
    const osv_surf_window *win = &r->win[i];
    osv_u8 v = osv_surf_window_view(&full, &half, win);
    if (recognise_window(&v, &r->w[i])) return 1;
    r->tried++;
    r->pixels += win->rect.w * win->rect.h;
    if (r->w[i].id) {
      r->window = i;
      r->region = win->region;
      r->id = r->w[i].id;
      for (int k = 0; k < 4; ++k) {
        int32_t x = r->w[i].corners[k].x_q16 + (win->rect.x << 16);
        int32_t y = r->w[i].corners[k].y_q16 + (win->rect.y << 16);
        /* half-frame pixel centre c is full-frame 2c + 1/2 */
        r->corners[k].x_q16 = win->scale == 2 ? 2 * x + 32768 : x;
        r->corners[k].y_q16 = win->scale == 2 ? 2 * y + 32768 : y;
      }
      break;
    }
  }
  r->total = sl_cycles() - t0;
  return 0;
}

static void out_corners(const osv_pt *c) {
  out_str(" corners");
  for (int k = 0; k < 4; ++k) {
    out_ch(' ');
    out_int(c[k].x_q16);
    out_ch(' ');
    out_int(c[k].y_q16);
  }
}

static void out_stage(int32_t f, int32_t win, const char *name, uint64_t cycles) {
  out_str("sl frame ");
  out_int(f);
  if (win >= 0) {
    out_str(".w");
    out_int(win);
  }
  out_str(" stage ");
  out_str(name);
  out_str(" cycles ");
  out_u64(cycles);
  out_ch('\n');
}

static void report_vga(int32_t f, const vga_result *r) {
  out_stage(f, -1, "downscale", r->downscale);
  out_stage(f, -1, "windows", r->windows);
  for (int32_t i = 0; i < r->tried; ++i)
    for (int st = 0; st < ST_COUNT; ++st)
      if (r->w[i].ran[st]) out_stage(f, i, kStageName[st], r->w[i].cycles[st]);
  out_str("sl frame ");
  out_int(f);
  out_str(" digest");
  out_kv("windows", r->nwin);
  out_kv("tried", r->tried);
  out_kv("pixels", r->pixels);
  out_kv("window", r->window);
  out_kv("region", r->region);
  out_kv("id", r->id);
  out_kv("expect", sl_frames[f].expect);
  out_corners(r->corners);
  out_ch('\n');
  for (int32_t i = 0; i < r->nwin; ++i) {
    const osv_surf_window *win = &r->win[i];
    const window_result *wr = &r->w[i];
    out_str("sl frame ");
    out_int(f);
    out_str(".w");
    out_int(i);
    out_str(" digest");
    out_kv("region", win->region);
    out_kv("far", win->far);
    out_str(" rect");
    out_kv("x", win->rect.x);
    out_kv("y", win->rect.y);
    out_kv("w", win->rect.w);
    out_kv("h", win->rect.h);
    out_kv("count", win->count);
    out_kv("cx_q8", win->cx_q8);
    out_kv("cy_q8", win->cy_q8);
    out_kv("base_y", win->base_y);
    out_kv("tried", i < r->tried);
    if (i < r->tried) {
      out_kv("keypoints", wr->keypoints);
      out_kh("kphash", wr->kphash);
      out_kh("deschash", wr->deschash);
      out_kv("matches", wr->matches);
      out_kv("inliers", wr->inliers);
      out_kv("recognised", wr->id);
      out_corners(wr->corners);
    }
    out_ch('\n');
  }
  out_str("sl frame ");
  out_int(f);
  out_str(" total cycles ");
  out_u64(r->total);
  out_ch('\n');
}
#endif

/* The object model: fixed-point SURF of box.png, once at start-up. The
 * training scratch is released afterwards. */
static int train(void) {
  const int32_t w = sl_model.width, h = sl_model.height;
  model.kps = (osv_surf_kp *)take(&sdram, SL_CAP * sizeof(osv_surf_kp));
  model.desc = (desc_t *)take(&sdram, (size_t)SL_CAP * OSV_SURF_DESC * sizeof(desc_t));
  const uintptr_t mark = sdram.cur;
#if SL_FLOAT
  int16_t *dq = (int16_t *)take(&sdram, (size_t)SL_CAP * OSV_SURF_DESC * sizeof(int16_t));
#else
  int16_t *dq = model.desc;
#endif
  const size_t need = osv_surf_scratch_bytes(w, h, &params);
  void *scratch = take(&sdram, need);
  if (out_of_memory) return 1;
  osv_u8 src = osv_u8_view((void *)sl_model.pix, w, h, w);
  int32_t n = 0;
  const uint64_t t0 = sl_cycles();
  if (osv_surf_fixed(&src, &params, model.kps, SL_CAP, &n, dq, scratch, need) != OSV_OK) return 1;
  const uint64_t t1 = sl_cycles();
#if SL_FLOAT
  for (int32_t i = 0; i < n * OSV_SURF_DESC; ++i) model.desc[i] = (float)dq[i] * (1.0f / 16384.0f);
#endif
  sdram.cur = mark;
  model.n = n;
  out_str("sl train cycles ");
  out_u64(t1 - t0);
  out_kv("keypoints", n);
  out_kh("kphash", fnv(FNV0, model.kps, (size_t)n * sizeof(osv_surf_kp)));
  out_kh("deschash", fnv(FNV0, dq, (size_t)n * OSV_SURF_DESC * sizeof(int16_t)));
  out_ch('\n');
  return 0;
}

static int setup(void) {
  sdram.base = sdram.cur = (uintptr_t)_heap_start;
  sdram.end = (uintptr_t)_heap_end;
  l1a.base = l1a.cur = (uintptr_t)_l1_a_start;
  l1a.end = (uintptr_t)_l1_a_end;
  l1b.base = l1b.cur = (uintptr_t)_l1_b_start;
  l1b.end = (uintptr_t)_l1_b_end;
#if SL_DMA
  /* the row buffers below what place() hands out per frame */
  row_buf[0] = (uint8_t *)take(&l1b, SL_CHUNK_BYTES);
  row_buf[1] = (uint8_t *)take(&l1b, SL_CHUNK_BYTES);
  l1b.base = l1b.cur;
#endif

  osv_surf_default_params(&params);
  params.threshold = SL_THRESHOLD;
#if SL_ACCEL
  if (accel_init(SL_ACCEL_IRQ_PIN)) {
    out_str("sl error no accelerator on AMS3 (module.accel.enabled)\n");
    return 1;
  }
#endif

  int32_t mw = 0, mh = 0;
  for (int32_t f = 0; f < sl_nframes; ++f) {
    if (sl_frames[f].width > mw) mw = sl_frames[f].width;
    if (sl_frames[f].height > mh) mh = sl_frames[f].height;
  }
#if SL_WINDOWS
  /* SURF runs on the windows (at most win_w x win_h) */
  osv_surf_pre_default_params(&pre);
  int32_t sw = pre.win_w, sh = pre.win_h;
  pre_bytes = osv_surf_pre_scratch_bytes(mw / 2, mh / 2, &pre);
  pre_scratch = take(&sdram, pre_bytes);
#else
  int32_t sw = SL_HALF ? mw / 2 : mw, sh = SL_HALF ? mh / 2 : mh;
#endif
  wk.capture = (uint8_t *)take(&sdram, (size_t)mw * mh);
  wk.half = (uint8_t *)take(&sdram, (size_t)(mw / 2) * (mh / 2));
  wk.ii = (uint32_t *)take(&sdram, (size_t)(sw + 1) * (sh + 1) * sizeof(uint32_t));
  wk.detect_bytes = osv_surf_detect_scratch_bytes(sw, sh, &params);
  wk.detect_scratch = take(&sdram, wk.detect_bytes);
  wk.kps = (osv_surf_kp *)take(&sdram, SL_CAP * sizeof(osv_surf_kp));
  wk.desc = (desc_t *)take(&sdram, (size_t)SL_CAP * OSV_SURF_DESC * sizeof(desc_t));
  wk.matches = (osv_match *)take(&sdram, SL_CAP * sizeof(osv_match));
  wk.src = (osv_pt *)take(&sdram, SL_CAP * sizeof(osv_pt));
  wk.dst = (osv_pt *)take(&sdram, SL_CAP * sizeof(osv_pt));
  wk.inliers = (uint8_t *)take(&sdram, SL_CAP);
  return out_of_memory;
}

/* Stack high-water mark: the stack area below the caller's frame is
 * painted at start-up and scanned at the end. */
extern uint8_t _sl_stack_top[];
#define SL_PAINT 0x5a5a5a5au
static uint32_t *stack_low;
static uint32_t *stack_mark;

static void __attribute__((noinline)) paint_stack(void) {
  uint32_t here;
  stack_mark = (uint32_t *)(((uintptr_t)&here - 256u) & ~(uintptr_t)3u);
  /* the scratchpad stack: all of it but the command line's 256 bytes */
  stack_low = (uintptr_t)_sl_stack_top == 0xFFB01000u
                  ? (uint32_t *)0xFFB00100u
                  : (uint32_t *)((uintptr_t)_sl_stack_top - 0x10000u);
  for (uint32_t *p = stack_low; p < stack_mark; ++p) *p = SL_PAINT;
}

static size_t stack_peak(void) {
  uint32_t *p = stack_low;
  while (p < stack_mark && *p == SL_PAINT) ++p;
  return (size_t)((uintptr_t)_sl_stack_top - (uintptr_t)p);
}

int sl_main(void) {
  paint_stack();
  out_str("sl begin\n");
  setting_int("step", SL_STEP);
  setting("arithmetic", SL_FLOAT ? "float" : "fixed");
  setting("dataflow", SL_DATAFLOW ? "on" : "off");
  setting("row_dma", SL_DMA ? "mdma0 double-buffered rows into L1" : "off");
#if SL_WINDOWS
  setting("resolution", "switched");
#else
  setting("resolution", SL_HALF ? "half" : "full");
#endif
  setting_int("threshold", SL_THRESHOLD);
  setting_int("min_inliers", SL_MIN_INLIERS);
  setting("compiler", "gcc " __VERSION__);
  setting("cflags", SL_CFLAGS);
#if SL_ACCEL
  out_str("sl setting accel fpga hessian layers L<=");
  out_int(ACCEL_MAX_FILTER);
  out_str(" width<=");
  out_int(ACCEL_MAX_WIDTH);
  out_str(" ams3 mdma0 in mdma1 out irq PF");
  out_int(SL_ACCEL_IRQ_PIN);
  out_ch('\n');
#endif
  for (int32_t f = 0; f < sl_nframes; ++f) {
    out_str("sl setting frame");
    out_int(f);
    out_ch(' ');
    out_str(sl_frames[f].name);
    out_ch(' ');
    out_int(sl_frames[f].width);
    out_ch('x');
    out_int(sl_frames[f].height);
    out_ch('\n');
  }
  out_str("sl setting model ");
  out_str(sl_model.name);
  out_ch(' ');
  out_int(sl_model.width);
  out_ch('x');
  out_int(sl_model.height);
  out_ch('\n');
  setting("stack", (uintptr_t)_sl_stack_top == 0xFFB01000u ? "scratchpad" : "sdram");
  if (setup()) {
    out_str("sl error setup\n");
    return 1;
  }
#if SL_WINDOWS
  out_str("sl setting windows");
  out_kv("top_q8", pre.top_q8);
  out_kv("mid_x0_q8", pre.mid_x0_q8);
  out_kv("mid_x1_q8", pre.mid_x1_q8);
  out_kv("harris_block", pre.harris_block);
  out_kv("harris_k_q16", pre.harris_k_q16);
  out_kv("harris_shift", pre.harris_shift);
  out_kv("harris_threshold", pre.harris_threshold);
  out_kv("max_features", pre.max_features);
  out_kv("min_features", pre.min_features);
  out_kv("far_rows", pre.far_rows);
  out_kv("win_w", pre.win_w);
  out_kv("win_h", pre.win_h);
  out_ch('\n');
#endif
  if (train()) {
    out_str("sl error train\n");
    return 1;
  }
#if SL_WINDOWS
  for (int32_t f = 0; f < sl_nframes; ++f) {
    static vga_result vr;
    if (recognise_vga(&sl_frames[f], &vr)) {
      out_str("sl error frame\n");
      return 1;
    }
    report_vga(f, &vr);
  }
#else
  for (int32_t f = 0; f < sl_nframes; ++f) {
    frame_result r;
    if (recognise(&sl_frames[f], &r)) {
      out_str("sl error frame\n");
      return 1;
    }
    for (int st = 0; st < ST_COUNT; ++st) {
      if (!r.ran[st]) continue;
      out_str("sl frame ");
      out_int(f);
      out_str(" stage ");
      out_str(kStageName[st]);
      out_str(" cycles ");
      out_u64(r.cycles[st]);
      out_ch('\n');
    }
    out_str("sl frame ");
    out_int(f);
    out_str(" digest");
    out_kv("keypoints", r.keypoints);
    out_kh("kphash", r.kphash);
    out_kh("deschash", r.deschash);
    out_kv("matches", r.matches);
    out_kv("inliers", r.inliers);
    out_kv("id", r.id);
    out_kv("expect", sl_frames[f].expect);
    out_str(" corners");
    for (int k = 0; k < 4; ++k) {
      out_ch(' ');
      out_int(r.corners[k].x_q16);
      out_ch(' ');
      out_int(r.corners[k].y_q16);
    }
    out_ch('\n');
    out_str("sl frame ");
    out_int(f);
    out_str(" total cycles ");
    out_u64(r.total);
    out_ch('\n');
  }
#endif
  const size_t peak = stack_peak();
  if (peak + 256u >= (size_t)((uintptr_t)_sl_stack_top - (uintptr_t)stack_low)) {
    out_str("sl error stack\n");
    return 1;
  }
  out_str("sl stack bytes ");
  out_u64(peak);
  out_ch('\n');
  out_str("sl end\n");
  return 0;
}
