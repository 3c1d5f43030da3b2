#include "orgsim/vision/undistort.h"

#include <string.h>

static int check(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t) {
  if (!src || !dst || !t || !src->data || !dst->data || !t->map) return OSV_ERR_ARG;
  if (t->frac_bits < 0 || t->frac_bits > 8 || src->width <= 0 || src->height <= 0) return OSV_ERR_ARG;
  if (dst->width != t->width || dst->height != t->height) return OSV_ERR_SIZE;
  return OSV_OK;
}

static int remap(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t, uint8_t border, int bpp) {
  int rc = check(src, dst, t);
  if (rc) return rc;
  const int b = t->frac_bits;
  const int32_t one = 1 << b, sh = 2 * b, half = sh ? 1 << (sh - 1) : 0;
  const int32_t sw = src->width, shh = src->height;
  for (int32_t y = 0; y < t->height; ++y) {
    const osv_remap_entry *e = t->map + (size_t)y * t->width;
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < t->width; ++x, ++e, d += bpp) {
      int32_t sx = e->x, sy = e->y;
      int32_t fx = e->fx, fy = e->fy;
      int32_t w00 = (one - fx) * (one - fy), w01 = fx * (one - fy), w10 = (one - fx) * fy, w11 = fx * fy;
      int in_x0 = sx >= 0 && sx < sw, in_x1 = sx + 1 >= 0 && sx + 1 < sw;
      int in_y0 = sy >= 0 && sy < shh, in_y1 = sy + 1 >= 0 && sy + 1 < shh;
      const uint8_t *r0 = in_y0 ? osv_u8_row(*src, sy) : NULL;
      const uint8_t *r1 = in_y1 ? osv_u8_row(*src, sy + 1) : NULL;
      for (int c = 0; c < bpp; ++c) {
        int32_t p00 = (r0 && in_x0) ? r0[sx * bpp + c] : border;
        int32_t p01 = (r0 && in_x1) ? r0[(sx + 1) * bpp + c] : border;
        int32_t p10 = (r1 && in_x0) ? r1[sx * bpp + c] : border;
        int32_t p11 = (r1 && in_x1) ? r1[(sx + 1) * bpp + c] : border;
        d[c] = (uint8_t)((w00 * p00 + w01 * p01 + w10 * p10 + w11 * p11 + half) >> sh);
      }
    }
  }
  return OSV_OK;
}

int osv_remap_grey(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t, uint8_t border) {
  return remap(src, dst, t, border, 1);
}
int osv_remap_rgb(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t, uint8_t border) {
  return remap(src, dst, t, border, 3);
}

static uint32_t rd32le(const uint8_t *p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

int osv_remap_table_parse(const void *blob, size_t bytes, osv_remap_table *t) {
  const uint8_t *p = (const uint8_t *)blob;
  if (!p || !t || bytes < OSV_REMAP_HEADER_BYTES) return OSV_ERR_ARG;
  if (memcmp(p, "OSVRMAP1", 8) != 0) return OSV_ERR_ARG;
  if (((uintptr_t)p & 1u) != 0) return OSV_ERR_ARG;
  uint32_t w = rd32le(p + 8), h = rd32le(p + 12), fb = rd32le(p + 16);
  if (w == 0 || h == 0 || w > 65535 || h > 65535 || fb > 8) return OSV_ERR_ARG;
  if ((uint64_t)w * h * sizeof(osv_remap_entry) > bytes - OSV_REMAP_HEADER_BYTES) return OSV_ERR_SIZE;
  t->width = (int32_t)w;
  t->height = (int32_t)h;
  t->frac_bits = (int32_t)fb;
  t->map = (const osv_remap_entry *)(const void *)(p + OSV_REMAP_HEADER_BYTES);
  return OSV_OK;
}
