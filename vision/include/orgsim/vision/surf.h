/* SURF (Bay, Tuytelaars, Van Gool, ECCV 2006; Bay, Ess, Tuytelaars, Van
 * Gool, CVIU 2008): box-filter Hessian detector, Haar-wavelet orientation
 * and 64-value descriptor, U-SURF; nearest-neighbour matching with a
 * distance-ratio test; RANSAC homography. Two implementations with one
 * structure and one API: osv_surf_float_* (plain C float, what a Blackfin
 * runs with soft float) and osv_surf_fixed_* (integer only). Both read the
 * same exact uint32 integral image. Formats and error analysis:
 * docs/vision.md, "SURF".
 */
#ifndef ORGSIM_VISION_SURF_H
#define ORGSIM_VISION_SURF_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 32-bit unsigned view (integral image); stride in ELEMENTS. */
typedef struct {
  uint32_t *data;
  int32_t width;
  int32_t height;
  int32_t stride;
} osv_u32;

static inline osv_u32 osv_u32_view(uint32_t *data, int32_t w, int32_t h, int32_t stride) {
  osv_u32 v;
  v.data = data; v.width = w; v.height = h; v.stride = stride;
  return v;
}

/* Integral image with a zero first row and column: ii is (w+1) x (h+1),
 * ii(x, y) = sum of src over [0, x) x [0, y). Exact for w * h <= 2^24
 * (255 * 2^24 < 2^32); larger sources -> OSV_ERR_ARG. */
int osv_surf_integral(const osv_u8 *src, const osv_u32 *ii);

/* ---- parameters and keypoints (shared by both implementations) -------- */

typedef struct {
  int32_t octaves;   /* 1..4 */
  int32_t intervals; /* filter sizes per octave, 3..6 (Bay: 4) */
  int32_t init_step; /* sampling step of octave 0, 1..4; doubles per octave */
  int32_t threshold; /* det(H) threshold, > 0, in response units (below) */
  int32_t upright;   /* nonzero: U-SURF (no orientation, angle 0) */
} osv_surf_params;

/* octaves 4, intervals 4, init_step 1, threshold 100, upright 0. */
void osv_surf_default_params(osv_surf_params *p);

/* Filter size of octave o (0-based), interval i (0-based):
 * L = 3 * ((i + 1) * 2^(o + 1) + 1): 9 15 21 27, 15 27 39 51, 27 51 75 99,
 * 51 99 147 195. Scale s = 1.2 L / 9. */
int32_t osv_surf_filter_size(int32_t octave, int32_t interval);

typedef struct {
  int32_t x_q16, y_q16;  /* position in pixels, Q16.16 (pixel centres at integers) */
  int32_t scale_q16;     /* s = 1.2 L / 9 (L interpolated), Q16.16 */
  int32_t angle_cdeg;    /* orientation, centidegrees (-18000, 18000], from +x towards +y
                            (image y down); 0 for U-SURF */
  int32_t response;      /* det(H) at the detected sample, Q16 response units */
  int8_t laplacian;      /* sign of Dxx + Dyy at the sample: +1 (dark blob) or -1 */
  uint8_t octave;        /* 0-based */
  uint8_t interval;      /* 0-based, 1..intervals-2 */
  uint8_t reserved;
} osv_surf_kp;

#define OSV_SURF_DESC 64

/* Response units: image grey levels 0..255, box-filter sums divided by L^2
 * (Bay's normalisation); det = Dxx Dyy - (0.9 Dxy)^2. This is OpenCV's
 * hessianThreshold scale. */

/* Work memory of osv_surf_float / osv_surf_fixed for a w x h image: the
 * integral image plus 3 response layers of octave 0 (alignment slack
 * included). 0 for invalid arguments. */
size_t osv_surf_scratch_bytes(int32_t width, int32_t height, const osv_surf_params *p);
/* Work memory of the detect stage alone (the 3 response layers). */
size_t osv_surf_detect_scratch_bytes(int32_t width, int32_t height, const osv_surf_params *p);

/* Whole pipeline: integral image, detection, orientation (unless
 * upright), descriptors (desc may be NULL: keypoints only). Keeps at most
 * cap keypoints: when more are found, a new one replaces the weakest kept
 * one if it is stronger. *n = number kept. desc receives n * 64 values. */
int osv_surf_float(const osv_u8 *src, const osv_surf_params *p, osv_surf_kp *kps, int32_t cap, int32_t *n,
                   float *desc, void *scratch, size_t scratch_bytes);
int osv_surf_fixed(const osv_u8 *src, const osv_surf_params *p, osv_surf_kp *kps, int32_t cap, int32_t *n,
                   int16_t *desc, void *scratch, size_t scratch_bytes);

/* Stages (ii from osv_surf_integral of the w x h source). */
int osv_surf_float_detect(const osv_u32 *ii, const osv_surf_params *p, osv_surf_kp *kps, int32_t cap,
                          int32_t *n, void *scratch, size_t scratch_bytes);
int osv_surf_fixed_detect(const osv_u32 *ii, const osv_surf_params *p, osv_surf_kp *kps, int32_t cap,
                          int32_t *n, void *scratch, size_t scratch_bytes);
/* A response layer computed elsewhere (an FPGA, docs/rtl.md): det(H) in
 * Q16 (osv_surf_fixed_hessian's) for filter size L at the samples (j *
 * step, i * step), i0 <= i <= i1, j0 <= j <= j1, into layer[i * cols + j].
 * Returns 1 when it did, 0 to have the caller compute the layer, < 0 on an
 * error. */
typedef int (*osv_surf_layer_fn)(void *ctx, const osv_u32 *ii, int32_t L, int32_t step, int32_t i0,
                                 int32_t i1, int32_t j0, int32_t j1, int32_t *layer, int32_t cols);
/* osv_surf_fixed_detect with its response layers from layer_fn where that
 * takes them: the same keypoints when the layers are the same. */
int osv_surf_fixed_detect_layers(const osv_u32 *ii, const osv_surf_params *p, osv_surf_kp *kps,
                                 int32_t cap, int32_t *n, void *scratch, size_t scratch_bytes,
                                 osv_surf_layer_fn layer_fn, void *ctx);
/* Orientation of each keypoint (sets angle_cdeg). */
int osv_surf_float_orientation(const osv_u32 *ii, osv_surf_kp *kps, int32_t n);
int osv_surf_fixed_orientation(const osv_u32 *ii, osv_surf_kp *kps, int32_t n);
/* Descriptors along each keypoint's angle_cdeg (0 = upright). float: unit
 * length; fixed: Q14 (16384 = 1), unit length within rounding. */
int osv_surf_float_descriptors(const osv_u32 *ii, const osv_surf_kp *kps, int32_t n, float *desc);
int osv_surf_fixed_descriptors(const osv_u32 *ii, const osv_surf_kp *kps, int32_t n, int16_t *desc);

/* Box-filter Hessian at pixel (x, y) for filter size L (L = 3l, l odd >= 3;
 * the whole L x L filter must lie inside the image, else OSV_ERR_ARG).
 * float: det and trace (Dxx + Dyy) in response units. fixed: Dxx, Dyy and
 * 0.9 Dxy rounded to Q8 (int16 range), det in Q16 (int32), trace in Q8. */
int osv_surf_float_hessian(const osv_u32 *ii, int32_t x, int32_t y, int32_t L, float *det, float *trace);
int osv_surf_fixed_hessian(const osv_u32 *ii, int32_t x, int32_t y, int32_t L, int32_t *det_q16,
                           int32_t *trace_q8);

/* ---- matching ----------------------------------------------------------- */

typedef struct {
  int32_t query, train; /* indices into the first and the second set */
  int32_t dist2_q28;    /* squared descriptor distance, Q28 (4 * 2^28 = distance 2) */
  int32_t ratio_q16;    /* best / second-best distance, Q16 (65536 if no second) */
} osv_match;

typedef struct {
  int32_t ratio_q16;     /* accept if d1 < ratio * d2 (Lowe: 0.7..0.8), 1..65536 */
  int32_t use_laplacian; /* nonzero: only compare keypoints with equal laplacian sign */
} osv_match_params;

/* For each query descriptor the nearest and second-nearest train
 * descriptor (squared L2, ties: lowest index); a match is kept if the
 * ratio test passes (a lone candidate passes). kp1/kp2 are needed only
 * with use_laplacian (else may be NULL). Writes at most cap matches in
 * query order; *n = number written. */
int osv_surf_match_float(const float *d1, const osv_surf_kp *kp1, int32_t n1, const float *d2,
                         const osv_surf_kp *kp2, int32_t n2, const osv_match_params *mp, osv_match *out,
                         int32_t cap, int32_t *n);
int osv_surf_match_fixed(const int16_t *d1, const osv_surf_kp *kp1, int32_t n1, const int16_t *d2,
                         const osv_surf_kp *kp2, int32_t n2, const osv_match_params *mp, osv_match *out,
                         int32_t cap, int32_t *n);
/* Squared distance of two Q14 descriptors (exact, < 2^31). */
int32_t osv_surf_dist2_fixed(const int16_t *a, const int16_t *b);

/* ---- homography ---------------------------------------------------------- */

typedef struct {
  int32_t x_q16, y_q16;
} osv_pt;

typedef struct {
  int32_t iterations;    /* RANSAC trials (minimal samples), >= 1 */
  int32_t lo_iterations; /* local optimisation: minimal samples drawn from the best inlier set */
  int32_t thresh_q16;    /* inlier threshold on the reprojection distance, pixels Q16 */
  uint32_t seed;         /* xorshift32 seed (0 -> 1) */
} osv_ransac_params;

/* Fixed-point homography. Points are normalised per image:
 * u = (x_q16 - cx) >> shift (|u| < 2^15 for the points the model was
 * estimated from), and h acts on (u, v, 2^15) in normalised coordinates,
 * block-scaled so that max |h| is in [2^29, 2^30). */
typedef struct {
  int32_t h[9];
  int32_t src_cx, src_cy, src_shift;
  int32_t dst_cx, dst_cy, dst_shift;
} osv_homography_fixed;

/* RANSAC over the n >= 4 correspondences src[i] -> dst[i]: minimal 4-point
 * models (integer basis construction with block scaling), MSAC score
 * (sum of min(e^2, t^2)), samples with three collinear points skipped,
 * then lo_iterations minimal samples from the best model's inliers, then
 * up to 3 rounds of an integer least-squares refit (h22 = 1, normal
 * equations, fraction-free elimination) kept while the score drops.
 * Deterministic for a given seed. inliers (may be NULL) gets 1/0 per
 * correspondence; *n_inliers. OSV_ERR_ARG if no model was found. */
int osv_homography_ransac_fixed(const osv_pt *src, const osv_pt *dst, int32_t n, const osv_ransac_params *rp,
                                osv_homography_fixed *H, uint8_t *inliers, int32_t *n_inliers);
/* Project p; OSV_ERR_ARG if it maps to or behind the line at infinity. */
int osv_homography_fixed_project(const osv_homography_fixed *H, osv_pt p, osv_pt *out);

/* Float reference: the same RANSAC (same random samples, same scoring,
 * same refit) in float (the refit's normal equations in double). H
 * row-major, pixel coordinates, scaled to |H[8]| = 1 (W > 0 in front). */
int osv_homography_ransac_float(const osv_pt *src, const osv_pt *dst, int32_t n, const osv_ransac_params *rp,
                                float H[9], uint8_t *inliers, int32_t *n_inliers);
int osv_homography_float_project(const float H[9], osv_pt p, osv_pt *out);

/* Geometric sanity of a projected quadrilateral q[0..3] (corners of the
 * source rectangle in order): strictly convex (all four turns the same
 * sign, no three corners collinear), area >= min_area_px2 square pixels.
 * Returns 1 if sane, 0 if not. */
int osv_quad_is_sane(const osv_pt q[4], int32_t min_area_px2);

#ifdef __cplusplus
}
#endif

#endif
