#include "orgsim/vision/gradient.h"

#include <string.h>

#include "internal.h"

/* Sobel of one row given the (already clamped) rows above, at and below. */
static void sobel_row(const uint8_t *r0, const uint8_t *r1, const uint8_t *r2, int32_t w,
                      int16_t *gx, int16_t *gy) {
  for (int32_t x = 0; x < w; ++x) {
    int32_t xm = x > 0 ? x - 1 : 0, xp = x < w - 1 ? x + 1 : w - 1;
    if (gx)
      gx[x] = (int16_t)((r0[xp] - r0[xm]) + 2 * (r1[xp] - r1[xm]) + (r2[xp] - r2[xm]));
    if (gy)
      gy[x] = (int16_t)((r2[xm] - r0[xm]) + 2 * (r2[x] - r0[x]) + (r2[xp] - r0[xp]));
  }
}

int osv_sobel(const osv_u8 *src, const osv_s16 *gx, const osv_s16 *gy) {
  if (!src || !src->data || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (!gx && !gy) return OSV_ERR_ARG;
  if (gx && (!gx->data || gx->width != src->width || gx->height != src->height)) return OSV_ERR_SIZE;
  if (gy && (!gy->data || gy->width != src->width || gy->height != src->height)) return OSV_ERR_SIZE;
  int32_t h = src->height;
  for (int32_t y = 0; y < h; ++y) {
    const uint8_t *r0 = osv_u8_row(*src, y > 0 ? y - 1 : 0);
    const uint8_t *r1 = osv_u8_row(*src, y);
    const uint8_t *r2 = osv_u8_row(*src, y < h - 1 ? y + 1 : h - 1);
    sobel_row(r0, r1, r2, src->width, gx ? osv_s16_row(*gx, y) : NULL, gy ? osv_s16_row(*gy, y) : NULL);
  }
  return OSV_OK;
}

static int check_mag(const osv_s16 *gx, const osv_s16 *gy, const osv_u16 *dst) {
  if (!gx || !gy || !dst || !gx->data || !gy->data || !dst->data) return OSV_ERR_ARG;
  if (gx->width != gy->width || gx->height != gy->height || dst->width != gx->width ||
      dst->height != gx->height)
    return OSV_ERR_SIZE;
  return OSV_OK;
}

int osv_grad_mag_l1(const osv_s16 *gx, const osv_s16 *gy, const osv_u16 *dst) {
  int rc = check_mag(gx, gy, dst);
  if (rc) return rc;
  for (int32_t y = 0; y < gx->height; ++y) {
    const int16_t *a = osv_s16_row(*gx, y), *b = osv_s16_row(*gy, y);
    uint16_t *d = osv_u16_row(*dst, y);
    for (int32_t x = 0; x < gx->width; ++x) d[x] = (uint16_t)(osv_iabs(a[x]) + osv_iabs(b[x]));
  }
  return OSV_OK;
}

int osv_grad_mag_l2(const osv_s16 *gx, const osv_s16 *gy, const osv_u16 *dst) {
  int rc = check_mag(gx, gy, dst);
  if (rc) return rc;
  for (int32_t y = 0; y < gx->height; ++y) {
    const int16_t *a = osv_s16_row(*gx, y), *b = osv_s16_row(*gy, y);
    uint16_t *d = osv_u16_row(*dst, y);
    for (int32_t x = 0; x < gx->width; ++x) {
      uint32_t n = (uint32_t)(a[x] * a[x]) + (uint32_t)(b[x] * b[x]);
      d[x] = (uint16_t)osv_isqrt64_round(n);
    }
  }
  return OSV_OK;
}

/* ---- Canny ---------------------------------------------------------------
 * Scratch layout: map (w+2)*(h+2) bytes with a 1-pixel frame; 3 magnitude
 * rows of (w+2) int32 with zero ends; 2 rows each of dx, dy; the hysteresis
 * stack (one int32 map offset per pixel at most: a pixel is pushed only when
 * it turns from candidate into edge). Map codes: 0 candidate, 1 no edge,
 * 2 edge. */
size_t osv_canny_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  size_t w = (size_t)width, h = (size_t)height;
  return OSV_ALIGN_SLACK + osv_align4((w + 2) * (h + 2)) + 3 * (w + 2) * sizeof(int32_t) +
         4 * w * sizeof(int16_t) + w * h * sizeof(int32_t);
}

#define TG22 13573 /* round(tan(22.5 deg) * 2^15) */

int osv_canny(const osv_u8 *src, const osv_u8 *dst, int32_t low, int32_t high, int l2,
              void *scratch, size_t scratch_bytes) {
  if (!src || !dst || !src->data || !dst->data || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (dst->width != src->width || dst->height != src->height) return OSV_ERR_SIZE;
  int32_t w = src->width, h = src->height;
  if (!scratch || scratch_bytes < osv_canny_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  if (low > high) { int32_t t = low; low = high; high = t; }
  if (low < 0) low = -1;
  if (l2) {
    if (low > 32767) low = 32767;
    if (high > 32767) high = 32767;
    if (low > 0) low *= low;
    if (high > 0) high *= high;
  }

  uint8_t *p = osv_align_ptr(scratch);
  const int32_t ms = w + 2; /* map stride */
  uint8_t *map = p;
  p += osv_align4((size_t)ms * (size_t)(h + 2));
  int32_t *magbuf = (int32_t *)p;
  p += 3 * (size_t)ms * sizeof(int32_t);
  int16_t *dxb = (int16_t *)p;
  int16_t *dyb = dxb + 2 * (size_t)w;
  p += 4 * (size_t)w * sizeof(int16_t);
  int32_t *stack = (int32_t *)p;
  int32_t sp = 0;

  memset(map, 1, (size_t)ms);                            /* top frame row */
  memset(map + (size_t)ms * (size_t)(h + 1), 1, (size_t)ms); /* bottom frame row */
  memset(magbuf, 0, 3 * (size_t)ms * sizeof(int32_t));

  /* Row i of the image goes to ring slot i % 3 (mag) and i % 2 (dx, dy);
   * NMS of row i-1 runs once row i is known (zero row past the end). */
  for (int32_t i = 0; i <= h; ++i) {
    int32_t *mag_i = magbuf + (size_t)(i % 3) * ms + 1;
    if (i < h) {
      int16_t *dx = dxb + (size_t)(i & 1) * w, *dy = dyb + (size_t)(i & 1) * w;
      const uint8_t *r0 = osv_u8_row(*src, i > 0 ? i - 1 : 0);
      const uint8_t *r1 = osv_u8_row(*src, i);
      const uint8_t *r2 = osv_u8_row(*src, i < h - 1 ? i + 1 : h - 1);
      sobel_row(r0, r1, r2, w, dx, dy);
      for (int32_t x = 0; x < w; ++x)
        mag_i[x] = l2 ? (int32_t)dx[x] * dx[x] + (int32_t)dy[x] * dy[x] : osv_iabs(dx[x]) + osv_iabs(dy[x]);
    } else {
      for (int32_t x = 0; x < w; ++x) mag_i[x] = 0;
    }
    if (i == 0) continue;

    int32_t r = i - 1; /* row under non-maximum suppression */
    const int32_t *mp = r > 0 ? magbuf + (size_t)((r - 1) % 3) * ms + 1 : NULL;
    const int32_t *mc = magbuf + (size_t)(r % 3) * ms + 1;
    const int32_t *mn = mag_i; /* row r+1 (zeros past the end) */
    const int16_t *dx = dxb + (size_t)(r & 1) * w, *dy = dyb + (size_t)(r & 1) * w;
    uint8_t *mrow = map + (size_t)(r + 1) * ms + 1;
    mrow[-1] = 1;
    mrow[w] = 1;
    for (int32_t x = 0; x < w; ++x) {
      int32_t m = mc[x];
      int keep = 0;
      if (m > low) {
        int32_t xs = dx[x], ys = dy[x];
        int32_t ax = osv_iabs(xs);
        int32_t ay = osv_iabs(ys) << 15;
        int32_t tg22x = ax * TG22;
        int32_t prev_x = x > 0 ? mc[x - 1] : 0, next_x = x < w - 1 ? mc[x + 1] : 0;
        if (ay < tg22x) {
          keep = m > prev_x && m >= next_x;
        } else {
          int32_t tg67x = tg22x + (ax << 16);
          if (ay > tg67x) {
            int32_t up = mp ? mp[x] : 0;
            keep = m > up && m >= mn[x];
          } else {
            int32_t s = (xs ^ ys) < 0 ? -1 : 1;
            int32_t xu = x - s, xd = x + s;
            int32_t up = (mp && xu >= 0 && xu < w) ? mp[xu] : 0;
            int32_t dn = (xd >= 0 && xd < w) ? mn[xd] : 0;
            keep = m > up && m > dn;
          }
        }
      }
      if (!keep) {
        mrow[x] = 1;
      } else if (m > high) {
        mrow[x] = 2;
        stack[sp++] = (int32_t)(mrow + x - map);
      } else {
        mrow[x] = 0;
      }
    }
  }

  /* Hysteresis: grow edges from the strong pixels through candidates. */
  while (sp > 0) {
    int32_t o = stack[--sp];
    int32_t nb[8] = {o - 1, o + 1, o - ms - 1, o - ms, o - ms + 1, o + ms - 1, o + ms, o + ms + 1};
    for (int k = 0; k < 8; ++k) {
      if (map[nb[k]] == 0) {
        map[nb[k]] = 2;
        stack[sp++] = nb[k];
      }
    }
  }

  for (int32_t y = 0; y < h; ++y) {
    const uint8_t *mrow = map + (size_t)(y + 1) * ms + 1;
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < w; ++x) d[x] = mrow[x] == 2 ? 255 : 0;
  }
  return OSV_OK;
}

/* ---- integer atan2 ----------------------------------------------------- */
/* atan(2^-i) in degrees * 2^16. */
static const int32_t ATAN_TAB[22] = {2949120, 1740967, 919879, 466945, 234379, 117304, 58666, 29335,
                                     14668,   7334,    3667,   1833,   917,    458,    229,    115,
                                     57,      29,      14,     7,      4,      2};

int32_t osv_atan2_cdeg(int64_t y, int64_t x) {
  if (x == 0 && y == 0) return 0;
  int32_t base = 0; /* degrees * 2^16 */
  if (x < 0) { /* rotate by 180 degrees into the right half plane */
    base = y >= 0 ? 180 * 65536 : -180 * 65536;
    x = -x;
    y = -y;
  }
  /* normalise so that max(|x|, |y|) lies in [2^28, 2^29); the CORDIC gain
   * (1.647) keeps x below 2^31 */
  int64_t m = x > (y < 0 ? -y : y) ? x : (y < 0 ? -y : y);
  while (m >= ((int64_t)1 << 29)) { x >>= 1; y = y >= 0 ? y >> 1 : -((-y) >> 1); m >>= 1; }
  while (m < ((int64_t)1 << 28)) { x *= 2; y *= 2; m *= 2; }
  int32_t xi = (int32_t)x, yi = (int32_t)y, ang = 0;
  for (int i = 0; i < 22 && yi != 0; ++i) {
    int32_t xs = xi >> i; /* xi >= 0 */
    int32_t ys = yi >= 0 ? yi >> i : -((-yi) >> i);
    if (yi > 0) { xi += ys; yi -= xs; ang += ATAN_TAB[i]; }
    else { xi -= ys; yi += xs; ang -= ATAN_TAB[i]; }
  }
  int64_t deg16 = (int64_t)base + ang;                  /* degrees * 2^16 */
  int64_t num = deg16 * 100;                            /* centidegrees * 2^16 */
  int32_t cd = (int32_t)(num >= 0 ? (num + 32768) >> 16 : -((-num + 32768) >> 16));
  if (cd <= -18000) cd += 36000;
  if (cd > 18000) cd -= 36000;
  return cd;
}

/* ---- colour gradient ---------------------------------------------------- */
int osv_color_gradient(const osv_u8 *rgb, const osv_u16 *dst) {
  if (!dst) return OSV_ERR_ARG;
  return osv_color_gradient_dir(rgb, dst, NULL);
}

int osv_color_gradient_dir(const osv_u8 *rgb, const osv_u16 *dst, const osv_s16 *dir) {
  if (!rgb || !rgb->data || rgb->width <= 0 || rgb->height <= 0 || (!dst && !dir)) return OSV_ERR_ARG;
  if (dst && (!dst->data || dst->width != rgb->width || dst->height != rgb->height)) return OSV_ERR_SIZE;
  if (dir && (!dir->data || dir->width != rgb->width || dir->height != rgb->height)) return OSV_ERR_SIZE;
  int32_t w = rgb->width, h = rgb->height;
  for (int32_t y = 0; y < h; ++y) {
    const uint8_t *r0 = osv_u8_row(*rgb, y > 0 ? y - 1 : 0);
    const uint8_t *r1 = osv_u8_row(*rgb, y);
    const uint8_t *r2 = osv_u8_row(*rgb, y < h - 1 ? y + 1 : h - 1);
    uint16_t *d = dst ? osv_u16_row(*dst, y) : NULL;
    int16_t *o = dir ? osv_s16_row(*dir, y) : NULL;
    for (int32_t x = 0; x < w; ++x) {
      int32_t xm = 3 * (x > 0 ? x - 1 : 0), xc = 3 * x, xp = 3 * (x < w - 1 ? x + 1 : w - 1);
      int32_t gxx = 0, gyy = 0, gxy = 0;
      for (int c = 0; c < 3; ++c) {
        int32_t gx = (r0[xp + c] - r0[xm + c]) + 2 * (r1[xp + c] - r1[xm + c]) + (r2[xp + c] - r2[xm + c]);
        int32_t gy = (r2[xm + c] - r0[xm + c]) + 2 * (r2[xc + c] - r0[xc + c]) + (r2[xp + c] - r0[xp + c]);
        gxx += gx * gx;
        gyy += gy * gy;
        gxy += gx * gy;
      }
      int64_t dxy = (int64_t)gxx - gyy;
      if (d) {
        uint64_t disc = (uint64_t)(dxy * dxy) + 4 * (uint64_t)((int64_t)gxy * gxy);
        uint64_t s2 = (uint64_t)gxx + (uint64_t)gyy + osv_isqrt64_round(disc); /* = 2 F_max (+-1/2) */
        /* sqrt(s2 / 2) rounded, via floor(sqrt(8 s2)) = floor(4 sqrt(F)) */
        uint32_t q = osv_isqrt64(8 * s2);
        d[x] = (uint16_t)((q + 2) >> 2);
      }
      if (o) {
        int32_t a = osv_atan2_cdeg(2 * (int64_t)gxy, dxy); /* (-18000, 18000] */
        o[x] = (int16_t)(a >= 0 ? (a + 1) / 2 : -((-a) / 2)); /* half, rounded; keeps (-9000, 9000] */
      }
    }
  }
  return OSV_OK;
}
