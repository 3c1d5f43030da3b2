#include "orgsim/vision/color.h"

/* BT.601 studio-swing coefficients in Q14 (round(c * 16384)). */
#define CY 19077   /* 1.164383 */
#define CVR 26149  /* 1.596027 */
#define CUG 6419   /* 0.391762 */
#define CVG 13320  /* 0.812968 */
#define CUB 33050  /* 2.017232 (does not fit int16; U*CUB still fits 32 bit) */
#define QSHIFT 14
#define QHALF (1 << (QSHIFT - 1))

static inline uint8_t sat_u8(int32_t v) {
  return (uint8_t)(v < 0 ? 0 : (v > 255 ? 255 : v));
}

static int check8(const osv_u8 *a, const osv_u8 *b) {
  if (!a || !b || !a->data || !b->data) return OSV_ERR_ARG;
  if (a->width <= 0 || a->height <= 0) return OSV_ERR_ARG;
  if (a->width != b->width || a->height != b->height) return OSV_ERR_SIZE;
  return OSV_OK;
}

int osv_uyvy_to_rgb(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check8(src, dst);
  if (rc) return rc;
  if (src->width & 1) return OSV_ERR_ARG;
  for (int32_t y = 0; y < src->height; ++y) {
    const uint8_t *s = osv_u8_row(*src, y);
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < src->width; x += 2, s += 4, d += 6) {
      int32_t u = (int32_t)s[0] - 128, v = (int32_t)s[2] - 128;
      int32_t ruv = CVR * v + QHALF;
      int32_t guv = QHALF - CUG * u - CVG * v;
      int32_t buv = CUB * u + QHALF;
      for (int k = 0; k < 2; ++k) {
        int32_t yy = (int32_t)s[1 + 2 * k] - 16;
        if (yy < 0) yy = 0;
        yy *= CY;
        d[3 * k + 0] = sat_u8((yy + ruv) >> QSHIFT);
        d[3 * k + 1] = sat_u8((yy + guv) >> QSHIFT);
        d[3 * k + 2] = sat_u8((yy + buv) >> QSHIFT);
      }
    }
  }
  return OSV_OK;
}

int osv_uyvy_to_grey(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check8(src, dst);
  if (rc) return rc;
  if (src->width & 1) return OSV_ERR_ARG;
  for (int32_t y = 0; y < src->height; ++y) {
    const uint8_t *s = osv_u8_row(*src, y);
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < src->width; ++x) d[x] = s[2 * x + 1];
  }
  return OSV_OK;
}

/* grey = floor((30R + 59G + 11B + 50) / 100), the division done as a
 * multiply by ceil(2^22 / 100) = 41944 and a shift; exact for every
 * numerator up to 25550 (error term 96 * n < 2^22 for n < 43690). */
#define GR (30 * 41944)
#define GG (59 * 41944)
#define GB (11 * 41944)
#define GBIAS (50 * 41944)

int osv_rgb_to_grey(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check8(src, dst);
  if (rc) return rc;
  for (int32_t y = 0; y < src->height; ++y) {
    const uint8_t *s = osv_u8_row(*src, y);
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < src->width; ++x, s += 3)
      d[x] = (uint8_t)(((uint32_t)GR * s[0] + (uint32_t)GG * s[1] + (uint32_t)GB * s[2] + GBIAS) >> 22);
  }
  return OSV_OK;
}

static int check_half(const osv_u8 *src, const osv_u8 *dst) {
  if (!src || !dst || !src->data || !dst->data) return OSV_ERR_ARG;
  if (src->width < 2 || src->height < 2) return OSV_ERR_ARG;
  if (dst->width != src->width / 2 || dst->height != src->height / 2) return OSV_ERR_SIZE;
  return OSV_OK;
}

int osv_downscale2_grey(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check_half(src, dst);
  if (rc) return rc;
  for (int32_t y = 0; y < dst->height; ++y) {
    const uint8_t *a = osv_u8_row(*src, 2 * y), *b = osv_u8_row(*src, 2 * y + 1);
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < dst->width; ++x)
      d[x] = (uint8_t)((a[2 * x] + a[2 * x + 1] + b[2 * x] + b[2 * x + 1] + 2) >> 2);
  }
  return OSV_OK;
}

int osv_downscale2_rgb(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check_half(src, dst);
  if (rc) return rc;
  for (int32_t y = 0; y < dst->height; ++y) {
    const uint8_t *a = osv_u8_row(*src, 2 * y), *b = osv_u8_row(*src, 2 * y + 1);
    uint8_t *d = osv_u8_row(*dst, y);
    for (int32_t x = 0; x < dst->width; ++x)
      for (int c = 0; c < 3; ++c)
        d[3 * x + c] = (uint8_t)((a[6 * x + c] + a[6 * x + 3 + c] + b[6 * x + c] + b[6 * x + 3 + c] + 2) >> 2);
  }
  return OSV_OK;
}

int osv_downscale2_uyvy(const osv_u8 *src, const osv_u8 *dst) {
  int rc = check_half(src, dst);
  if (rc) return rc;
  if (src->width & 3) return OSV_ERR_ARG;
  for (int32_t y = 0; y < dst->height; ++y) {
    const uint8_t *a = osv_u8_row(*src, 2 * y), *b = osv_u8_row(*src, 2 * y + 1);
    uint8_t *d = osv_u8_row(*dst, y);
    /* output pair k <- input bytes 8k .. 8k+7 (two UYVY pairs) of both rows */
    for (int32_t k = 0; k < dst->width / 2; ++k, a += 8, b += 8, d += 4) {
      d[0] = (uint8_t)((a[0] + a[4] + b[0] + b[4] + 2) >> 2);  /* U */
      d[1] = (uint8_t)((a[1] + a[3] + b[1] + b[3] + 2) >> 2);  /* Y of output pixel 2k */
      d[2] = (uint8_t)((a[2] + a[6] + b[2] + b[6] + 2) >> 2);  /* V */
      d[3] = (uint8_t)((a[5] + a[7] + b[5] + b[7] + 2) >> 2);  /* Y of output pixel 2k+1 */
    }
  }
  return OSV_OK;
}
