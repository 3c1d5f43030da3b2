/* SURF detection with the response layers from a caller's function (an
 * accelerator), else computed here: osv_surf_fixed_detect's structure and
 * arithmetic line for line (surf_fixed.c; the helpers below are its
 * fx_norm_init, fx_det and fx_interpolate, kept apart so that programs
 * that do not offload link surf_fixed.c unchanged). The host tests
 * VisionSurfDetectLayers.* (tests/vision/test_surf_detect_layers.cc)
 * assert the same keypoints as osv_surf_fixed_detect, with and without a
 * layer function. */
#include "surf_internal.h"

typedef struct {
  int32_t L;
  int64_t m, mxy;
  int sh, shxy;
} fx_norm;

static void fx_norm_init(fx_norm *n, int32_t L) {
  uint64_t L2 = (uint64_t)L * (uint64_t)L;
  n->L = L;
  /* find sh with 2^sh * 256 / L^2 in [2^30, 2^31) */
  int sh = 0;
  while ((((uint64_t)256 << sh) / L2) < ((uint64_t)1 << 30)) ++sh;
  n->sh = sh;
  n->m = (int64_t)((((uint64_t)256 << sh) + L2 / 2) / L2);
  /* 0.9 * 256 = 2304 / 10 */
  uint64_t d = L2 * 10u;
  int shxy = 0;
  while ((((uint64_t)2304 << shxy) / d) < ((uint64_t)1 << 30)) ++shxy;
  n->shxy = shxy;
  n->mxy = (int64_t)((((uint64_t)2304 << shxy) + d / 2) / d);
}

static inline int32_t fx_scale(int32_t raw, int64_t m, int sh) {
  return (int32_t)(((int64_t)raw * m + ((int64_t)1 << (sh - 1))) >> sh);
}

/* det in Q16 and trace in Q8 at (x, y); the filter fits. */
static inline int32_t fx_det(const osv_u32 *ii, int32_t x, int32_t y, const fx_norm *n,
                             int32_t *trace) {
  int32_t rxx, ryy, rxy;
  osv__hessian_raw(ii, x, y, n->L, &rxx, &ryy, &rxy);
  int32_t dxx = fx_scale(rxx, n->m, n->sh), dyy = fx_scale(ryy, n->m, n->sh);
  int32_t dxy = fx_scale(rxy, n->mxy, n->shxy);
  if (trace) *trace = dxx + dyy;
  return dxx * dyy - dxy * dxy;
}

/* Quadratic fit on the 3x3x3 cube around the centre (layers lo, mid, hi;
 * element (i, j) of a layer at [i * cols + j]). Offsets in Q16 sample
 * units; 0 if rejected (singular, or an offset beyond one sample). */
static int fx_interpolate(const int32_t *lo, const int32_t *mid, const int32_t *hi, int32_t cols,
                          int32_t i, int32_t j, int32_t off_q16[3]) {
  int32_t v[3][3][3]; /* [s][dy][dx] */
  const int32_t *ly[3] = {lo, mid, hi};
  int32_t m = 0;
  for (int s = 0; s < 3; ++s)
    for (int dy = 0; dy < 3; ++dy)
      for (int dx = 0; dx < 3; ++dx) {
        int32_t a = ly[s][(ptrdiff_t)(i + dy - 1) * cols + (j + dx - 1)];
        v[s][dy][dx] = a;
        int32_t aa = a < 0 ? (a == INT32_MIN ? INT32_MAX : -a) : a;
        if (aa > m) m = aa;
      }
  /* scale so that |v| < 2^15: 4g < 2^17, 4H < 2^19, adj < 2^39,
   * adj . g < 2^58.6, det(4H) < 2^59.6 */
  int sh = osv__bits64((uint64_t)m) - 15;
  if (sh > 0)
    for (int s = 0; s < 3; ++s)
      for (int dy = 0; dy < 3; ++dy)
        for (int dx = 0; dx < 3; ++dx) v[s][dy][dx] >>= sh;
  int64_t c = v[1][1][1];
  int64_t g0 = 2 * ((int64_t)v[1][1][2] - v[1][1][0]);
  int64_t g1 = 2 * ((int64_t)v[1][2][1] - v[1][0][1]);
  int64_t g2 = 2 * ((int64_t)v[2][1][1] - v[0][1][1]);
  int64_t a = 4 * ((int64_t)v[1][1][2] + v[1][1][0] - 2 * c);
  int64_t d = 4 * ((int64_t)v[1][2][1] + v[1][0][1] - 2 * c);
  int64_t f = 4 * ((int64_t)v[2][1][1] + v[0][1][1] - 2 * c);
  int64_t b = (int64_t)v[1][2][2] - v[1][0][2] - v[1][2][0] + v[1][0][0];  /* xy */
  int64_t cc = (int64_t)v[2][1][2] - v[0][1][2] - v[2][1][0] + v[0][1][0]; /* xs */
  int64_t e = (int64_t)v[2][2][1] - v[0][2][1] - v[2][0][1] + v[0][0][1];  /* ys */
  int64_t A00 = d * f - e * e, A01 = cc * e - b * f, A02 = b * e - cc * d;
  int64_t A11 = a * f - cc * cc, A12 = b * cc - a * e, A22 = a * d - b * b;
  int64_t det = a * A00 + b * A01 + cc * A02;
  if (det == 0) return 0;
  int64_t num[3];
  num[0] = -(A00 * g0 + A01 * g1 + A02 * g2);
  num[1] = -(A01 * g0 + A11 * g1 + A12 * g2);
  num[2] = -(A02 * g0 + A12 * g1 + A22 * g2);
  int64_t ad = det < 0 ? -det : det;
  for (int k = 0; k < 3; ++k) {
    int64_t an = num[k] < 0 ? -num[k] : num[k];
    if (an > ad) return 0;
  }
  while (ad >= ((int64_t)1 << 46)) {
    det >>= 1;
    ad >>= 1;
    for (int k = 0; k < 3; ++k) num[k] >>= 1;
  }
  if (det == 0) return 0;
  for (int k = 0; k < 3; ++k) off_q16[k] = (int32_t)((num[k] * 65536) / det);
  return 1;
}

int osv_surf_fixed_detect_layers(const osv_u32 *ii, const osv_surf_params *p, osv_surf_kp *kps,
                                 int32_t cap, int32_t *n, void *scratch, size_t scratch_bytes,
                                 osv_surf_layer_fn layer_fn, void *ctx) {
  if (osv__surf_check_ii(ii) != OSV_OK || osv__surf_check_params(p) != OSV_OK || !n || cap < 0 ||
      (cap > 0 && !kps))
    return OSV_ERR_ARG;
  const int32_t w = ii->width - 1, h = ii->height - 1;
  if (!scratch || scratch_bytes < osv_surf_detect_scratch_bytes(w, h, p)) return OSV_ERR_SCRATCH;
  osv__grid g0 = osv__surf_grid(w, h, p->init_step);
  int32_t *slot[3];
  slot[0] = (int32_t *)osv_align_ptr(scratch);
  slot[1] = slot[0] + (size_t)g0.rows * g0.cols;
  slot[2] = slot[1] + (size_t)g0.rows * g0.cols;
  const int32_t thr = p->threshold << 16;
  int32_t cnt = 0;

  for (int32_t o = 0; o < p->octaves; ++o) {
    osv__grid g = osv__surf_grid(w, h, p->init_step << o);
    const int32_t cols = g.cols;
    /* response layer k into slot k % 3 */
    for (int32_t k = 0; k < p->intervals; ++k) {
      int32_t L = osv_surf_filter_size(o, k), i0, i1, j0, j1;
      osv__surf_range(h, g.step, L, &i0, &i1);
      osv__surf_range(w, g.step, L, &j0, &j1);
      fx_norm nm;
      fx_norm_init(&nm, L);
      int32_t *lay = slot[k % 3];
      const int done = layer_fn && i0 <= i1 && j0 <= j1
                           ? layer_fn(ctx, ii, L, g.step, i0, i1, j0, j1, lay, cols)
                           : 0;
      if (done < 0) return OSV_ERR_ARG;
      if (!done) {
        for (int32_t i = i0; i <= i1; ++i) {
          int32_t *row = lay + (ptrdiff_t)i * cols;
          for (int32_t j = j0; j <= j1; ++j) row[j] = fx_det(ii, j * g.step, i * g.step, &nm, NULL);
        }
      }
      if (k < 2) continue;
      /* non-maximum suppression and interpolation on layer c = k - 1 */
      const int32_t c = k - 1;
      const int32_t *lo = slot[(c - 1) % 3], *mid = slot[c % 3], *hi = slot[(c + 1) % 3];
      /* candidates: the larger filter (layer c + 1) fits at all 8 neighbours */
      int32_t ci0 = i0 + 1, ci1 = i1 - 1, cj0 = j0 + 1, cj1 = j1 - 1;
      const int32_t Lc = osv_surf_filter_size(o, c), dL = L - Lc;
      fx_norm nc;
      fx_norm_init(&nc, Lc);
      for (int32_t i = ci0; i <= ci1; ++i) {
        for (int32_t j = cj0; j <= cj1; ++j) {
          const int32_t v = mid[(ptrdiff_t)i * cols + j];
          if (v <= thr) continue;
          int ismax = 1;
          for (int32_t dy = -1; dy <= 1 && ismax; ++dy) {
            const ptrdiff_t rowo = (ptrdiff_t)(i + dy) * cols + j;
            for (int32_t dx = -1; dx <= 1; ++dx) {
              if (lo[rowo + dx] >= v || hi[rowo + dx] >= v || ((dx || dy) && mid[rowo + dx] >= v)) {
                ismax = 0;
                break;
              }
            }
          }
          if (!ismax) continue;
          int32_t off[3];
          if (!fx_interpolate(lo, mid, hi, cols, i, j, off)) continue;
          osv_surf_kp kp;
          kp.x_q16 = ((j << 16) + off[0]) * g.step;
          kp.y_q16 = ((i << 16) + off[1]) * g.step;
          int32_t L_q16 = (Lc << 16) + off[2] * dL;
          kp.scale_q16 = (2 * L_q16 + 7) / 15; /* 1.2 L / 9 = 2 L / 15 */
          kp.angle_cdeg = 0;
          kp.response = v;
          int32_t tr;
          (void)fx_det(ii, j * g.step, i * g.step, &nc, &tr);
          kp.laplacian = tr > 0 ? 1 : -1;
          kp.octave = (uint8_t)o;
          kp.interval = (uint8_t)c;
          kp.reserved = 0;
          osv__surf_push(kps, cap, &cnt, &kp);
        }
      }
    }
  }
  *n = cnt;
  return OSV_OK;
}
