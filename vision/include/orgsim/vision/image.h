/* orgsim vision library: image views, status codes, scratch helpers.
 *
 * C99, integer/fixed-point only, no allocation. Every kernel works on
 * caller-owned memory described by a view (pointer + size + stride), so a
 * window of a larger frame or a 2D-DMA'd buffer can be processed in place
 * without copies. Kernels never read or write outside the views they get.
 */
#ifndef ORGSIM_VISION_IMAGE_H
#define ORGSIM_VISION_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes returned by kernels (0 = success). */
enum {
  OSV_OK = 0,
  OSV_ERR_ARG = -1,      /* null pointer, bad size, bad parameter */
  OSV_ERR_SIZE = -2,     /* views disagree in size */
  OSV_ERR_SCRATCH = -3,  /* scratch buffer too small */
  OSV_ERR_OVERFLOW = -4  /* more labels/regions than the output type holds */
};

/* 8-bit view. What a "pixel" is depends on the kernel: grey/mask = 1 byte,
 * RGB888 = 3 bytes (R, G, B), UYVY = 2 bytes per pixel (U0 Y0 V0 Y1 for a
 * pixel pair). width/height are in pixels, stride is in BYTES between the
 * starts of consecutive rows. */
typedef struct {
  uint8_t *data;
  int32_t width;
  int32_t height;
  int32_t stride;
} osv_u8;

/* 16-bit views; stride in ELEMENTS (not bytes). */
typedef struct {
  int16_t *data;
  int32_t width;
  int32_t height;
  int32_t stride;
} osv_s16;

typedef struct {
  uint16_t *data;
  int32_t width;
  int32_t height;
  int32_t stride;
} osv_u16;

/* 32-bit view; stride in ELEMENTS. */
typedef struct {
  int32_t *data;
  int32_t width;
  int32_t height;
  int32_t stride;
} osv_s32;

/* Bytes per pixel for the 8-bit formats. */
#define OSV_BPP_GREY 1
#define OSV_BPP_RGB 3
#define OSV_BPP_UYVY 2

/* Construct views. */
static inline osv_u8 osv_u8_view(void *data, int32_t w, int32_t h, int32_t stride) {
  osv_u8 v;
  v.data = (uint8_t *)data; v.width = w; v.height = h; v.stride = stride;
  return v;
}
static inline osv_s16 osv_s16_view(int16_t *data, int32_t w, int32_t h, int32_t stride) {
  osv_s16 v;
  v.data = data; v.width = w; v.height = h; v.stride = stride;
  return v;
}
static inline osv_u16 osv_u16_view(uint16_t *data, int32_t w, int32_t h, int32_t stride) {
  osv_u16 v;
  v.data = data; v.width = w; v.height = h; v.stride = stride;
  return v;
}
static inline osv_s32 osv_s32_view(int32_t *data, int32_t w, int32_t h, int32_t stride) {
  osv_s32 v;
  v.data = data; v.width = w; v.height = h; v.stride = stride;
  return v;
}

/* Window (x, y, w, h) of an 8-bit view whose pixels are bpp bytes wide.
 * No bounds clipping: the caller keeps the window inside the parent. For
 * UYVY keep x even. */
static inline osv_u8 osv_u8_window(osv_u8 img, int32_t x, int32_t y, int32_t w, int32_t h,
                                   int32_t bpp) {
  return osv_u8_view(img.data + (ptrdiff_t)y * img.stride + (ptrdiff_t)x * bpp, w, h, img.stride);
}
static inline osv_u16 osv_u16_window(osv_u16 img, int32_t x, int32_t y, int32_t w, int32_t h) {
  return osv_u16_view(img.data + (ptrdiff_t)y * img.stride + x, w, h, img.stride);
}

/* Row pointers. */
static inline uint8_t *osv_u8_row(osv_u8 img, int32_t y) { return img.data + (ptrdiff_t)y * img.stride; }
static inline int16_t *osv_s16_row(osv_s16 img, int32_t y) { return img.data + (ptrdiff_t)y * img.stride; }
static inline uint16_t *osv_u16_row(osv_u16 img, int32_t y) { return img.data + (ptrdiff_t)y * img.stride; }
static inline int32_t *osv_s32_row(osv_s32 img, int32_t y) { return img.data + (ptrdiff_t)y * img.stride; }

/* Integer square roots: floor and round-to-nearest. */
uint32_t osv_isqrt32(uint32_t n);
uint32_t osv_isqrt64(uint64_t n);
uint32_t osv_isqrt64_round(uint64_t n);

#ifdef __cplusplus
}
#endif

#endif
