#include "orgsim/vision/behaviour.h"

#include <string.h>

#include "internal.h"

/* Bump allocation inside a caller scratch buffer. */
typedef struct {
  uint8_t *p;
  size_t left;
} arena;

static void arena_init(arena *a, void *scratch, size_t bytes) {
  uint8_t *p = osv_align_ptr(scratch);
  size_t skip = (size_t)(p - (uint8_t *)scratch);
  a->p = p;
  a->left = bytes > skip ? bytes - skip : 0;
}

static void *take(arena *a, size_t n) {
  n = osv_align8(n);
  if (!a->p || n > a->left) return NULL;
  void *r = a->p;
  a->p += n;
  a->left -= n;
  return r;
}

static int32_t region_cap(int32_t w, int32_t h) {
  int64_t n = (int64_t)w * h;
  return (int32_t)(n > 65535 ? 65535 : n) + 1;
}

static int32_t blob_cap(int32_t w, int32_t h) {
  int64_t n = ((int64_t)w + 1) / 2 * (((int64_t)h + 1) / 2); /* max 8-connected components */
  return (int32_t)(n > 65535 ? 65535 : n) + 1;
}

/* ---- ground map ----------------------------------------------------------- */
int osv_ground_map(const osv_u16 *labels, uint16_t ground_label, const osv_u8 *map, int16_t *heights) {
  if (!labels || !labels->data || !heights || labels->width <= 0 || labels->height <= 0) return OSV_ERR_ARG;
  if (map && (!map->data || map->width != labels->width || map->height != labels->height)) return OSV_ERR_SIZE;
  int32_t w = labels->width, h = labels->height;
  for (int32_t x = 0; x < w; ++x) {
    int32_t y = h - 1;
    while (y >= 0 && osv_u16_row(*labels, y)[x] == ground_label) --y;
    heights[x] = (int16_t)(h - 1 - y);
  }
  if (map) {
    for (int32_t y = 0; y < h; ++y) {
      uint8_t *m = osv_u8_row(*map, y);
      for (int32_t x = 0; x < w; ++x) m[x] = (uint8_t)(y >= h - heights[x] ? 255 : 0);
    }
  }
  return OSV_OK;
}

int osv_column_heights(const osv_u8 *map, int16_t *heights) {
  if (!map || !map->data || !heights || map->width <= 0 || map->height <= 0) return OSV_ERR_ARG;
  int32_t w = map->width, h = map->height;
  for (int32_t x = 0; x < w; ++x) {
    int32_t y = h - 1;
    while (y >= 0 && osv_u8_row(*map, y)[x]) --y;
    heights[x] = (int16_t)(h - 1 - y);
  }
  return OSV_OK;
}

int osv_avoid_decide(const int16_t *heights, int32_t width, const osv_avoid_params *p, osv_avoid_result *r) {
  if (!heights || width <= 0 || !p || !r || p->band_width < 1) return OSV_ERR_ARG;
  int32_t cx = width / 2;
  int32_t b0 = osv_imax(cx - p->band_width / 2, 0), b1 = osv_imin(cx - p->band_width / 2 + p->band_width, width);
  int32_t bmin = INT32_MAX;
  for (int32_t x = b0; x < b1; ++x) bmin = osv_imin(bmin, heights[x]);
  int32_t l = 0, rr = 0;
  for (int32_t x = 0; x < width; ++x) {
    if (x < cx) l += heights[x]; else rr += heights[x];
  }
  r->centre_free = heights[cx];
  r->band_min_free = bmin;
  r->left_free = l;
  r->right_free = rr;
  if (bmin > p->min_free) r->move = OSV_MOVE_FORWARD;
  else r->move = l < rr ? OSV_MOVE_TURN_RIGHT : OSV_MOVE_TURN_LEFT;
  return OSV_OK;
}

/* ---- segmentation-based avoidance ---------------------------------------- */
size_t osv_seg_avoid_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  int32_t cap = region_cap(width, height);
  return OSV_ALIGN_SLACK + osv_align8(osv_region_grow_scratch_bytes(width, height)) +
         osv_align8((size_t)cap * sizeof(osv_region)) + osv_align8(osv_regions_merge_small_scratch_bytes(cap)) +
         osv_align8(osv_morph_scratch_bytes(width, height));
}

int osv_seg_avoid(const osv_u8 *grey, const osv_seg_avoid_params *p, const osv_u16 *labels, const osv_u8 *ground,
                  int16_t *heights, osv_avoid_result *r, void *scratch, size_t scratch_bytes) {
  if (!grey || !p || !labels || !ground || !heights || !r || !grey->data) return OSV_ERR_ARG;
  int32_t w = grey->width, h = grey->height;
  if (w <= 0 || h <= 0) return OSV_ERR_ARG;
  if (ground->width != w || ground->height != h) return OSV_ERR_SIZE;
  if (!scratch || scratch_bytes < osv_seg_avoid_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  arena a;
  arena_init(&a, scratch, scratch_bytes);
  int32_t cap = region_cap(w, h);
  size_t qb = osv_region_grow_scratch_bytes(w, h), mb = osv_regions_merge_small_scratch_bytes(cap);
  void *q = take(&a, qb);
  osv_region *reg = (osv_region *)take(&a, (size_t)cap * sizeof(osv_region));
  void *ms = take(&a, mb);
  void *mo = take(&a, osv_morph_scratch_bytes(w, h));
  int32_t n = 0;
  int rc = osv_region_grow_grey(grey, labels, p->seg_thr, reg, cap, &n, q, qb);
  if (rc) return rc;
  if (p->min_segment > 1) {
    rc = osv_regions_merge_small(labels, reg, n, p->min_segment, &n, ms, mb);
    if (rc) return rc;
  }
  uint16_t gl = osv_u16_row(*labels, h - 1)[w / 2];
  rc = osv_ground_map(labels, gl, ground, heights);
  if (rc) return rc;
  if (p->dilate > 1) {
    rc = osv_dilate(ground, ground, p->dilate, p->dilate, mo, osv_morph_scratch_bytes(w, h));
    if (rc) return rc;
    rc = osv_column_heights(ground, heights);
    if (rc) return rc;
  }
  return osv_avoid_decide(heights, w, &p->rule, r);
}

/* ---- Path Finder ----------------------------------------------------------- */
size_t osv_path_finder_scratch_bytes(int32_t width, int32_t band_rows) {
  if (width <= 0 || band_rows <= 0) return 0;
  int32_t cap = region_cap(width, band_rows);
  return OSV_ALIGN_SLACK + osv_align8(osv_region_grow_scratch_bytes(width, band_rows)) +
         osv_align8((size_t)cap * sizeof(osv_region));
}

int osv_path_finder(const osv_u8 *grey, const osv_path_finder_params *p, const osv_u16 *labels, int16_t *heights,
                    osv_avoid_result *r, void *scratch, size_t scratch_bytes) {
  if (!grey || !p || !labels || !heights || !r || !grey->data) return OSV_ERR_ARG;
  int32_t w = grey->width, h = grey->height, bh = p->band_rows;
  if (w <= 0 || h <= 0 || bh <= 0 || bh > h) return OSV_ERR_ARG;
  if (labels->width != w || labels->height != bh) return OSV_ERR_SIZE;
  if (!scratch || scratch_bytes < osv_path_finder_scratch_bytes(w, bh)) return OSV_ERR_SCRATCH;
  arena a;
  arena_init(&a, scratch, scratch_bytes);
  int32_t cap = region_cap(w, bh);
  size_t qb = osv_region_grow_scratch_bytes(w, bh);
  void *q = take(&a, qb);
  osv_region *reg = (osv_region *)take(&a, (size_t)cap * sizeof(osv_region));
  osv_u8 band = osv_u8_window(*grey, 0, h - bh, w, bh, 1);
  int32_t n = 0;
  int rc = osv_region_grow_grey(&band, labels, p->seg_thr, reg, cap, &n, q, qb);
  if (rc) return rc;
  int32_t best = 1;
  for (int32_t l = 2; l <= n; ++l)
    if (reg[l].area > reg[best].area) best = l;
  rc = osv_ground_map(labels, (uint16_t)best, NULL, heights);
  if (rc) return rc;
  return osv_avoid_decide(heights, w, &p->rule, r);
}

osv_move osv_flow_avoid_decide(uint64_t left, uint64_t right, uint64_t threshold) {
  if (left + right <= threshold) return OSV_MOVE_FORWARD;
  return left > right ? OSV_MOVE_TURN_RIGHT : OSV_MOVE_TURN_LEFT;
}

/* ---- boundary vector ---------------------------------------------------------- */
int osv_boundary_vector(const osv_u16 *labels, int32_t step, int16_t *dist, int32_t *n) {
  if (!labels || !labels->data || !dist || !n || step < 1 || labels->width <= 0 || labels->height <= 0)
    return OSV_ERR_ARG;
  int32_t w = labels->width, h = labels->height;
  uint16_t gl = osv_u16_row(*labels, h - 1)[w / 2];
  int32_t cnt = (w + step - 1) / step;
  for (int32_t i = 0; i < cnt; ++i) {
    int32_t x = osv_imin(i * step + step / 2, w - 1);
    int32_t y = h - 1;
    while (y >= 0 && osv_u16_row(*labels, y)[x] == gl) --y;
    dist[i] = (int16_t)(h - 1 - y);
  }
  *n = cnt;
  return OSV_OK;
}

/* ---- LED energy point ------------------------------------------------------------ */
size_t osv_led_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  size_t n = (size_t)width * (size_t)height;
  return OSV_ALIGN_SLACK + osv_align8(n) + osv_align8(osv_morph_scratch_bytes(width, height)) +
         osv_align8(n * sizeof(uint16_t)) + osv_align8(osv_label_scratch_bytes(width, height)) +
         osv_align8((size_t)blob_cap(width, height) * sizeof(osv_blob));
}

int osv_find_led(const osv_u8 *uyvy, const osv_led_params *p, osv_led_result *r, void *scratch, size_t scratch_bytes) {
  if (!uyvy || !p || !r || !uyvy->data) return OSV_ERR_ARG;
  int32_t w = uyvy->width, h = uyvy->height;
  if (w <= 0 || h <= 0) return OSV_ERR_ARG;
  if (!scratch || scratch_bytes < osv_led_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  arena a;
  arena_init(&a, scratch, scratch_bytes);
  osv_u8 mask = osv_u8_view(take(&a, (size_t)w * h), w, h, w);
  void *mo = take(&a, osv_morph_scratch_bytes(w, h));
  osv_u16 lab = osv_u16_view((uint16_t *)take(&a, (size_t)w * h * sizeof(uint16_t)), w, h, w);
  size_t lb = osv_label_scratch_bytes(w, h);
  void *lq = take(&a, lb);
  int32_t cap = blob_cap(w, h);
  osv_blob *blobs = (osv_blob *)take(&a, (size_t)cap * sizeof(osv_blob));
  int rc = osv_blob_mask_uyvy(uyvy, &p->range, &mask);
  if (rc) return rc;
  if (p->dilate > 1 && (rc = osv_dilate(&mask, &mask, p->dilate, p->dilate, mo, osv_morph_scratch_bytes(w, h))))
    return rc;
  int32_t n = 0;
  if ((rc = osv_label(&mask, &lab, 8, blobs, cap, &n, lq, lb))) return rc;
  int32_t best = 0;
  for (int32_t l = 1; l <= n; ++l)
    if (blobs[l].area >= p->min_area && (best == 0 || blobs[l].area > blobs[best].area)) best = l;
  memset(r, 0, sizeof(*r));
  r->move = OSV_MOVE_NONE;
  if (!best) return OSV_OK;
  r->found = 1;
  r->blob = blobs[best];
  int32_t off = r->blob.cx_q8 - ((w / 2) * 256), half = p->centre_band * 128;
  r->move = off < -half ? OSV_MOVE_TURN_LEFT : (off > half ? OSV_MOVE_TURN_RIGHT : OSV_MOVE_FORWARD);
  return OSV_OK;
}

/* ---- docking pattern ---------------------------------------------------------- */
size_t osv_dock_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  return osv_led_scratch_bytes(width, height) + osv_align8((size_t)width * (size_t)height) + 8;
}

static int64_t dist_q8(const osv_blob *a, const osv_blob *b) {
  int64_t dx = (int64_t)b->cx_q8 - a->cx_q8, dy = (int64_t)b->cy_q8 - a->cy_q8;
  return osv_isqrt64_round((uint64_t)(dx * dx + dy * dy));
}

int osv_dock_classify(const osv_blob *blobs, int32_t n, const osv_dock_params *p, osv_dock_result *r) {
  if ((!blobs && n > 0) || !p || !r || p->cone_den <= 0 || p->cone_num < 0 || p->area_ratio < 1) return OSV_ERR_ARG;
  memset(r, 0, sizeof(*r));
  r->state = OSV_DOCK_NOT_FOUND;
  r->nblobs = n;
  const int64_t num = p->cone_num, den = p->cone_den;
  for (int32_t ti = 1; ti <= n; ++ti) {
    const osv_blob *t = &blobs[ti];
    int32_t bi = 0;
    int64_t bdy = 0;
    for (int32_t k = 1; k <= n; ++k) {
      if (k == ti) continue;
      const osv_blob *b = &blobs[k];
      int64_t dy = (int64_t)b->cy_q8 - t->cy_q8, dx = (int64_t)b->cx_q8 - t->cx_q8;
      if (dy < ((int64_t)p->min_tb_dy * 256)) continue;
      if ((dx < 0 ? -dx : dx) * den > dy * num) continue;
      uint32_t amax = t->area > b->area ? t->area : b->area, amin = t->area > b->area ? b->area : t->area;
      if ((uint64_t)amax > (uint64_t)amin * (uint32_t)p->area_ratio) continue;
      if (!bi || dy < bdy) { bi = k; bdy = dy; }
    }
    if (!bi) continue;
    const osv_blob *b = &blobs[bi];
    int64_t mx = ((int64_t)t->cx_q8 + b->cx_q8) / 2, my = ((int64_t)t->cy_q8 + b->cy_q8) / 2;
    int64_t hb = (int64_t)p->band * 128; /* band/2 in Q8 */
    int32_t li = 0;
    for (int32_t k = 1; k <= n; ++k) {
      if (k == ti || k == bi) continue;
      const osv_blob *c = &blobs[k];
      int64_t dy = c->cy_q8 - my;
      if ((dy < 0 ? -dy : dy) > hb || c->cx_q8 >= mx) continue;
      if (!li || c->cx_q8 > blobs[li].cx_q8) li = k;
    }
    if (!li) continue;
    const osv_blob *l = &blobs[li];
    int32_t ri = 0;
    for (int32_t k = 1; k <= n; ++k) {
      if (k == ti || k == bi || k == li) continue;
      const osv_blob *c = &blobs[k];
      int64_t dx = (int64_t)c->cx_q8 - l->cx_q8, dy = (int64_t)c->cy_q8 - l->cy_q8;
      if (c->cx_q8 <= mx || (dy < 0 ? -dy : dy) * den > dx * num) continue;
      if (!ri || c->cx_q8 < blobs[ri].cx_q8) ri = k;
    }
    if (!ri) continue;
    const osv_blob *rb = &blobs[ri];
    r->top = *t;
    r->bottom = *b;
    r->left = *l;
    r->right = *rb;
    r->tb_dist = (int32_t)((dist_q8(t, b) + 128) >> 8);
    r->lr_dist = (int32_t)((dist_q8(l, rb) + 128) >> 8);
    r->lr_dx = rb->cx_q8 - l->cx_q8;
    r->lr_dy = rb->cy_q8 - l->cy_q8;
    int32_t ddist = osv_iabs(r->tb_dist - r->lr_dist);
    if (ddist <= p->align_tol && osv_iabs(r->lr_dy) <= (p->align_tol * 256)) r->state = OSV_DOCK_ALIGNED;
    else r->state = r->lr_dy > 0 ? OSV_DOCK_FROM_LEFT : OSV_DOCK_FROM_RIGHT;
    return OSV_OK;
  }
  return OSV_OK;
}

int osv_find_dock(const osv_u8 *uyvy, const osv_dock_params *p, osv_dock_result *r, void *scratch,
                  size_t scratch_bytes) {
  if (!uyvy || !p || !r || !uyvy->data) return OSV_ERR_ARG;
  int32_t w = uyvy->width, h = uyvy->height;
  if (w <= 0 || h <= 0) return OSV_ERR_ARG;
  if (!scratch || scratch_bytes < osv_dock_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  arena a;
  arena_init(&a, scratch, scratch_bytes);
  osv_u8 red = osv_u8_view(take(&a, (size_t)w * h), w, h, w);
  osv_u8 bright = osv_u8_view(take(&a, (size_t)w * h), w, h, w);
  size_t mb = osv_morph_scratch_bytes(w, h);
  void *mo = take(&a, mb);
  osv_u16 lab = osv_u16_view((uint16_t *)take(&a, (size_t)w * h * sizeof(uint16_t)), w, h, w);
  size_t lb = osv_label_scratch_bytes(w, h);
  void *lq = take(&a, lb);
  int32_t cap = blob_cap(w, h);
  osv_blob *blobs = (osv_blob *)take(&a, (size_t)cap * sizeof(osv_blob));
  if (!blobs) return OSV_ERR_SCRATCH;
  int rc;
  osv_yuv_range br = {p->y_on, 255, 0, 255, 0, 255};
  if ((rc = osv_blob_mask_uyvy(uyvy, &p->red, &red))) return rc;
  if (p->fill_dilate > 1 && (rc = osv_dilate(&red, &red, p->fill_dilate, p->fill_dilate, mo, mb))) return rc;
  if ((rc = osv_blob_mask_uyvy(uyvy, &br, &bright))) return rc;
  for (int32_t y = 0; y < h; ++y) {
    uint8_t *a1 = osv_u8_row(red, y);
    const uint8_t *b1 = osv_u8_row(bright, y);
    for (int32_t x = 0; x < w; ++x) a1[x] = (uint8_t)(a1[x] & b1[x]);
  }
  if (p->grow_dilate > 1 && (rc = osv_dilate(&red, &red, p->grow_dilate, p->grow_dilate, mo, mb))) return rc;
  int32_t n = 0;
  if ((rc = osv_label(&red, &lab, 8, blobs, cap, &n, lq, lb))) return rc;
  int32_t m = 0;
  for (int32_t l = 1; l <= n; ++l)
    if (blobs[l].area >= p->min_area) blobs[++m] = blobs[l];
  return osv_dock_classify(blobs, m, p, r);
}
