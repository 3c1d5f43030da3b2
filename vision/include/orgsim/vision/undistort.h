/* Camera undistortion through a precomputed integer remap table. */
#ifndef ORGSIM_VISION_UNDISTORT_H
#define ORGSIM_VISION_UNDISTORT_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One destination pixel: source position (x + fx / 2^b, y + fy / 2^b),
 * x, y = floor of the source coordinate (may lie outside the source). */
typedef struct {
  int16_t x, y;
  uint8_t fx, fy;
} osv_remap_entry;

typedef struct {
  int32_t width, height; /* destination size */
  int32_t frac_bits;     /* b, 0..8 */
  const osv_remap_entry *map; /* width * height entries, row-major */
} osv_remap_table;

/* Bilinear remap: dst = sum of the 4 source taps weighted
 * (2^b - fx)(2^b - fy), fx (2^b - fy), ... in Q(2b), rounded half up; taps
 * outside src read `border`. dst size must equal the table size. Grey and
 * RGB888. */
int osv_remap_grey(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t, uint8_t border);
int osv_remap_rgb(const osv_u8 *src, const osv_u8 *dst, const osv_remap_table *t, uint8_t border);

/* Serialised table ("OSVRMAP1", then little-endian uint32 width, height,
 * frac_bits, then width*height entries of int16 x, int16 y, uint8 fx,
 * uint8 fy), as written by the osv-calibrate host tool. Parses in place
 * (blob must stay alive, 2-byte aligned, little-endian host). */
#define OSV_REMAP_HEADER_BYTES 20
int osv_remap_table_parse(const void *blob, size_t bytes, osv_remap_table *t);

#ifdef __cplusplus
}
#endif

#endif
