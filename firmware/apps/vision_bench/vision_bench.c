/* vision_bench: simulated per-frame cycle counts of the vision kernels on
 * the BF537 (docs/vision.md "Benchmark"; `orgsim bench vision` runs it).
 *
 * Bare metal (crt0.S, vision_bench.ld), run on a platform module as
 *   orgsim run --firmware vision_bench.elf --environment operating
 *     --set module.core.caches=all -- ARGS
 * (what `orgsim bench vision` and `orgsim trace` do in-process), or as
 *   orgsim-run --environment operating --caches all vision_bench.elf ARGS
 * ARGS (key=value, any order):
 *   kernels=a,b,...|all   sizes=160x120,...   placements=sdram,l1
 *   hs_iterations=N (Horn-Schunck Jacobi iterations, default 10)   list
 * `list` prints the kernels ("vb-kernel NAME INPUTS DESCRIPTION") and stops.
 *
 * For every size, kernel and placement: the synthetic frames of vb_scene.c
 * are copied into freshly allocated input buffers; the kernel runs once to
 * warm the instruction cache (steady state of a video loop), the data
 * cache is flushed and invalidated over all SDRAM in use (a new frame
 * arrives by DMA, its buffers are not in the cache), and the second run is
 * timed with the CYCLES counter. One line per measurement:
 *   vb KERNEL WxH PLACEMENT cycles N rc RC l1 BYTES ext BYTES out HASH
 * (rc: the kernel's status, l1/ext: bytes of the measurement's buffers in
 * L1 data SRAM / SDRAM, out: FNV-1a of the outputs), or, when the input
 * frames do not fit in L1 data SRAM:
 *   vb-skip KERNEL WxH l1 needs BYTES
 * Placement sdram: every buffer in SDRAM. Placement l1: the input frames in
 * L1 data SRAM (or skipped), every other buffer (outputs, scratch, tables)
 * in L1 where it still fits (best fit), else SDRAM. The stack is in SDRAM.
 * Output through OUTC; exit status 0, or 1 (ABORT) on a bad argument. */
#include <stdint.h>
#include <string.h>

#include "orgsim/vision/vision.h"
#include "vb_scene.h"

/* ---- console, cycle counter, cache ----------------------------------- */
#ifdef VB_HOST
/* The host build (tests/firmware: the same kernels and digests on the
 * host): stdout, no cycle counter, no cache. */
#include <stdio.h>
static void out_ch(int c) { putchar(c); }
#else
static void out_ch(int c) { __asm__ volatile("OUTC %0;" ::"d"(c)); }
#endif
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

#ifdef VB_HOST
static inline uint64_t vb_cycles(void) { return 0; }
static void flush_invalidate(uintptr_t lo, uintptr_t hi) {
  (void)lo;
  (void)hi;
}
#else
static inline uint64_t vb_cycles(void) {
  uint32_t lo, hi;
  /* reading CYCLES latches CYCLES2 */
  __asm__ volatile("%0 = CYCLES; %1 = CYCLES2;" : "=d"(lo), "=d"(hi));
  return ((uint64_t)hi << 32) | lo;
}

/* Write back and drop every data cache line of [lo, hi). */
static void flush_invalidate(uintptr_t lo, uintptr_t hi) {
  lo &= ~(uintptr_t)31;
  for (uintptr_t a = lo; a < hi; a += 32) __asm__ volatile("FLUSHINV [%0];" ::"a"(a) : "memory");
  __asm__ volatile("SSYNC;" ::: "memory");
}
#endif

/* ---- memory ------------------------------------------------------------ */
#ifdef VB_CAMERA
/* The camera build (vb_camera.h): memory and frames from its caller. */
#include "vb_camera.h"
#define VB_HEAP_START vb_memory.heap_start
#define VB_HEAP_END vb_memory.heap_end
#define VB_L1_A_START vb_memory.l1_a_start
#define VB_L1_A_END vb_memory.l1_a_end
#define VB_L1_B_START vb_memory.l1_b_start
#define VB_L1_B_END vb_memory.l1_b_end
#else
extern uint8_t _heap_start[], _heap_end[];
extern uint8_t _l1_a_start[], _l1_a_end[], _l1_b_start[], _l1_b_end[];
#define VB_HEAP_START ((uintptr_t)_heap_start)
#define VB_HEAP_END ((uintptr_t)_heap_end)
#define VB_L1_A_START ((uintptr_t)_l1_a_start)
#define VB_L1_A_END ((uintptr_t)_l1_a_end)
#define VB_L1_B_START ((uintptr_t)_l1_b_start)
#define VB_L1_B_END ((uintptr_t)_l1_b_end)
#endif

typedef struct {
  uintptr_t cur, end;
} region;

static uintptr_t align32(uintptr_t v) { return (v + 31u) & ~(uintptr_t)31u; }

static void *take(region *r, size_t n) {
  if (r->end - r->cur < n) return NULL;
  void *p = (void *)r->cur;
  r->cur += n;
  return p;
}

/* The frames of one size, generated once (bottom of the heap). */
typedef struct {
  int32_t w, h;
  uint8_t *rgb0, *uyvy0, *uyvy1, *grey0, *grey1, *mask;
  osv_remap_entry *remap;
} frames;

/* One measurement. */
typedef struct {
  const frames *f;
  int32_t w, h;
  int l1;            /* placement l1 */
  int skip;          /* an input frame did not fit in L1 */
  size_t need;       /* bytes of that input */
  region ext, l1a, l1b;
  uintptr_t ext_base;
  size_t l1_bytes, ext_bytes;
  int rc;
  uint64_t cycles;
  uint32_t hash;
  int hs_iterations;
} vb;

static int out_of_memory;

static void *vb_alloc(vb *b, size_t n, int input) {
  n = align32(n ? n : 1);
  if (b->l1) {
    /* best fit among the L1 banks */
    region *best = NULL;
    region *banks[2] = {&b->l1a, &b->l1b};
    for (int k = 0; k < 2; ++k)
      if (banks[k]->end - banks[k]->cur >= n && (!best || banks[k]->end - banks[k]->cur < best->end - best->cur))
        best = banks[k];
    if (best) {
      b->l1_bytes += n;
      return take(best, n);
    }
    if (input && !b->skip) {
      b->skip = 1;
      b->need = n;
    }
  }
  void *p = take(&b->ext, n);
  if (!p) {
    out_of_memory = 1;
    p = (void *)b->ext.cur; /* never dereferenced: the measurement is dropped */
  }
  b->ext_bytes += n;
  return p;
}

static osv_u8 in_copy(vb *b, const uint8_t *src, int32_t w, int32_t h, int32_t bpp) {
  size_t n = (size_t)w * (size_t)h * (size_t)bpp;
  uint8_t *p = (uint8_t *)vb_alloc(b, n, 1);
  if (!out_of_memory) memcpy(p, src, n);
  return osv_u8_view(p, w, h, w * bpp);
}
static osv_u8 in_grey(vb *b) { return in_copy(b, b->f->grey0, b->w, b->h, 1); }
static osv_u8 in_rgb(vb *b) { return in_copy(b, b->f->rgb0, b->w, b->h, 3); }
static osv_u8 in_uyvy(vb *b) { return in_copy(b, b->f->uyvy0, b->w, b->h, 2); }

static void *work(vb *b, size_t n) { return vb_alloc(b, n, 0); }
static osv_u8 work_u8(vb *b, int32_t w, int32_t h, int32_t bpp) {
  return osv_u8_view(work(b, (size_t)w * h * bpp), w, h, w * bpp);
}
static osv_s16 work_s16(vb *b) { return osv_s16_view((int16_t *)work(b, (size_t)b->w * b->h * 2), b->w, b->h, b->w); }
static osv_u16 work_u16(vb *b) { return osv_u16_view((uint16_t *)work(b, (size_t)b->w * b->h * 2), b->w, b->h, b->w); }
static osv_s32 work_s32(vb *b) { return osv_s32_view((int32_t *)work(b, (size_t)b->w * b->h * 4), b->w, b->h, b->w); }

/* ---- measurement ------------------------------------------------------- */
static void digest(vb *b, const void *p, size_t n) {
  const uint8_t *s = (const uint8_t *)p;
  uint32_t hsh = b->hash;
  for (size_t i = 0; i < n; ++i) hsh = (hsh ^ s[i]) * 16777619u;
  b->hash = hsh;
}
static void digest_int(vb *b, int32_t v) { digest(b, &v, sizeof v); }

/* Everything the measured call may touch leaves the data cache. */
static void go_cold(vb *b) { flush_invalidate(b->ext_base, b->ext.cur); }

/* Runs STMT once untimed and once timed (cold data, warm code). */
#define MEASURE(b, ...)                    \
  do {                                     \
    if ((b)->skip || out_of_memory) break; \
    __VA_ARGS__;                           \
    go_cold(b);                            \
    const uint64_t t0_ = vb_cycles();      \
    __VA_ARGS__;                           \
    (b)->cycles = vb_cycles() - t0_;       \
  } while (0)

/* ---- kernels ----------------------------------------------------------- */
static const osv_yuv_range RED = {0, 255, 0, 199, 191, 255}; /* thesis 4.4.1: V > 190, U < 200 */

static void k_uyvy_to_grey(vb *b) {
  osv_u8 s = in_uyvy(b), d = work_u8(b, b->w, b->h, 1);
  MEASURE(b, b->rc = osv_uyvy_to_grey(&s, &d));
  digest(b, d.data, (size_t)b->w * b->h);
}

static void k_uyvy_to_rgb(vb *b) {
  osv_u8 s = in_uyvy(b), d = work_u8(b, b->w, b->h, 3);
  MEASURE(b, b->rc = osv_uyvy_to_rgb(&s, &d));
  digest(b, d.data, (size_t)b->w * b->h * 3);
}

static void k_rgb_to_grey(vb *b) {
  osv_u8 s = in_rgb(b), d = work_u8(b, b->w, b->h, 1);
  MEASURE(b, b->rc = osv_rgb_to_grey(&s, &d));
  digest(b, d.data, (size_t)b->w * b->h);
}

static void k_downscale2_grey(vb *b) {
  osv_u8 s = in_grey(b), d = work_u8(b, b->w / 2, b->h / 2, 1);
  MEASURE(b, b->rc = osv_downscale2_grey(&s, &d));
  digest(b, d.data, (size_t)(b->w / 2) * (b->h / 2));
}

static void k_downscale2_uyvy(vb *b) {
  osv_u8 s = in_uyvy(b), d = work_u8(b, b->w / 2, b->h / 2, 2);
  MEASURE(b, b->rc = osv_downscale2_uyvy(&s, &d));
  digest(b, d.data, (size_t)(b->w / 2) * (b->h / 2) * 2);
}

static void k_sobel(vb *b) {
  osv_u8 s = in_grey(b);
  osv_s16 gx = work_s16(b), gy = work_s16(b);
  MEASURE(b, b->rc = osv_sobel(&s, &gx, &gy));
  digest(b, gx.data, (size_t)b->w * b->h * 2);
  digest(b, gy.data, (size_t)b->w * b->h * 2);
}

static void k_canny(vb *b) {
  osv_u8 s = in_grey(b), d = work_u8(b, b->w, b->h, 1);
  size_t sb = osv_canny_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_canny(&s, &d, 40, 120, 0, sc, sb));
  digest(b, d.data, (size_t)b->w * b->h);
}

static void k_color_gradient(vb *b) {
  osv_u8 s = in_rgb(b);
  osv_u16 d = work_u16(b);
  MEASURE(b, b->rc = osv_color_gradient(&s, &d));
  digest(b, d.data, (size_t)b->w * b->h * 2);
}

static int32_t region_cap(const vb *b) {
  int32_t n = b->w * b->h;
  return (n > 65535 ? 65535 : n) + 1;
}

static void k_region_grow_grey(vb *b) {
  osv_u8 s = in_grey(b);
  osv_u16 lab = work_u16(b);
  int32_t cap = region_cap(b), n = 0;
  osv_region *reg = (osv_region *)work(b, (size_t)cap * sizeof(osv_region));
  size_t sb = osv_region_grow_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_region_grow_grey(&s, &lab, 12, reg, cap, &n, sc, sb));
  digest_int(b, n);
  digest(b, lab.data, (size_t)b->w * b->h * 2);
}

static void k_region_grow_rgb(vb *b) {
  osv_u8 s = in_rgb(b);
  osv_u16 lab = work_u16(b);
  int32_t cap = region_cap(b), n = 0;
  osv_region *reg = (osv_region *)work(b, (size_t)cap * sizeof(osv_region));
  size_t sb = osv_region_grow_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_region_grow_rgb(&s, &lab, 14, reg, cap, &n, sc, sb));
  digest_int(b, n);
  digest(b, lab.data, (size_t)b->w * b->h * 2);
}

static void k_blob_mask(vb *b) {
  osv_u8 s = in_uyvy(b), m = work_u8(b, b->w, b->h, 1);
  MEASURE(b, b->rc = osv_blob_mask_uyvy(&s, &RED, &m));
  digest(b, m.data, (size_t)b->w * b->h);
}

static void k_erode(vb *b) {
  osv_u8 s = in_grey(b), d = work_u8(b, b->w, b->h, 1);
  size_t sb = osv_morph_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_erode(&s, &d, 5, 5, sc, sb));
  digest(b, d.data, (size_t)b->w * b->h);
}

static void k_dilate(vb *b) {
  osv_u8 s = in_grey(b), d = work_u8(b, b->w, b->h, 1);
  size_t sb = osv_morph_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_dilate(&s, &d, 5, 5, sc, sb));
  digest(b, d.data, (size_t)b->w * b->h);
}

static int32_t blob_cap(const vb *b) {
  int32_t n = ((b->w + 1) / 2) * ((b->h + 1) / 2);
  return (n > 65535 ? 65535 : n) + 1;
}

static void k_label(vb *b) {
  osv_u8 m = in_copy(b, b->f->mask, b->w, b->h, 1);
  osv_u16 lab = work_u16(b);
  int32_t cap = blob_cap(b), n = 0;
  osv_blob *blobs = (osv_blob *)work(b, (size_t)cap * sizeof(osv_blob));
  size_t sb = osv_label_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  MEASURE(b, b->rc = osv_label(&m, &lab, 8, blobs, cap, &n, sc, sb));
  digest_int(b, n);
  digest(b, lab.data, (size_t)b->w * b->h * 2);
  if (b->rc == OSV_OK) digest(b, blobs, (size_t)(n + 1) * sizeof(osv_blob));
}

enum { MAX_CORNERS = 150 };

static void k_harris(vb *b) {
  osv_u8 s = in_grey(b);
  osv_s32 r = work_s32(b);
  size_t sb = osv_harris_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  osv_corner *c = (osv_corner *)work(b, MAX_CORNERS * sizeof(osv_corner));
  int32_t n = 0;
  MEASURE(b, {
    b->rc = osv_harris_response(&s, &r, 3, 2621, 8, sc, sb);
    if (b->rc == OSV_OK) b->rc = osv_harris_corners(&r, 1000, c, MAX_CORNERS, &n);
  });
  digest_int(b, n);
  digest(b, c, (size_t)n * sizeof(osv_corner));
}

static void k_horn_schunck(vb *b) {
  osv_u8 f0 = in_grey(b), f1 = in_copy(b, b->f->grey1, b->w, b->h, 1);
  osv_s32 u = work_s32(b), v = work_s32(b);
  size_t sb = osv_hs_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  osv_hs_params p = {10000, 100, b->hs_iterations}; /* thesis 4.3: flow scaled by 10000 */
  MEASURE(b, b->rc = osv_horn_schunck(&f0, &f1, &p, &u, &v, sc, sb));
  digest(b, u.data, (size_t)b->w * b->h * 4);
  digest(b, v.data, (size_t)b->w * b->h * 4);
}

static osv_remap_table remap_table(vb *b) {
  osv_remap_table t;
  t.width = b->w;
  t.height = b->h;
  t.frac_bits = 5;
  size_t n = (size_t)b->w * b->h * sizeof(osv_remap_entry);
  osv_remap_entry *m = (osv_remap_entry *)work(b, n);
  if (!out_of_memory) memcpy(m, b->f->remap, n);
  t.map = m;
  return t;
}

static void k_remap_grey(vb *b) {
  osv_u8 s = in_grey(b), d = work_u8(b, b->w, b->h, 1);
  osv_remap_table t = remap_table(b);
  MEASURE(b, b->rc = osv_remap_grey(&s, &d, &t, 0));
  digest(b, d.data, (size_t)b->w * b->h);
}

static void k_remap_rgb(vb *b) {
  osv_u8 s = in_rgb(b), d = work_u8(b, b->w, b->h, 3);
  osv_remap_table t = remap_table(b);
  MEASURE(b, b->rc = osv_remap_rgb(&s, &d, &t, 0));
  digest(b, d.data, (size_t)b->w * b->h * 3);
}

static void digest_avoid(vb *b, const osv_avoid_result *r, const int16_t *heights) {
  digest_int(b, (int32_t)r->move);
  digest_int(b, r->band_min_free);
  digest_int(b, r->left_free);
  digest_int(b, r->right_free);
  digest(b, heights, (size_t)b->w * sizeof(int16_t));
}

/* Behaviours: whole pipelines from the camera's UYVY frame to the decision. */
static void k_seg_avoid(vb *b) {
  osv_u8 cam = in_uyvy(b), grey = work_u8(b, b->w, b->h, 1), ground = work_u8(b, b->w, b->h, 1);
  osv_u16 lab = work_u16(b);
  int16_t *heights = (int16_t *)work(b, (size_t)b->w * sizeof(int16_t));
  size_t sb = osv_seg_avoid_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  const osv_seg_avoid_params p = {12, 30, 5, {30, 80}}; /* 30 free pixels, 80-pixel band: thesis 4.3.1 */
  osv_avoid_result r;
  MEASURE(b, {
    b->rc = osv_uyvy_to_grey(&cam, &grey);
    if (b->rc == OSV_OK) b->rc = osv_seg_avoid(&grey, &p, &lab, &ground, heights, &r, sc, sb);
  });
  if (b->rc == OSV_OK) digest_avoid(b, &r, heights);
}

/* One frame of the flow loop: the new camera frame to grey, Horn-Schunck
 * against the previous frame's grey (kept from the last frame), the
 * left/right flow sums and the decision. */
static void k_flow_avoid(vb *b) {
  osv_u8 cam = in_copy(b, b->f->uyvy1, b->w, b->h, 2), prev = in_grey(b);
  osv_u8 grey = work_u8(b, b->w, b->h, 1);
  osv_s32 u = work_s32(b), v = work_s32(b);
  size_t sb = osv_hs_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  osv_hs_params p = {10000, 100, b->hs_iterations};
  uint64_t left = 0, right = 0;
  osv_move m = OSV_MOVE_NONE;
  const uint64_t thr = (uint64_t)b->w * (uint64_t)b->h * 1000u; /* 0.1 px mean flow (scale 10000) */
  MEASURE(b, {
    b->rc = osv_uyvy_to_grey(&cam, &grey);
    if (b->rc == OSV_OK) b->rc = osv_horn_schunck(&prev, &grey, &p, &u, &v, sc, sb);
    if (b->rc == OSV_OK) b->rc = osv_flow_lr_sums(&u, &v, &left, &right);
    m = osv_flow_avoid_decide(left, right, thr);
  });
  digest_int(b, (int32_t)m);
  digest(b, &left, sizeof left);
  digest(b, &right, sizeof right);
}

/* Path Finder: only the bottom quarter of the frame is converted and
 * segmented (a window of the camera frame, no copy). */
static void k_path_finder(vb *b) {
  const int32_t band = b->h / 4;
  osv_u8 cam = in_uyvy(b), grey = work_u8(b, b->w, b->h, 1);
  osv_u16 lab = osv_u16_view((uint16_t *)work(b, (size_t)b->w * band * 2), b->w, band, b->w);
  int16_t *heights = (int16_t *)work(b, (size_t)b->w * sizeof(int16_t));
  size_t sb = osv_path_finder_scratch_bytes(b->w, band);
  void *sc = work(b, sb);
  const osv_path_finder_params p = {band, 12, {30, 80}};
  osv_u8 cam_band = osv_u8_window(cam, 0, b->h - band, b->w, band, 2);
  osv_u8 grey_band = osv_u8_window(grey, 0, b->h - band, b->w, band, 1);
  osv_avoid_result r;
  MEASURE(b, {
    b->rc = osv_uyvy_to_grey(&cam_band, &grey_band);
    if (b->rc == OSV_OK) b->rc = osv_path_finder(&grey, &p, &lab, heights, &r, sc, sb);
  });
  if (b->rc == OSV_OK) digest_avoid(b, &r, heights);
}

static void k_find_led(vb *b) {
  osv_u8 cam = in_uyvy(b);
  size_t sb = osv_led_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  const osv_led_params p = {RED, 20, 3, 40};
  osv_led_result r;
  MEASURE(b, b->rc = osv_find_led(&cam, &p, &r, sc, sb));
  if (b->rc == OSV_OK) {
    digest_int(b, r.found);
    digest(b, &r.blob, sizeof r.blob);
    digest_int(b, (int32_t)r.move);
  }
}

static void k_find_dock(vb *b) {
  osv_u8 cam = in_uyvy(b);
  size_t sb = osv_dock_scratch_bytes(b->w, b->h);
  void *sc = work(b, sb);
  osv_dock_params p;
  p.red = RED;
  p.y_on = 200;
  p.fill_dilate = 5;
  p.grow_dilate = 5;
  p.min_area = 10;
  p.min_tb_dy = 20; /* thesis 4.5 at QVGA */
  p.band = 60;      /* thesis 4.5 */
  p.cone_num = 1;
  p.cone_den = 2;
  p.area_ratio = 2;
  p.align_tol = 3;
  osv_dock_result r;
  MEASURE(b, b->rc = osv_find_dock(&cam, &p, &r, sc, sb));
  if (b->rc == OSV_OK) {
    digest_int(b, (int32_t)r.state);
    digest_int(b, r.nblobs);
    digest_int(b, r.tb_dist);
    digest_int(b, r.lr_dist);
  }
}

typedef struct {
  const char *name;
  const char *inputs;
  const char *what;
  void (*fn)(vb *);
} kernel;

static const kernel KERNELS[] = {
    {"uyvy_to_grey", "uyvy", "UYVY (YUV422) camera frame to grey", k_uyvy_to_grey},
    {"uyvy_to_rgb", "uyvy", "UYVY to RGB888, BT.601", k_uyvy_to_rgb},
    {"rgb_to_grey", "rgb", "RGB888 to grey, 0.30 R + 0.59 G + 0.11 B", k_rgb_to_grey},
    {"downscale2_grey", "grey", "grey 2x2 mean downscale", k_downscale2_grey},
    {"downscale2_uyvy", "uyvy", "UYVY 2x2 downscale (VGA to QVGA)", k_downscale2_uyvy},
    {"sobel", "grey", "3x3 Sobel gx and gy", k_sobel},
    {"canny", "grey", "Canny, L1 magnitude, thresholds 40/120", k_canny},
    {"color_gradient", "rgb", "colour gradient magnitude (eqs. 4.8-4.12)", k_color_gradient},
    {"region_grow_grey", "grey", "region growing, 8-adjacency, threshold 12", k_region_grow_grey},
    {"region_grow_rgb", "rgb", "colour region growing, threshold 14", k_region_grow_rgb},
    {"blob_mask", "uyvy", "colour blob mask on UYVY (red: V > 190, U < 200)", k_blob_mask},
    {"erode", "grey", "grey erosion 5x5", k_erode},
    {"dilate", "grey", "grey dilation 5x5", k_dilate},
    {"label", "mask", "connected components, 8-connected, with blob statistics", k_label},
    {"harris", "grey", "Harris response (3x3 box, k 0.04) and the 150 strongest corners", k_harris},
    {"horn_schunck", "grey,grey", "Horn-Schunck flow, scale 10000, alpha^2 100", k_horn_schunck},
    {"remap_grey", "grey", "undistortion, bilinear remap table (5 fraction bits)", k_remap_grey},
    {"remap_rgb", "rgb", "undistortion of an RGB888 frame", k_remap_rgb},
    {"seg_avoid", "uyvy", "segmentation obstacle avoidance: UYVY to grey + 4.3.1 pipeline", k_seg_avoid},
    {"flow_avoid", "uyvy,grey", "optical-flow obstacle avoidance: UYVY to grey, Horn-Schunck, L/R sums", k_flow_avoid},
    {"path_finder", "uyvy", "Path Finder: bottom quarter to grey, segmented, biggest segment", k_path_finder},
    {"find_led", "uyvy", "colour blob detection: red mask, 3x3 dilation, labelling, largest blob", k_find_led},
    {"find_dock", "uyvy", "docking pattern: red/ON masks, dilations, labelling, T/B/L/R", k_find_dock},
};
#define NKERNELS (int)(sizeof KERNELS / sizeof KERNELS[0])

/* ---- frames ------------------------------------------------------------ */
static region heap;

static int make_frames(frames *f, int32_t w, int32_t h, int need_flow) {
  size_t n = (size_t)w * (size_t)h;
  memset(f, 0, sizeof *f);
  f->w = w;
  f->h = h;
  f->rgb0 = (uint8_t *)take(&heap, align32(3 * n));
  f->uyvy0 = (uint8_t *)take(&heap, align32(2 * n));
  f->grey0 = (uint8_t *)take(&heap, align32(n));
  f->mask = (uint8_t *)take(&heap, align32(n));
  f->remap = (osv_remap_entry *)take(&heap, align32(n * sizeof(osv_remap_entry)));
  if (need_flow) {
    f->uyvy1 = (uint8_t *)take(&heap, align32(2 * n));
    f->grey1 = (uint8_t *)take(&heap, align32(n));
  }
  if (!f->rgb0 || !f->uyvy0 || !f->grey0 || !f->mask || !f->remap || (need_flow && (!f->uyvy1 || !f->grey1)))
    return 0;
#ifdef VB_CAMERA
  /* Frame 0 (and frame 1 for the flow kernels) from the camera, the
   * others derived from it as the robot would: RGB888 by the BT.601
   * conversion, grey as its luma. */
  if (vb_camera_frames(w, h, f->uyvy0, need_flow ? f->uyvy1 : NULL)) return 0;
  {
    const osv_u8 cam = osv_u8_view(f->uyvy0, w, h, 2 * w), rgb = osv_u8_view(f->rgb0, w, h, 3 * w);
    if (osv_uyvy_to_rgb(&cam, &rgb) != OSV_OK) return 0;
  }
  vb_uyvy_luma(f->uyvy0, w, h, f->grey0);
  if (need_flow) vb_uyvy_luma(f->uyvy1, w, h, f->grey1);
  for (size_t i = 0; i < n; ++i) f->mask[i] = (uint8_t)(f->grey0[i] > 200 ? 255 : 0);
  vb_remap_barrel(w, h, 5, f->remap);
  return 1;
#endif
  vb_scene_rgb(w, h, 0, f->rgb0);
  vb_rgb_to_uyvy(f->rgb0, w, h, f->uyvy0);
  vb_uyvy_luma(f->uyvy0, w, h, f->grey0);
  /* bright things (poster squares, LED centres) for the labelling */
  for (size_t i = 0; i < n; ++i) f->mask[i] = (uint8_t)(f->grey0[i] > 200 ? 255 : 0);
  vb_remap_barrel(w, h, 5, f->remap);
  if (need_flow) {
    uint8_t *tmp = (uint8_t *)take(&heap, align32(3 * n));
    if (!tmp) return 0;
    vb_scene_rgb(w, h, 1, tmp);
    vb_rgb_to_uyvy(tmp, w, h, f->uyvy1);
    vb_uyvy_luma(f->uyvy1, w, h, f->grey1);
    heap.cur = (uintptr_t)tmp; /* drop the RGB of frame 1 */
  }
  return 1;
}

/* ---- command line -------------------------------------------------------- */
static char cmdline[1024];

/* Value of key=... in the command line (NULL-terminated copy into buf). */
static const char *arg_value(const char *key, char *buf, size_t cap) {
  size_t kl = strlen(key);
  for (const char *p = cmdline; *p;) {
    while (*p == ' ') ++p;
    const char *e = p;
    while (*e && *e != ' ') ++e;
    if ((size_t)(e - p) > kl && strncmp(p, key, kl) == 0 && p[kl] == '=') {
      size_t n = (size_t)(e - p) - kl - 1;
      if (n >= cap) n = cap - 1;
      memcpy(buf, p + kl + 1, n);
      buf[n] = 0;
      return buf;
    }
    p = e;
  }
  return NULL;
}

static int has_word(const char *word) {
  size_t n = strlen(word);
  for (const char *p = cmdline; *p;) {
    while (*p == ' ') ++p;
    const char *e = p;
    while (*e && *e != ' ') ++e;
    if ((size_t)(e - p) == n && strncmp(p, word, n) == 0) return 1;
    p = e;
  }
  return 0;
}

/* name is one of the comma-separated items of list */
static int in_list(const char *list, const char *name) {
  size_t n = strlen(name);
  for (const char *p = list; *p;) {
    size_t len = strcspn(p, ",");
    if (len == n && strncmp(p, name, n) == 0) return 1;
    p += len + (p[len] == ',');
  }
  return 0;
}

static int parse_int(const char **p, int32_t *v) {
  int32_t r = 0;
  int digits = 0;
  while (**p >= '0' && **p <= '9' && digits < 6) {
    r = r * 10 + (**p - '0');
    ++*p;
    ++digits;
  }
  *v = r;
  return digits > 0;
}

static int fail(const char *msg, const char *what) {
  out_str("vb-error ");
  out_str(msg);
  if (what) {
    out_str(" '");
    out_str(what);
    out_str("'");
  }
  out_ch('\n');
  return 1;
}

static void report(const char *name, const vb *b, const char *placement) {
  out_str("vb ");
  out_str(name);
  out_ch(' ');
  out_int(b->w);
  out_ch('x');
  out_int(b->h);
  out_ch(' ');
  out_str(placement);
  out_str(" cycles ");
  out_u64(b->cycles);
  out_str(" rc ");
  out_int(b->rc);
  out_str(" l1 ");
  out_u64(b->l1_bytes);
  out_str(" ext ");
  out_u64(b->ext_bytes);
  out_str(" out ");
  out_hex32(b->hash);
  out_ch('\n');
}

int vb_main(const char *cl) {
  size_t n = strlen(cl);
  if (n >= sizeof cmdline) n = sizeof cmdline - 1;
  memcpy(cmdline, cl, n);
  cmdline[n] = 0;

  if (has_word("list")) {
    for (int k = 0; k < NKERNELS; ++k) {
      out_str("vb-kernel ");
      out_str(KERNELS[k].name);
      out_ch(' ');
      out_str(KERNELS[k].inputs);
      out_ch(' ');
      out_str(KERNELS[k].what);
      out_ch('\n');
    }
    return 0;
  }

  char kernels[512], sizes[256], placements[64], iters[16];
  if (!arg_value("kernels", kernels, sizeof kernels)) strcpy(kernels, "all");
  if (!arg_value("sizes", sizes, sizeof sizes)) strcpy(sizes, "160x120,320x240,640x480");
  if (!arg_value("placements", placements, sizeof placements)) strcpy(placements, "sdram,l1");
  int32_t hs_iterations = 10;
  if (arg_value("hs_iterations", iters, sizeof iters)) {
    const char *p = iters;
    if (!parse_int(&p, &hs_iterations) || *p) return fail("bad hs_iterations", iters);
  }
  int all = strcmp(kernels, "all") == 0;
  for (const char *p = kernels; !all && *p;) {
    size_t len = strcspn(p, ",");
    int found = 0;
    for (int k = 0; k < NKERNELS; ++k)
      if (strlen(KERNELS[k].name) == len && strncmp(p, KERNELS[k].name, len) == 0) found = 1;
    if (!found) {
      char bad[64];
      size_t m = len < sizeof bad - 1 ? len : sizeof bad - 1;
      memcpy(bad, p, m);
      bad[m] = 0;
      return fail("unknown kernel", bad);
    }
    p += len + (p[len] == ',');
  }
  for (const char *p = placements; *p;) {
    size_t len = strcspn(p, ",");
    if (!((len == 5 && strncmp(p, "sdram", 5) == 0) || (len == 2 && strncmp(p, "l1", 2) == 0)))
      return fail("unknown placement (sdram, l1)", placements);
    p += len + (p[len] == ',');
  }
  int need_flow = all || in_list(kernels, "horn_schunck") || in_list(kernels, "flow_avoid");

  for (const char *sp = sizes; *sp;) {
    int32_t w = 0, h = 0;
    const char *q = sp;
    if (!parse_int(&q, &w) || *q != 'x' || (++q, !parse_int(&q, &h)) || (*q && *q != ','))
      return fail("bad size (WxH)", sizes);
    if (w < 16 || h < 16 || (w & 3) || w > VB_SCENE_MAX_SIDE || h > VB_SCENE_MAX_SIDE)
      return fail("bad size (width a multiple of 4, 16..4096)", sizes);
    sp = *q ? q + 1 : q;

    heap.cur = align32(VB_HEAP_START);
    heap.end = VB_HEAP_END;
    frames f;
#ifdef VB_CAMERA
    if (!make_frames(&f, w, h, need_flow)) return fail("no camera frames of this size, or no room", NULL);
#else
    if (!make_frames(&f, w, h, need_flow)) return fail("frames do not fit in SDRAM", NULL);
#endif
    const uintptr_t base = align32(heap.cur);

    for (int k = 0; k < NKERNELS; ++k) {
      if (!all && !in_list(kernels, KERNELS[k].name)) continue;
      for (int pl = 0; pl < 2; ++pl) {
        const char *pname = pl ? "l1" : "sdram";
        if (!in_list(placements, pname)) continue;
        vb b;
        memset(&b, 0, sizeof b);
        b.f = &f;
        b.w = w;
        b.h = h;
        b.l1 = pl;
        b.ext.cur = b.ext_base = base;
        b.ext.end = heap.end;
        b.l1a.cur = VB_L1_A_START;
        b.l1a.end = VB_L1_A_END;
        b.l1b.cur = VB_L1_B_START;
        b.l1b.end = VB_L1_B_END;
        b.hash = 2166136261u;
        b.hs_iterations = hs_iterations;
        out_of_memory = 0;
        KERNELS[k].fn(&b);
#ifdef VB_FORCE_ERROR_KERNEL
        /* The test build vision_bench_rc_fault.elf: this kernel reports the
         * error a kernel given too little scratch memory would. */
        if (strcmp(KERNELS[k].name, VB_FORCE_ERROR_KERNEL) == 0) b.rc = OSV_ERR_SCRATCH;
#endif
        if (out_of_memory) {
          out_str("vb-error out of SDRAM for ");
          out_str(KERNELS[k].name);
          out_ch('\n');
          return 1;
        }
        if (b.skip) {
          out_str("vb-skip ");
          out_str(KERNELS[k].name);
          out_ch(' ');
          out_int(w);
          out_ch('x');
          out_int(h);
          out_str(" l1 needs ");
          out_u64(b.need);
          out_ch('\n');
          continue;
        }
        digest_int(&b, b.rc);
        report(KERNELS[k].name, &b, pname);
      }
    }
  }
  return 0;
}
