/* Segmentation: region growing, small-segment removal, colour blob masks,
 * erosion/dilation, connected-component labelling with blob statistics. */
#ifndef ORGSIM_VISION_SEGMENT_H
#define ORGSIM_VISION_SEGMENT_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Per-region statistics. Arrays of these are indexed by label; entry 0
 * (label 0 = "no region"/background) is zeroed. sum[] holds the channel sums
 * (grey: sum[0] only), so mean = sum / area. */
typedef struct {
  uint32_t area;
  uint32_t sum[3];
} osv_region;

/* Region growing with 8-adjacency (thesis 4.2.5). Pixels are visited in
 * raster order; every unlabelled pixel seeds a new region (labels 1, 2, ...
 * in raster order of their first pixel), which grows breadth-first: the
 * pixel taken from the queue looks at its 8 neighbours in the order
 * NW, N, NE, W, E, SW, S, SE, and an unlabelled neighbour joins when its
 * value differs from the CURRENT region mean by at most thr:
 *   |v * n - S| <= thr * n  (n = region area so far, S = region sum),
 * an exact integer form of |v - S/n| <= thr. Colour: the test must hold for
 * R, G and B. labels: same size as src. regions (may be NULL) has room for
 * cap entries (labels 0..cap-1); more regions than cap-1 (or 65535) gives
 * OSV_ERR_OVERFLOW. Images up to 2^23 pixels. */
size_t osv_region_grow_scratch_bytes(int32_t width, int32_t height);
int osv_region_grow_grey(const osv_u8 *src, const osv_u16 *labels, int32_t thr, osv_region *regions,
                         int32_t cap, int32_t *nregions, void *scratch, size_t scratch_bytes);
int osv_region_grow_rgb(const osv_u8 *src, const osv_u16 *labels, int32_t thr, osv_region *regions,
                        int32_t cap, int32_t *nregions, void *scratch, size_t scratch_bytes);

/* Small-segment removal: every region with area < min_area is merged into
 * the region of the pixel directly above its first (raster-order) pixel, or
 * left of it on the top row; chains resolve to the first large region. A
 * small region containing the top-left pixel has no such neighbour and is
 * kept. Labels must be numbered 1..nregions (as produced above or by
 * osv_label). Surviving labels are renumbered 1..n' keeping their order;
 * labels and regions (nregions+1 entries, area and sums) are updated in
 * place, *nout = n'. */
size_t osv_regions_merge_small_scratch_bytes(int32_t nregions);
int osv_regions_merge_small(const osv_u16 *labels, osv_region *regions, int32_t nregions,
                            uint32_t min_area, int32_t *nout, void *scratch, size_t scratch_bytes);

/* Colour window on YUV (inclusive bounds). */
typedef struct {
  uint8_t y_min, y_max;
  uint8_t u_min, u_max;
  uint8_t v_min, v_max;
} osv_yuv_range;

/* Colour blob mask on UYVY (thesis 4.2.6): mask = 255 where the pixel's Y
 * and its pair's U, V are inside the window, else 0. Width even. */
int osv_blob_mask_uyvy(const osv_u8 *uyvy, const osv_yuv_range *range, const osv_u8 *mask);

/* Grey erosion (min) / dilation (max) over a kw x kh rectangle anchored at
 * (kw/2, kh/2); the window is clipped to the image (same as OpenCV's default
 * border for erode/dilate). Separable: a horizontal pass into scratch and a
 * vertical pass into dst, so dst may be src. */
size_t osv_morph_scratch_bytes(int32_t width, int32_t height);
int osv_erode(const osv_u8 *src, const osv_u8 *dst, int32_t kw, int32_t kh, void *scratch,
              size_t scratch_bytes);
int osv_dilate(const osv_u8 *src, const osv_u8 *dst, int32_t kw, int32_t kh, void *scratch,
               size_t scratch_bytes);

/* Blob statistics: area, inclusive bounding box, coordinate sums and the
 * centroid in Q8 (round(256 * sum / area)). */
typedef struct {
  uint32_t area;
  int32_t x0, y0, x1, y1;
  uint32_t sum_x, sum_y;
  int32_t cx_q8, cy_q8;
} osv_blob;

/* Connected-component labelling of a mask (nonzero = foreground) with 4- or
 * 8-connectivity. Labels 1..n in raster order of each component's first
 * pixel, 0 = background. blobs (may be NULL) has room for cap entries
 * (index = label, blobs[0] zeroed). More than cap-1 (or 65535) components
 * gives OSV_ERR_OVERFLOW. */
size_t osv_label_scratch_bytes(int32_t width, int32_t height);
int osv_label(const osv_u8 *mask, const osv_u16 *labels, int connectivity, osv_blob *blobs, int32_t cap,
              int32_t *nblobs, void *scratch, size_t scratch_bytes);

/* Statistics of the pixels with label l (1..n) of a label image (for
 * instance after osv_regions_merge_small). blobs has n+1 entries. */
int osv_blob_stats(const osv_u16 *labels, int32_t n, osv_blob *blobs);

#ifdef __cplusplus
}
#endif

#endif
