#include "orgsim/vision/flow.h"

#include <string.h>

#include "internal.h"

#define CQ 24

/* Scratch (dense planes): 4Ex, 4Ey, 4Et as int16; Q24 factors cx, cy as
 * int32; one u, v pair as int32 (the other pair of the Jacobi ping-pong is
 * the caller's output). */
size_t osv_hs_scratch_bytes(int32_t width, int32_t height) {
  if (width <= 0 || height <= 0) return 0;
  size_t n = (size_t)width * (size_t)height;
  return OSV_ALIGN_SLACK + osv_align8(3 * n * sizeof(int16_t)) + 4 * n * sizeof(int32_t);
}

static inline int32_t rdiv12(int32_t x) { return x >= 0 ? (x + 6) / 12 : -((-x + 6) / 12); }

static inline int64_t rshift64(int64_t x, int s) {
  int64_t half = (int64_t)1 << (s - 1);
  return x >= 0 ? (x + half) >> s : -((-x + half) >> s);
}

static inline int64_t rdiv64(int64_t num, int64_t den) { /* den > 0 */
  return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

typedef struct {
  int32_t *d;
  int32_t s; /* stride in elements */
} plane;

/* Local average at (x, y): (2 * 4-neighbours + diagonals) / 12, replicate border. */
static inline int32_t avg(plane p, int32_t w, int32_t h, int32_t x, int32_t y) {
  int32_t xm = x > 0 ? x - 1 : 0, xp = x < w - 1 ? x + 1 : w - 1;
  int32_t ym = y > 0 ? y - 1 : 0, yp = y < h - 1 ? y + 1 : h - 1;
  const int32_t *a = p.d + (size_t)ym * p.s, *b = p.d + (size_t)y * p.s, *c = p.d + (size_t)yp * p.s;
  int32_t n4 = a[x] + c[x] + b[xm] + b[xp];
  int32_t d4 = a[xm] + a[xp] + c[xm] + c[xp];
  return rdiv12(2 * n4 + d4);
}

int osv_horn_schunck(const osv_u8 *f0, const osv_u8 *f1, const osv_hs_params *p, const osv_s32 *u,
                     const osv_s32 *v, void *scratch, size_t scratch_bytes) {
  if (!f0 || !f1 || !p || !u || !v || !f0->data || !f1->data || !u->data || !v->data) return OSV_ERR_ARG;
  int32_t w = f0->width, h = f0->height;
  if (w <= 0 || h <= 0 || p->scale < 1 || p->scale > 100000 || p->alpha2 < 1 || p->iterations < 0)
    return OSV_ERR_ARG;
  if (f1->width != w || f1->height != h || u->width != w || u->height != h || v->width != w || v->height != h)
    return OSV_ERR_SIZE;
  if (!scratch || scratch_bytes < osv_hs_scratch_bytes(w, h)) return OSV_ERR_SCRATCH;
  size_t n = (size_t)w * h;
  uint8_t *sp = osv_align_ptr(scratch);
  int16_t *ex = (int16_t *)sp, *ey = ex + n, *et = ey + n;
  sp += osv_align8(3 * n * sizeof(int16_t));
  int32_t *cx = (int32_t *)sp, *cy = cx + n, *uw = cy + n, *vw = uw + n;
  const int64_t S = p->scale;

  for (int32_t y = 0; y < h; ++y) {
    int32_t y1 = y < h - 1 ? y + 1 : h - 1;
    const uint8_t *a0 = osv_u8_row(*f0, y), *b0 = osv_u8_row(*f0, y1);
    const uint8_t *a1 = osv_u8_row(*f1, y), *b1 = osv_u8_row(*f1, y1);
    for (int32_t x = 0; x < w; ++x) {
      int32_t x1 = x < w - 1 ? x + 1 : w - 1;
      int32_t gx = (a0[x1] - a0[x]) + (b0[x1] - b0[x]) + (a1[x1] - a1[x]) + (b1[x1] - b1[x]);
      int32_t gy = (b0[x] - a0[x]) + (b0[x1] - a0[x1]) + (b1[x] - a1[x]) + (b1[x1] - a1[x1]);
      int32_t gt = (a1[x] - a0[x]) + (a1[x1] - a0[x1]) + (b1[x] - b0[x]) + (b1[x1] - b0[x1]);
      /* Ex / (a2 + Ex^2 + Ey^2) = gx / (16 a2 + gx^2 + gy^2), gx = 4 Ex */
      int64_t den = (int64_t)16 * p->alpha2 + (int64_t)gx * gx + (int64_t)gy * gy;
      size_t o = (size_t)y * w + x;
      ex[o] = (int16_t)gx;
      ey[o] = (int16_t)gy;
      et[o] = (int16_t)gt;
      cx[o] = (int32_t)rdiv64((int64_t)gx * ((int64_t)1 << CQ), den);
      cy[o] = (int32_t)rdiv64((int64_t)gy * ((int64_t)1 << CQ), den);
    }
  }

  plane pu = {u->data, u->stride}, pv = {v->data, v->stride};
  plane qu = {uw, w}, qv = {vw, w};
  for (int32_t y = 0; y < h; ++y) {
    memset(pu.d + (size_t)y * pu.s, 0, (size_t)w * sizeof(int32_t));
    memset(pv.d + (size_t)y * pv.s, 0, (size_t)w * sizeof(int32_t));
  }
  /* U = S u; t4 = 4 (Ex U + Ey V + Et S); U' = Ubar - cx * t4 / 2^24. */
  for (int32_t it = 0; it < p->iterations; ++it) {
    for (int32_t y = 0; y < h; ++y) {
      int32_t *du = qu.d + (size_t)y * qu.s, *dv = qv.d + (size_t)y * qv.s;
      for (int32_t x = 0; x < w; ++x) {
        size_t o = (size_t)y * w + x;
        int32_t ub = avg(pu, w, h, x, y), vb = avg(pv, w, h, x, y);
        int64_t t4 = (int64_t)ex[o] * ub + (int64_t)ey[o] * vb + (int64_t)et[o] * S;
        du[x] = (int32_t)(ub - rshift64((int64_t)cx[o] * t4, CQ));
        dv[x] = (int32_t)(vb - rshift64((int64_t)cy[o] * t4, CQ));
      }
    }
    plane t = pu; pu = qu; qu = t;
    t = pv; pv = qv; qv = t;
  }
  if (pu.d != u->data) {
    for (int32_t y = 0; y < h; ++y) {
      memcpy(u->data + (size_t)y * u->stride, pu.d + (size_t)y * pu.s, (size_t)w * sizeof(int32_t));
      memcpy(v->data + (size_t)y * v->stride, pv.d + (size_t)y * pv.s, (size_t)w * sizeof(int32_t));
    }
  }
  return OSV_OK;
}

int osv_flow_lr_sums(const osv_s32 *u, const osv_s32 *v, uint64_t *left, uint64_t *right) {
  if (!u || !v || !u->data || !v->data || !left || !right) return OSV_ERR_ARG;
  if (u->width != v->width || u->height != v->height) return OSV_ERR_SIZE;
  uint64_t l = 0, r = 0;
  int32_t half = u->width / 2;
  for (int32_t y = 0; y < u->height; ++y) {
    const int32_t *a = osv_s32_row(*u, y), *b = osv_s32_row(*v, y);
    for (int32_t x = 0; x < u->width; ++x) {
      uint64_t m = osv_isqrt64_round((uint64_t)((int64_t)a[x] * a[x]) + (uint64_t)((int64_t)b[x] * b[x]));
      if (x < half) l += m; else r += m;
    }
  }
  *left = l;
  *right = r;
  return OSV_OK;
}
