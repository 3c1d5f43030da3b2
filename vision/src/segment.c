#include "orgsim/vision/segment.h"

#include <string.h>

#include "internal.h"

enum { MODE_GREY, MODE_RGB, MODE_MASK };

/* Queue entries pack (y << 16) | x; views are limited to 65535 x 65535. */
size_t osv_region_grow_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  return OSV_ALIGN_SLACK + (size_t)width * (size_t)height * sizeof(uint32_t);
}
size_t osv_label_scratch_bytes(int32_t width, int32_t height) {
  return osv_region_grow_scratch_bytes(width, height);
}

static const int8_t NB8[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
static const int8_t NB4[4][2] = {{0, -1}, {-1, 0}, {1, 0}, {0, 1}};

/* Breadth-first flood labelling shared by region growing and CCL. */
static int flood(const osv_u8 *src, const osv_u16 *labels, int mode, int conn, int32_t thr,
                 osv_region *regions, osv_blob *blobs, int32_t cap, int32_t *nout, void *scratch,
                 size_t scratch_bytes) {
  if (!src || !labels || !src->data || !labels->data || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (labels->width != src->width || labels->height != src->height) return OSV_ERR_SIZE;
  int32_t w = src->width, h = src->height;
  if (w > 65535 || h > 65535 || (int64_t)w * h > ((int64_t)1 << 23)) return OSV_ERR_ARG;
  if (thr < 0) return OSV_ERR_ARG;
  if (thr > 255) thr = 255; /* same decisions; keeps thr * n inside int32 */
  if ((regions || blobs) && cap < 1) return OSV_ERR_ARG;
  if (!scratch || scratch_bytes < osv_region_grow_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  uint32_t *queue = (uint32_t *)osv_align_ptr(scratch);
  const int bpp = mode == MODE_RGB ? 3 : 1;
  const int8_t(*nb)[2] = conn == 4 ? NB4 : NB8;
  const int nnb = conn == 4 ? 4 : 8;
  int32_t maxlab = 65535;
  if ((regions || blobs) && cap - 1 < maxlab) maxlab = cap - 1;

  for (int32_t y = 0; y < h; ++y) memset(osv_u16_row(*labels, y), 0, (size_t)w * sizeof(uint16_t));
  if (regions) memset(&regions[0], 0, sizeof(regions[0]));
  if (blobs) memset(&blobs[0], 0, sizeof(blobs[0]));

  int32_t n = 0;
  for (int32_t sy = 0; sy < h; ++sy) {
    const uint8_t *srow = osv_u8_row(*src, sy);
    uint16_t *lrow = osv_u16_row(*labels, sy);
    for (int32_t sx = 0; sx < w; ++sx) {
      if (lrow[sx]) continue;
      if (mode == MODE_MASK && !srow[sx]) continue;
      if (n >= maxlab) return OSV_ERR_OVERFLOW;
      uint16_t lab = (uint16_t)++n;
      /* running region statistics */
      int32_t cnt = 1;
      int32_t s0 = srow[bpp * sx], s1 = 0, s2 = 0;
      if (mode == MODE_RGB) { s1 = srow[3 * sx + 1]; s2 = srow[3 * sx + 2]; }
      uint32_t sumx = (uint32_t)sx, sumy = (uint32_t)sy;
      int32_t x0 = sx, x1 = sx, y0 = sy, y1 = sy;
      int32_t head = 0, tail = 0;
      lrow[sx] = lab;
      queue[tail++] = ((uint32_t)sy << 16) | (uint32_t)sx;
      while (head < tail) {
        uint32_t q = queue[head++];
        int32_t px = (int32_t)(q & 0xffffu), py = (int32_t)(q >> 16);
        for (int k = 0; k < nnb; ++k) {
          int32_t nx = px + nb[k][0], ny = py + nb[k][1];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          uint16_t *lp = osv_u16_row(*labels, ny) + nx;
          if (*lp) continue;
          const uint8_t *v = osv_u8_row(*src, ny) + bpp * nx;
          if (mode == MODE_MASK) {
            if (!v[0]) continue;
          } else {
            int32_t tn = thr * cnt;
            if (osv_iabs(v[0] * cnt - s0) > tn) continue;
            if (mode == MODE_RGB && (osv_iabs(v[1] * cnt - s1) > tn || osv_iabs(v[2] * cnt - s2) > tn)) continue;
            s0 += v[0];
            if (mode == MODE_RGB) { s1 += v[1]; s2 += v[2]; }
          }
          ++cnt;
          sumx += (uint32_t)nx;
          sumy += (uint32_t)ny;
          if (nx < x0) x0 = nx;
          if (nx > x1) x1 = nx;
          if (ny < y0) y0 = ny;
          if (ny > y1) y1 = ny;
          *lp = lab;
          queue[tail++] = ((uint32_t)ny << 16) | (uint32_t)nx;
        }
      }
      if (regions) {
        regions[lab].area = (uint32_t)cnt;
        regions[lab].sum[0] = (uint32_t)s0;
        regions[lab].sum[1] = (uint32_t)s1;
        regions[lab].sum[2] = (uint32_t)s2;
      }
      if (blobs) {
        osv_blob *b = &blobs[lab];
        b->area = (uint32_t)cnt;
        b->x0 = x0; b->y0 = y0; b->x1 = x1; b->y1 = y1;
        b->sum_x = sumx; b->sum_y = sumy;
        b->cx_q8 = (int32_t)((((uint64_t)sumx << 8) + (uint32_t)cnt / 2) / (uint32_t)cnt);
        b->cy_q8 = (int32_t)((((uint64_t)sumy << 8) + (uint32_t)cnt / 2) / (uint32_t)cnt);
      }
    }
  }
  if (nout) *nout = n;
  return OSV_OK;
}

int osv_region_grow_grey(const osv_u8 *src, const osv_u16 *labels, int32_t thr, osv_region *regions,
                         int32_t cap, int32_t *nregions, void *scratch, size_t scratch_bytes) {
  return flood(src, labels, MODE_GREY, 8, thr, regions, NULL, cap, nregions, scratch, scratch_bytes);
}

int osv_region_grow_rgb(const osv_u8 *src, const osv_u16 *labels, int32_t thr, osv_region *regions,
                        int32_t cap, int32_t *nregions, void *scratch, size_t scratch_bytes) {
  return flood(src, labels, MODE_RGB, 8, thr, regions, NULL, cap, nregions, scratch, scratch_bytes);
}

int osv_label(const osv_u8 *mask, const osv_u16 *labels, int connectivity, osv_blob *blobs, int32_t cap,
              int32_t *nblobs, void *scratch, size_t scratch_bytes) {
  if (connectivity != 4 && connectivity != 8) return OSV_ERR_ARG;
  return flood(mask, labels, MODE_MASK, connectivity, 0, NULL, blobs, cap, nblobs, scratch, scratch_bytes);
}

/* ---- small-segment removal ---------------------------------------------- */
size_t osv_regions_merge_small_scratch_bytes(int32_t nregions) {
  if (nregions < 0) return 0;
  return OSV_ALIGN_SLACK + 3 * ((size_t)nregions + 1) * sizeof(uint16_t);
}

int osv_regions_merge_small(const osv_u16 *labels, osv_region *regions, int32_t nregions,
                            uint32_t min_area, int32_t *nout, void *scratch, size_t scratch_bytes) {
  if (!labels || !labels->data || !regions || nregions < 0 || nregions > 65535) return OSV_ERR_ARG;
  if (!scratch || scratch_bytes < osv_regions_merge_small_scratch_bytes(nregions)) return OSV_ERR_SCRATCH;
  int32_t w = labels->width, h = labels->height;
  uint16_t *nbr = (uint16_t *)osv_align_ptr(scratch); /* neighbour label of the first pixel */
  uint16_t *target = nbr + nregions + 1;                /* final (old) label */
  uint16_t *seen = target + nregions + 1;               /* 1 once the first pixel was met */
  memset(nbr, 0, 3 * ((size_t)nregions + 1) * sizeof(uint16_t));

  for (int32_t y = 0; y < h; ++y) {
    const uint16_t *row = osv_u16_row(*labels, y);
    const uint16_t *up = y > 0 ? osv_u16_row(*labels, y - 1) : NULL;
    for (int32_t x = 0; x < w; ++x) {
      uint16_t l = row[x];
      if (l == 0 || l > nregions || seen[l]) continue;
      seen[l] = 1;
      nbr[l] = up ? up[x] : (x > 0 ? row[x - 1] : 0);
    }
  }
  /* Resolve targets. Each step moves to a region whose first pixel comes
   * earlier in raster order, so chains end. */
  target[0] = 0;
  for (int32_t l = 1; l <= nregions; ++l) {
    int32_t t = l, steps = 0;
    while (regions[t].area < min_area && nbr[t] != 0 && nbr[t] != t && steps++ < nregions) {
      if (nbr[t] < l) { t = target[nbr[t]]; break; } /* already resolved */
      t = nbr[t];
    }
    target[l] = (uint16_t)t;
  }
  /* Fold statistics into targets, then renumber survivors 1..n'. */
  for (int32_t l = 1; l <= nregions; ++l) {
    int32_t t = target[l];
    if (t == l) continue;
    regions[t].area += regions[l].area;
    for (int c = 0; c < 3; ++c) regions[t].sum[c] += regions[l].sum[c];
    regions[l].area = 0;
  }
  uint16_t *newlab = nbr; /* reuse: old label -> new label */
  int32_t n2 = 0;
  for (int32_t l = 1; l <= nregions; ++l) {
    if (target[l] == l) {
      newlab[l] = (uint16_t)++n2;
      if (n2 != l) regions[n2] = regions[l];
    }
  }
  for (int32_t l = 1; l <= nregions; ++l) target[l] = newlab[target[l]];
  for (int32_t y = 0; y < h; ++y) {
    uint16_t *row = osv_u16_row(*labels, y);
    for (int32_t x = 0; x < w; ++x)
      if (row[x] && row[x] <= nregions) row[x] = target[row[x]];
  }
  for (int32_t l = n2 + 1; l <= nregions; ++l) memset(&regions[l], 0, sizeof(regions[l]));
  if (nout) *nout = n2;
  return OSV_OK;
}

/* ---- colour blob mask ---------------------------------------------------- */
int osv_blob_mask_uyvy(const osv_u8 *uyvy, const osv_yuv_range *r, const osv_u8 *mask) {
  if (!uyvy || !r || !mask || !uyvy->data || !mask->data || uyvy->width <= 0 || uyvy->height <= 0)
    return OSV_ERR_ARG;
  if (uyvy->width & 1) return OSV_ERR_ARG;
  if (mask->width != uyvy->width || mask->height != uyvy->height) return OSV_ERR_SIZE;
  for (int32_t y = 0; y < uyvy->height; ++y) {
    const uint8_t *s = osv_u8_row(*uyvy, y);
    uint8_t *m = osv_u8_row(*mask, y);
    for (int32_t x = 0; x < uyvy->width; x += 2, s += 4) {
      int uv = s[0] >= r->u_min && s[0] <= r->u_max && s[2] >= r->v_min && s[2] <= r->v_max;
      m[x] = (uint8_t)(uv && s[1] >= r->y_min && s[1] <= r->y_max ? 255 : 0);
      m[x + 1] = (uint8_t)(uv && s[3] >= r->y_min && s[3] <= r->y_max ? 255 : 0);
    }
  }
  return OSV_OK;
}

/* ---- erosion / dilation -------------------------------------------------- */
size_t osv_morph_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  return (size_t)width * (size_t)height;
}

static int morph(const osv_u8 *src, const osv_u8 *dst, int32_t kw, int32_t kh, int is_max, void *scratch,
                 size_t scratch_bytes) {
  if (!src || !dst || !src->data || !dst->data || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (kw < 1 || kh < 1) return OSV_ERR_ARG;
  if (dst->width != src->width || dst->height != src->height) return OSV_ERR_SIZE;
  int32_t w = src->width, h = src->height;
  if (!scratch || scratch_bytes < osv_morph_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  uint8_t *tmp = (uint8_t *)scratch;
  int32_t ax = kw / 2, ay = kh / 2;
  for (int32_t y = 0; y < h; ++y) {
    const uint8_t *s = osv_u8_row(*src, y);
    uint8_t *t = tmp + (size_t)y * w;
    for (int32_t x = 0; x < w; ++x) {
      int32_t a = osv_imax(x - ax, 0), b = osv_imin(x - ax + kw - 1, w - 1);
      uint8_t v = s[a];
      if (is_max) { for (int32_t i = a + 1; i <= b; ++i) if (s[i] > v) v = s[i]; }
      else { for (int32_t i = a + 1; i <= b; ++i) if (s[i] < v) v = s[i]; }
      t[x] = v;
    }
  }
  for (int32_t y = 0; y < h; ++y) {
    int32_t a = osv_imax(y - ay, 0), b = osv_imin(y - ay + kh - 1, h - 1);
    uint8_t *d = osv_u8_row(*dst, y);
    memcpy(d, tmp + (size_t)a * w, (size_t)w);
    for (int32_t i = a + 1; i <= b; ++i) {
      const uint8_t *t = tmp + (size_t)i * w;
      if (is_max) { for (int32_t x = 0; x < w; ++x) if (t[x] > d[x]) d[x] = t[x]; }
      else { for (int32_t x = 0; x < w; ++x) if (t[x] < d[x]) d[x] = t[x]; }
    }
  }
  return OSV_OK;
}

int osv_erode(const osv_u8 *src, const osv_u8 *dst, int32_t kw, int32_t kh, void *scratch, size_t scratch_bytes) {
  return morph(src, dst, kw, kh, 0, scratch, scratch_bytes);
}
int osv_dilate(const osv_u8 *src, const osv_u8 *dst, int32_t kw, int32_t kh, void *scratch, size_t scratch_bytes) {
  return morph(src, dst, kw, kh, 1, scratch, scratch_bytes);
}

/* ---- blob statistics from a label image --------------------------------- */
int osv_blob_stats(const osv_u16 *labels, int32_t n, osv_blob *blobs) {
  if (!labels || !labels->data || !blobs || n < 0) return OSV_ERR_ARG;
  memset(blobs, 0, ((size_t)n + 1) * sizeof(*blobs));
  for (int32_t l = 1; l <= n; ++l) {
    blobs[l].x0 = labels->width;
    blobs[l].y0 = labels->height;
    blobs[l].x1 = -1;
    blobs[l].y1 = -1;
  }
  for (int32_t y = 0; y < labels->height; ++y) {
    const uint16_t *row = osv_u16_row(*labels, y);
    for (int32_t x = 0; x < labels->width; ++x) {
      int32_t l = row[x];
      if (l == 0 || l > n) continue;
      osv_blob *b = &blobs[l];
      b->area++;
      b->sum_x += (uint32_t)x;
      b->sum_y += (uint32_t)y;
      if (x < b->x0) b->x0 = x;
      if (x > b->x1) b->x1 = x;
      if (y < b->y0) b->y0 = y;
      if (y > b->y1) b->y1 = y;
    }
  }
  for (int32_t l = 1; l <= n; ++l) {
    osv_blob *b = &blobs[l];
    if (!b->area) { b->x0 = b->y0 = 0; continue; }
    b->cx_q8 = (int32_t)((((uint64_t)b->sum_x << 8) + b->area / 2) / b->area);
    b->cy_q8 = (int32_t)((((uint64_t)b->sum_y << 8) + b->area / 2) / b->area);
  }
  return OSV_OK;
}
