/* Horn-Schunck optical flow in scaled integer arithmetic (thesis 4.3.1). */
#ifndef ORGSIM_VISION_FLOW_H
#define ORGSIM_VISION_FLOW_H

#include "orgsim/vision/image.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  int32_t scale;      /* flow values are stored multiplied by this, 1..100000 (thesis: 10000) */
  int32_t alpha2;     /* alpha^2, grey levels^2, >= 1 (smoothness weight) */
  int32_t iterations; /* Jacobi iterations, >= 0 */
} osv_hs_params;

/* Horn-Schunck between grey frames f0 (time k) and f1 (time k+1).
 * Derivatives per Horn & Schunck (eqs. 4.18-4.20): averages of four first
 * differences over the 2x2x2 cube at (x..x+1, y..y+1, k..k+1), i.e. at the
 * cube centre (x+1/2, y+1/2); x+1/y+1 clamp at the last column/row. Kept as
 * exact integers 4*Ex, 4*Ey, 4*Et. Local averages: 1/6 of the 4-neighbours +
 * 1/12 of the diagonal ones, replicate border, rounded to nearest. Update
 * (Jacobi, from u = v = 0):
 *   u' = ubar - Ex (Ex ubar + Ey vbar + Et) / (alpha^2 + Ex^2 + Ey^2)
 * with the per-pixel factor Ex/(alpha^2+Ex^2+Ey^2) precomputed once in Q24,
 * so iterations are division-free (64-bit products, rounded shift).
 * u, v: outputs, flow * scale (pixels per frame); x right, y down. */
size_t osv_hs_scratch_bytes(int32_t width, int32_t height);
int osv_horn_schunck(const osv_u8 *f0, const osv_u8 *f1, const osv_hs_params *p, const osv_s32 *u,
                     const osv_s32 *v, void *scratch, size_t scratch_bytes);

/* Sums of the flow magnitudes round(sqrt(u^2 + v^2)) (in scaled units) over
 * the left half (x < width/2) and the right half of the field. */
int osv_flow_lr_sums(const osv_s32 *u, const osv_s32 *v, uint64_t *left, uint64_t *right);

#ifdef __cplusplus
}
#endif

#endif
