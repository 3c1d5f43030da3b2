/* Harris corners and per-region feature centroids (thesis 6.2.2). */
#ifndef ORGSIM_VISION_FEATURES_H
#define ORGSIM_VISION_FEATURES_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Harris response R = det(M) - k trace(M)^2 with M the block x block
 * (odd, 1..15) box sum of [Ix^2 IxIy; IxIy Iy^2], Ix/Iy the 3x3 Sobel
 * gradients. Exact integer arithmetic: M in int32, R in int64 with k in
 * Q16 (k = k_q16 / 65536, 0..65536; 0.04 -> 2621; floor(k tr^2) exact);
 * resp = R >> shift, saturated to int32. Pixels closer than block/2 + 1
 * to the view border get 0 (their window would need gradients that depend
 * on a border rule). */
size_t osv_harris_scratch_bytes(int32_t width, int32_t height);
int osv_harris_response(const osv_u8 *src, const osv_s32 *resp, int32_t block, int32_t k_q16, int32_t shift,
                        void *scratch, size_t scratch_bytes);

typedef struct {
  int32_t x, y;
  int32_t response;
} osv_corner;

/* Corners: resp > threshold and a 3x3 local maximum (strictly greater than
 * the 4 neighbours before it in raster order, >= the 4 after, so a plateau
 * yields one corner). Keeps the strongest max_n, sorted by response
 * descending (ties: raster order). *n = number kept. */
int osv_harris_corners(const osv_s32 *resp, int32_t threshold, osv_corner *out, int32_t max_n, int32_t *n);

typedef struct {
  int32_t x, y, w, h;
} osv_rect;

typedef struct {
  int32_t count;
  int32_t cx_q8, cy_q8; /* round(256 * mean); 0 when count == 0 */
} osv_centroid;

/* Centroid of the corners inside each rectangle (a corner may count in
 * several overlapping rectangles). */
int osv_feature_centroids(const osv_corner *corners, int32_t n, const osv_rect *rects, int32_t nrects,
                          osv_centroid *out);

#ifdef __cplusplus
}
#endif

#endif
