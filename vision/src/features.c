#include "orgsim/vision/features.h"

#include <string.h>

#include "internal.h"

/* Scratch: 3 int32 planes with the horizontal box sums of Ix^2, Iy^2, IxIy,
 * plus one row each of Ix, Iy. */
size_t osv_harris_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  size_t w = (size_t)width, h = (size_t)height;
  return OSV_ALIGN_SLACK + 3 * w * h * sizeof(int32_t) + 2 * w * sizeof(int16_t);
}

static int32_t sat32(int64_t v) {
  if (v > INT32_MAX) return INT32_MAX;
  if (v < INT32_MIN) return INT32_MIN;
  return (int32_t)v;
}

int osv_harris_response(const osv_u8 *src, const osv_s32 *resp, int32_t block, int32_t k_q16, int32_t shift,
                        void *scratch, size_t scratch_bytes) {
  if (!src || !resp || !src->data || !resp->data || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (resp->width != src->width || resp->height != src->height) return OSV_ERR_SIZE;
  if (block < 1 || block > 15 || !(block & 1) || shift < 0 || shift > 62 || k_q16 < 0 || k_q16 > 65536)
    return OSV_ERR_ARG;
  int32_t w = src->width, h = src->height;
  if (!scratch || scratch_bytes < osv_harris_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  int32_t *sxx = (int32_t *)osv_align_ptr(scratch);
  int32_t *syy = sxx + (size_t)w * h;
  int32_t *sxy = syy + (size_t)w * h;
  int16_t *ix = (int16_t *)(sxy + (size_t)w * h);
  int16_t *iy = ix + w;
  const int32_t r = block / 2, m = r + 1;

  for (int32_t y = 0; y < h; ++y) memset(osv_s32_row(*resp, y), 0, (size_t)w * sizeof(int32_t));
  if (w < 2 * m + 1 || h < 2 * m + 1) return OSV_OK;

  /* Gradients on rows/columns 1..h-2 / 1..w-2 only (no border rule needed),
   * horizontal box sums centred on columns m..w-1-m. */
  for (int32_t y = 1; y < h - 1; ++y) {
    const uint8_t *r0 = osv_u8_row(*src, y - 1), *r1 = osv_u8_row(*src, y), *r2 = osv_u8_row(*src, y + 1);
    for (int32_t x = 1; x < w - 1; ++x) {
      ix[x] = (int16_t)((r0[x + 1] - r0[x - 1]) + 2 * (r1[x + 1] - r1[x - 1]) + (r2[x + 1] - r2[x - 1]));
      iy[x] = (int16_t)((r2[x - 1] - r0[x - 1]) + 2 * (r2[x] - r0[x]) + (r2[x + 1] - r0[x + 1]));
    }
    int32_t *pxx = sxx + (size_t)y * w, *pyy = syy + (size_t)y * w, *pxy = sxy + (size_t)y * w;
    int32_t axx = 0, ayy = 0, axy = 0;
    for (int32_t x = 1; x < 1 + block - 1; ++x) {
      axx += ix[x] * ix[x]; ayy += iy[x] * iy[x]; axy += ix[x] * iy[x];
    }
    for (int32_t c = m; c < w - m; ++c) {
      int32_t xin = c + r, xout = c - r;
      axx += ix[xin] * ix[xin]; ayy += iy[xin] * iy[xin]; axy += ix[xin] * iy[xin];
      pxx[c] = axx; pyy[c] = ayy; pxy[c] = axy;
      axx -= ix[xout] * ix[xout]; ayy -= iy[xout] * iy[xout]; axy -= ix[xout] * iy[xout];
    }
  }
  /* Vertical box sums and the response. */
  for (int32_t y = m; y < h - m; ++y) {
    int32_t *out = osv_s32_row(*resp, y);
    for (int32_t x = m; x < w - m; ++x) {
      int64_t a = 0, c = 0, b = 0;
      for (int32_t j = y - r; j <= y + r; ++j) {
        size_t o = (size_t)j * w + x;
        a += sxx[o]; c += syy[o]; b += sxy[o];
      }
      /* floor(tr^2 * k / 2^16) without overflowing 64 bits */
      uint64_t t2 = (uint64_t)((a + c) * (a + c));
      int64_t kt = (int64_t)((t2 >> 16) * (uint64_t)k_q16 + (((t2 & 0xffffu) * (uint64_t)k_q16) >> 16));
      int64_t rr = a * c - b * b - kt;
      out[x] = sat32(rr >> shift);
    }
  }
  return OSV_OK;
}

int osv_harris_corners(const osv_s32 *resp, int32_t threshold, osv_corner *out, int32_t max_n, int32_t *n) {
  if (!resp || !resp->data || !out || max_n < 0 || !n) return OSV_ERR_ARG;
  int32_t w = resp->width, h = resp->height, cnt = 0;
  for (int32_t y = 0; y < h; ++y) {
    const int32_t *rm = y > 0 ? osv_s32_row(*resp, y - 1) : NULL;
    const int32_t *rc = osv_s32_row(*resp, y);
    const int32_t *rp = y < h - 1 ? osv_s32_row(*resp, y + 1) : NULL;
    for (int32_t x = 0; x < w; ++x) {
      int32_t v = rc[x];
      if (v <= threshold) continue;
      int ok = 1;
      for (int32_t dx = -1; dx <= 1 && ok; ++dx) {
        int32_t xx = x + dx;
        if (xx < 0 || xx >= w) continue;
        if (rm && !(v > rm[xx])) ok = 0;
        if (rp && !(v >= rp[xx])) ok = 0;
      }
      if (x > 0 && !(v > rc[x - 1])) ok = 0;
      if (x < w - 1 && !(v >= rc[x + 1])) ok = 0;
      if (!ok) continue;
      /* sorted insertion (descending, stable) into the top-max_n list */
      int32_t pos = cnt;
      while (pos > 0 && out[pos - 1].response < v) --pos;
      if (pos >= max_n) continue;
      int32_t last = cnt < max_n ? cnt : max_n - 1;
      for (int32_t i = last; i > pos; --i) out[i] = out[i - 1];
      out[pos].x = x; out[pos].y = y; out[pos].response = v;
      if (cnt < max_n) ++cnt;
    }
  }
  *n = cnt;
  return OSV_OK;
}

int osv_feature_centroids(const osv_corner *corners, int32_t n, const osv_rect *rects, int32_t nrects,
                          osv_centroid *out) {
  if ((!corners && n > 0) || (!rects && nrects > 0) || (!out && nrects > 0) || n < 0 || nrects < 0)
    return OSV_ERR_ARG;
  for (int32_t k = 0; k < nrects; ++k) {
    const osv_rect *r = &rects[k];
    int64_t sx = 0, sy = 0;
    int32_t c = 0;
    for (int32_t i = 0; i < n; ++i) {
      if (corners[i].x < r->x || corners[i].x >= r->x + r->w || corners[i].y < r->y || corners[i].y >= r->y + r->h)
        continue;
      sx += corners[i].x; sy += corners[i].y; ++c;
    }
    out[k].count = c;
    out[k].cx_q8 = c ? (int32_t)(((sx << 8) + c / 2) / c) : 0;
    out[k].cy_q8 = c ? (int32_t)(((sy << 8) + c / 2) / c) : 0;
  }
  return OSV_OK;
}
