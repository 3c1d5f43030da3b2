/* vision_check suite (see vc_suite.h). Plain C99 + stdio, built for bfin-elf
 * and for the host. */
#include "vc_suite.h"

#include <stdlib.h>
#include <string.h>

#include "orgsim/vision/vision.h"

/* ---- context ------------------------------------------------------------- */
typedef struct {
  int w, h;
  const char *indir, *outdir;
  FILE *log;
  vc_counter_fn counter;
  int io_error;
  /* inputs */
  uint8_t *grey, *grey1, *rgb, *uyvy, *synth, *remap5, *remap8;
  size_t remap5_bytes, remap8_bytes;
  osv_u8 vgrey, vgrey1, vrgb, vuyvy, vsynth;
  /* current kernel: serialised output and counted events */
  const char *name;
  uint8_t *out;
  size_t n, cap;
  uint64_t count, t0;
} vc_ctx;

static void *xmalloc(vc_ctx *c, size_t n) {
  void *p = malloc(n ? n : 1);
  if (!p) {
    fprintf(c->log, "vc: out of memory (%lu bytes)\n", (unsigned long)n);
    exit(3);
  }
  return p;
}

static void tic(vc_ctx *c) {
  if (c->counter) c->t0 = c->counter();
}
static void toc(vc_ctx *c) {
  if (c->counter) c->count += c->counter() - c->t0;
}

static void begin(vc_ctx *c, const char *name) {
  c->name = name;
  c->n = 0;
  c->count = 0;
}

static void put8(vc_ctx *c, uint8_t v) {
  if (c->n == c->cap) {
    size_t cap = c->cap ? 2 * c->cap : 65536;
    uint8_t *p = (uint8_t *)realloc(c->out, cap);
    if (!p) {
      fprintf(c->log, "vc: out of memory\n");
      exit(3);
    }
    c->out = p;
    c->cap = cap;
  }
  c->out[c->n++] = v;
}
static void put16(vc_ctx *c, uint16_t v) {
  put8(c, (uint8_t)v);
  put8(c, (uint8_t)(v >> 8));
}
static void put32(vc_ctx *c, uint32_t v) {
  put16(c, (uint16_t)v);
  put16(c, (uint16_t)(v >> 16));
}
static void put64(vc_ctx *c, uint64_t v) {
  put32(c, (uint32_t)v);
  put32(c, (uint32_t)(v >> 32));
}
static void puti(vc_ctx *c, int32_t v) { put32(c, (uint32_t)v); }

static void put_u8img(vc_ctx *c, osv_u8 v, int bpp) {
  puti(c, v.width);
  puti(c, v.height);
  for (int32_t y = 0; y < v.height; ++y) {
    const uint8_t *r = osv_u8_row(v, y);
    for (int32_t x = 0; x < v.width * bpp; ++x) put8(c, r[x]);
  }
}
static void put_s16img(vc_ctx *c, osv_s16 v) {
  puti(c, v.width);
  puti(c, v.height);
  for (int32_t y = 0; y < v.height; ++y)
    for (int32_t x = 0; x < v.width; ++x) put16(c, (uint16_t)osv_s16_row(v, y)[x]);
}
static void put_u16img(vc_ctx *c, osv_u16 v) {
  puti(c, v.width);
  puti(c, v.height);
  for (int32_t y = 0; y < v.height; ++y)
    for (int32_t x = 0; x < v.width; ++x) put16(c, osv_u16_row(v, y)[x]);
}
static void put_s32img(vc_ctx *c, osv_s32 v) {
  puti(c, v.width);
  puti(c, v.height);
  for (int32_t y = 0; y < v.height; ++y)
    for (int32_t x = 0; x < v.width; ++x) puti(c, osv_s32_row(v, y)[x]);
}
static void put_blob(vc_ctx *c, const osv_blob *b) {
  put32(c, b->area);
  puti(c, b->x0);
  puti(c, b->y0);
  puti(c, b->x1);
  puti(c, b->y1);
  put32(c, b->sum_x);
  put32(c, b->sum_y);
  puti(c, b->cx_q8);
  puti(c, b->cy_q8);
}
static void put_region(vc_ctx *c, const osv_region *r) {
  put32(c, r->area);
  for (int k = 0; k < 3; ++k) put32(c, r->sum[k]);
}
static void put_avoid(vc_ctx *c, const osv_avoid_result *r) {
  puti(c, (int32_t)r->move);
  puti(c, r->centre_free);
  puti(c, r->band_min_free);
  puti(c, r->left_free);
  puti(c, r->right_free);
}

static void end(vc_ctx *c) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s_%dx%d.bin", c->outdir, c->name, c->w, c->h);
  FILE *f = fopen(path, "wb");
  if (!f || fwrite(c->out, 1, c->n, f) != c->n || fclose(f) != 0) {
    fprintf(c->log, "vc: cannot write %s\n", path);
    c->io_error = 1;
    return;
  }
  if (c->counter)
    fprintf(c->log, "vc %s %dx%d bytes %lu count %llu\n", c->name, c->w, c->h, (unsigned long)c->n,
            (unsigned long long)c->count);
  else
    fprintf(c->log, "vc %s %dx%d bytes %lu\n", c->name, c->w, c->h, (unsigned long)c->n);
}

/* Deterministic pseudo-random numbers (same sequence everywhere). */
static uint32_t lcg(uint32_t *s) {
  *s = *s * 1664525u + 1013904223u;
  return *s;
}

/* ---- input files ---------------------------------------------------------- */
static int read_token(FILE *f, long *v) {
  int ch;
  do {
    ch = fgetc(f);
    if (ch == '#')
      while (ch != '\n' && ch != EOF) ch = fgetc(f);
  } while (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r');
  if (ch < '0' || ch > '9') return 0;
  *v = 0;
  while (ch >= '0' && ch <= '9') {
    *v = *v * 10 + (ch - '0');
    ch = fgetc(f);
  }
  return 1; /* the single whitespace after maxval is consumed here */
}

/* Binary PNM of exactly bw x h bytes-per-row (P5: bw = width, P6: bw = 3 width). */
static uint8_t *read_pnm(vc_ctx *c, const char *stem, int magic, int width, int height) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s_%dx%d.%s", c->indir, stem, c->w, c->h, magic == '6' ? "ppm" : "pgm");
  FILE *f = fopen(path, "rb");
  if (!f) {
    fprintf(c->log, "vc: cannot open %s\n", path);
    c->io_error = 1;
    return NULL;
  }
  long w = 0, h = 0, maxv = 0;
  int ok = fgetc(f) == 'P' && fgetc(f) == magic && read_token(f, &w) && read_token(f, &h) &&
           read_token(f, &maxv) && w == width && h == height && maxv == 255;
  size_t n = (size_t)width * (size_t)height * (magic == '6' ? 3 : 1);
  uint8_t *p = ok ? (uint8_t *)xmalloc(c, n) : NULL;
  if (p && fread(p, 1, n, f) != n) {
    free(p);
    p = NULL;
  }
  fclose(f);
  if (!p) {
    fprintf(c->log, "vc: bad input %s (want %dx%d P%c)\n", path, width, height, magic);
    c->io_error = 1;
  }
  return p;
}

static uint8_t *read_blob(vc_ctx *c, const char *stem, size_t *bytes) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s_%dx%d.bin", c->indir, stem, c->w, c->h);
  FILE *f = fopen(path, "rb");
  uint8_t *p = NULL;
  size_t n = 0;
  if (f) {
    size_t cap = 0;
    for (;;) {
      if (n == cap) {
        cap = cap ? 2 * cap : 65536;
        uint8_t *q = (uint8_t *)realloc(p, cap);
        if (!q) break;
        p = q;
      }
      size_t got = fread(p + n, 1, cap - n, f);
      n += got;
      if (got == 0) break;
    }
    fclose(f);
  }
  if (!p || n == 0) {
    fprintf(c->log, "vc: cannot read %s\n", path);
    c->io_error = 1;
    free(p);
    return NULL;
  }
  *bytes = n;
  return p;
}

static int load_inputs(vc_ctx *c) {
  int w = c->w, h = c->h;
  c->grey = read_pnm(c, "grey", '5', w, h);
  c->grey1 = read_pnm(c, "grey1", '5', w, h);
  c->rgb = read_pnm(c, "rgb", '6', w, h);
  c->uyvy = read_pnm(c, "uyvy", '5', 2 * w, h);
  c->synth = read_pnm(c, "synth", '5', 2 * w, h);
  c->remap5 = read_blob(c, "remap5", &c->remap5_bytes);
  c->remap8 = read_blob(c, "remap8", &c->remap8_bytes);
  if (c->io_error) return 0;
  c->vgrey = osv_u8_view(c->grey, w, h, w);
  c->vgrey1 = osv_u8_view(c->grey1, w, h, w);
  c->vrgb = osv_u8_view(c->rgb, w, h, 3 * w);
  c->vuyvy = osv_u8_view(c->uyvy, w, h, 2 * w);
  c->vsynth = osv_u8_view(c->synth, w, h, 2 * w);
  return 1;
}

/* ---- kernel groups -------------------------------------------------------- */
/* Every group emits one output file per kernel; each kernel call's status
 * code is written before its outputs. */

static osv_u8 new_u8(vc_ctx *c, int w, int h, int bpp) {
  return osv_u8_view(xmalloc(c, (size_t)w * h * bpp), w, h, w * bpp);
}
static osv_s16 new_s16(vc_ctx *c, int w, int h) {
  return osv_s16_view((int16_t *)xmalloc(c, (size_t)w * h * 2), w, h, w);
}
static osv_u16 new_u16(vc_ctx *c, int w, int h) {
  return osv_u16_view((uint16_t *)xmalloc(c, (size_t)w * h * 2), w, h, w);
}
static osv_s32 new_s32(vc_ctx *c, int w, int h) {
  return osv_s32_view((int32_t *)xmalloc(c, (size_t)w * h * 4), w, h, w);
}

static void g_colour(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u8 rgb = new_u8(c, w, h, 3), grey = new_u8(c, w, h, 1);
  const osv_u8 *src[2] = {&c->vuyvy, &c->vsynth};

  begin(c, "uyvy_to_rgb");
  for (int i = 0; i < 2; ++i) {
    tic(c); rc = osv_uyvy_to_rgb(src[i], &rgb); toc(c);
    puti(c, rc);
    put_u8img(c, rgb, 3);
  }
  end(c);

  begin(c, "uyvy_to_grey");
  for (int i = 0; i < 2; ++i) {
    tic(c); rc = osv_uyvy_to_grey(src[i], &grey); toc(c);
    puti(c, rc);
    put_u8img(c, grey, 1);
  }
  end(c);

  begin(c, "rgb_to_grey");
  tic(c); rc = osv_rgb_to_grey(&c->vrgb, &grey); toc(c);
  puti(c, rc);
  put_u8img(c, grey, 1);
  /* every colour of a 64-level-per-channel cube, through the same kernel */
  {
    osv_u8 cube = new_u8(c, 64, 64 * 64, 3), cg = new_u8(c, 64, 64 * 64, 1);
    for (int i = 0; i < 64 * 64 * 64; ++i) {
      cube.data[3 * i + 0] = (uint8_t)((i & 63) * 4 + 3 * ((i >> 12) & 1));
      cube.data[3 * i + 1] = (uint8_t)(((i >> 6) & 63) * 4 + 1);
      cube.data[3 * i + 2] = (uint8_t)(((i >> 12) & 63) * 4 + 2);
    }
    tic(c); rc = osv_rgb_to_grey(&cube, &cg); toc(c);
    puti(c, rc);
    put_u8img(c, cg, 1);
    free(cube.data);
    free(cg.data);
  }
  end(c);
  free(rgb.data);
  free(grey.data);
}

static void g_downscale(vc_ctx *c) {
  int w = c->w / 2, h = c->h / 2, rc;
  osv_u8 g = new_u8(c, w, h, 1), rgb = new_u8(c, w, h, 3), u = new_u8(c, w, h, 2);
  begin(c, "downscale2_grey");
  tic(c); rc = osv_downscale2_grey(&c->vgrey, &g); toc(c);
  puti(c, rc);
  put_u8img(c, g, 1);
  end(c);
  begin(c, "downscale2_rgb");
  tic(c); rc = osv_downscale2_rgb(&c->vrgb, &rgb); toc(c);
  puti(c, rc);
  put_u8img(c, rgb, 3);
  end(c);
  begin(c, "downscale2_uyvy");
  tic(c); rc = osv_downscale2_uyvy(&c->vuyvy, &u); toc(c);
  puti(c, rc);
  put_u8img(c, u, 2);
  tic(c); rc = osv_downscale2_uyvy(&c->vsynth, &u); toc(c);
  puti(c, rc);
  put_u8img(c, u, 2);
  end(c);
  free(g.data);
  free(rgb.data);
  free(u.data);
}

static void g_sobel(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_s16 gx = new_s16(c, w, h), gy = new_s16(c, w, h);
  osv_u16 m = new_u16(c, w, h);
  begin(c, "sobel");
  tic(c); rc = osv_sobel(&c->vgrey, &gx, &gy); toc(c);
  puti(c, rc);
  put_s16img(c, gx);
  put_s16img(c, gy);
  end(c);
  begin(c, "grad_mag_l1");
  tic(c); rc = osv_grad_mag_l1(&gx, &gy, &m); toc(c);
  puti(c, rc);
  put_u16img(c, m);
  end(c);
  begin(c, "grad_mag_l2");
  tic(c); rc = osv_grad_mag_l2(&gx, &gy, &m); toc(c);
  puti(c, rc);
  put_u16img(c, m);
  end(c);
  free(gx.data);
  free(gy.data);
  free(m.data);
}

static void g_canny(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u8 e = new_u8(c, w, h, 1);
  size_t sb = osv_canny_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  static const int32_t thr[3][2] = {{40, 120}, {80, 200}, {20, 60}};
  begin(c, "canny_l1");
  for (int i = 0; i < 3; ++i) {
    tic(c); rc = osv_canny(&c->vgrey, &e, thr[i][0], thr[i][1], 0, s, sb); toc(c);
    puti(c, rc);
    put_u8img(c, e, 1);
  }
  end(c);
  begin(c, "canny_l2");
  for (int i = 0; i < 3; ++i) {
    tic(c); rc = osv_canny(&c->vgrey, &e, thr[i][0], thr[i][1], 1, s, sb); toc(c);
    puti(c, rc);
    put_u8img(c, e, 1);
  }
  end(c);
  free(s);
  free(e.data);
}

static void g_colour_gradient(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u16 m = new_u16(c, w, h);
  osv_s16 d = new_s16(c, w, h);
  begin(c, "color_gradient");
  tic(c); rc = osv_color_gradient(&c->vrgb, &m); toc(c);
  puti(c, rc);
  put_u16img(c, m);
  end(c);
  begin(c, "color_gradient_dir");
  tic(c); rc = osv_color_gradient_dir(&c->vrgb, &m, &d); toc(c);
  puti(c, rc);
  put_u16img(c, m);
  put_s16img(c, d);
  end(c);
  free(m.data);
  free(d.data);

  /* atan2 on axes, diagonals, small and large (up to 2^44) vectors */
  begin(c, "atan2");
  {
    uint32_t seed = 12345;
    static const int64_t fixed[][2] = {{0, 0}, {0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {-1, -1}, {1, -1},
                                       {-1, 1}, {-5, 0}, {0, -7}, {3, -4}, {-3, 4}};
    for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) {
      int32_t a;
      tic(c); a = osv_atan2_cdeg(fixed[i][0], fixed[i][1]); toc(c);
      puti(c, a);
    }
    for (int i = 0; i < 2000; ++i) {
      int bits = 1 + (int)(lcg(&seed) % 44);
      int64_t mask = ((int64_t)1 << bits) - 1;
      int64_t y = (((int64_t)lcg(&seed) << 32) | lcg(&seed)) & mask;
      int64_t x = (((int64_t)lcg(&seed) << 32) | lcg(&seed)) & mask;
      uint32_t sg = lcg(&seed);
      if (sg & 0x100) y = -y;
      if (sg & 0x10000) x = -x;
      int32_t a;
      tic(c); a = osv_atan2_cdeg(y, x); toc(c);
      puti(c, a);
    }
  }
  end(c);
}

static void g_isqrt(vc_ctx *c) {
  begin(c, "isqrt");
  uint32_t seed = 777;
  static const uint64_t fixed[] = {0, 1, 2, 3, 4, 15, 16, 17, 0xFFFFFFFFu, 0x100000000ull,
                                   0xFFFFFFFE00000001ull, 0xFFFFFFFFFFFFFFFFull, 0x8000000000000000ull};
  for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; ++i) {
    uint32_t a, b, r;
    tic(c);
    a = osv_isqrt32((uint32_t)fixed[i]);
    b = osv_isqrt64(fixed[i]);
    r = osv_isqrt64_round(fixed[i]);
    toc(c);
    put32(c, a);
    put32(c, b);
    put32(c, r);
  }
  for (int i = 0; i < 3000; ++i) {
    int bits = 1 + (int)(lcg(&seed) % 64);
    uint64_t v = ((uint64_t)lcg(&seed) << 32) | lcg(&seed);
    if (bits < 64) v &= ((uint64_t)1 << bits) - 1;
    uint32_t a, b, r;
    tic(c);
    a = osv_isqrt32((uint32_t)v);
    b = osv_isqrt64(v);
    r = osv_isqrt64_round(v);
    toc(c);
    put32(c, a);
    put32(c, b);
    put32(c, r);
  }
  end(c);
}

static void g_morph(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u8 d = new_u8(c, w, h, 1), ip = new_u8(c, w, h, 1);
  size_t sb = osv_morph_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  static const int32_t k[3][2] = {{3, 3}, {5, 3}, {2, 7}};
  const char *names[2] = {"erode", "dilate"};
  for (int op = 0; op < 2; ++op) {
    begin(c, names[op]);
    for (int i = 0; i < 3; ++i) {
      tic(c);
      rc = op ? osv_dilate(&c->vgrey, &d, k[i][0], k[i][1], s, sb) : osv_erode(&c->vgrey, &d, k[i][0], k[i][1], s, sb);
      toc(c);
      puti(c, rc);
      put_u8img(c, d, 1);
    }
    /* in place */
    memcpy(ip.data, c->grey, (size_t)w * h);
    tic(c);
    rc = op ? osv_dilate(&ip, &ip, 3, 3, s, sb) : osv_erode(&ip, &ip, 3, 3, s, sb);
    toc(c);
    puti(c, rc);
    put_u8img(c, ip, 1);
    end(c);
  }
  free(s);
  free(d.data);
  free(ip.data);
}

static const osv_yuv_range RED = {0, 255, 0, 199, 191, 255};

static void g_blob_mask(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u8 m = new_u8(c, w, h, 1);
  const osv_yuv_range ranges[2] = {RED, {60, 200, 90, 140, 100, 170}};
  const osv_u8 *src[2] = {&c->vsynth, &c->vuyvy};
  begin(c, "blob_mask");
  for (int i = 0; i < 2; ++i)
    for (int r = 0; r < 2; ++r) {
      tic(c); rc = osv_blob_mask_uyvy(src[i], &ranges[r], &m); toc(c);
      puti(c, rc);
      put_u8img(c, m, 1);
    }
  end(c);
  free(m.data);
}

static int32_t blob_cap(int w, int h) {
  int32_t n = (int32_t)(((w + 1) / 2) * ((h + 1) / 2));
  return (n > 65535 ? 65535 : n) + 1;
}

/* Grey threshold mask (foreground = grey > t). */
static osv_u8 threshold_mask(vc_ctx *c, int t) {
  osv_u8 m = new_u8(c, c->w, c->h, 1);
  for (int i = 0; i < c->w * c->h; ++i) m.data[i] = (uint8_t)(c->grey[i] > t ? 255 : 0);
  return m;
}

static void g_label(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u16 lab = new_u16(c, w, h);
  size_t sb = osv_label_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  int32_t cap = (w * h > 65535 ? 65535 : w * h) + 1, n = 0; /* room for any 4-connected mask */
  osv_blob *blobs = (osv_blob *)xmalloc(c, (size_t)cap * sizeof(osv_blob));
  osv_u8 masks[2];
  masks[0] = threshold_mask(c, 110);
  masks[1] = new_u8(c, w, h, 1);
  osv_blob_mask_uyvy(&c->vsynth, &RED, &masks[1]);
  const char *names[2] = {"label4", "label8"};
  for (int conn = 0; conn < 2; ++conn) {
    begin(c, names[conn]);
    for (int i = 0; i < 2; ++i) {
      n = 0;
      tic(c); rc = osv_label(&masks[i], &lab, conn ? 8 : 4, blobs, cap, &n, s, sb); toc(c);
      puti(c, rc);
      puti(c, n);
      put_u16img(c, lab);
      for (int32_t l = 0; rc == OSV_OK && l <= n; ++l) put_blob(c, &blobs[l]);
    }
    /* too small a table: overflow */
    tic(c); rc = osv_label(&masks[0], &lab, conn ? 8 : 4, blobs, 3, &n, s, sb); toc(c);
    puti(c, rc);
    end(c);
  }
  /* statistics of the last label image again (4-connected threshold mask) */
  tic(c); rc = osv_label(&masks[0], &lab, 4, NULL, 0, &n, s, sb); toc(c);
  begin(c, "blob_stats");
  puti(c, rc);
  tic(c); rc = osv_blob_stats(&lab, n, blobs); toc(c);
  puti(c, rc);
  for (int32_t l = 0; l <= n; ++l) put_blob(c, &blobs[l]);
  end(c);
  free(masks[0].data);
  free(masks[1].data);
  free(blobs);
  free(s);
  free(lab.data);
}

static void g_region(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u16 lab = new_u16(c, w, h);
  size_t sb = osv_region_grow_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  int32_t cap = (w * h > 65535 ? 65535 : w * h) + 1, n = 0, n2 = 0;
  osv_region *reg = (osv_region *)xmalloc(c, (size_t)cap * sizeof(osv_region));
  static const int32_t gthr[2] = {8, 16};
  begin(c, "region_grow_grey");
  for (int i = 0; i < 2; ++i) {
    n = 0;
    tic(c); rc = osv_region_grow_grey(&c->vgrey, &lab, gthr[i], reg, cap, &n, s, sb); toc(c);
    puti(c, rc);
    puti(c, n);
    put_u16img(c, lab);
    for (int32_t l = 0; rc == OSV_OK && l <= n; ++l) put_region(c, &reg[l]);
  }
  end(c);
  begin(c, "region_grow_rgb");
  n = 0;
  tic(c); rc = osv_region_grow_rgb(&c->vrgb, &lab, 14, reg, cap, &n, s, sb); toc(c);
  puti(c, rc);
  puti(c, n);
  put_u16img(c, lab);
  for (int32_t l = 0; rc == OSV_OK && l <= n; ++l) put_region(c, &reg[l]);
  end(c);

  begin(c, "merge_small");
  static const uint32_t min_area[2] = {10, 60};
  for (int i = 0; i < 2; ++i) {
    n = 0;
    rc = osv_region_grow_grey(&c->vgrey, &lab, 10, reg, cap, &n, s, sb);
    puti(c, rc);
    puti(c, n);
    size_t mb = osv_regions_merge_small_scratch_bytes(n);
    void *ms = xmalloc(c, mb);
    n2 = 0;
    tic(c); rc = osv_regions_merge_small(&lab, reg, n, min_area[i], &n2, ms, mb); toc(c);
    free(ms);
    puti(c, rc);
    puti(c, n2);
    put_u16img(c, lab);
    for (int32_t l = 0; l <= n; ++l) put_region(c, &reg[l]);
  }
  end(c);
  free(reg);
  free(s);
  free(lab.data);
}

static void g_harris(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_s32 r = new_s32(c, w, h);
  size_t sb = osv_harris_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  static const int32_t cfg[3][3] = {{3, 2621, 8}, {5, 3932, 12}, {1, 0, 0}}; /* block, k, shift */
  enum { MAXN = 150 };
  osv_corner corners[MAXN];
  int32_t ncorner = 0;
  begin(c, "harris_response");
  for (int i = 0; i < 3; ++i) {
    tic(c); rc = osv_harris_response(&c->vgrey, &r, cfg[i][0], cfg[i][1], cfg[i][2], s, sb); toc(c);
    puti(c, rc);
    put_s32img(c, r);
  }
  end(c);
  /* corners of the first configuration */
  rc = osv_harris_response(&c->vgrey, &r, 3, 2621, 8, s, sb);
  begin(c, "harris_corners");
  puti(c, rc);
  static const int32_t thr[2] = {1000, 100000};
  for (int i = 0; i < 2; ++i) {
    tic(c); rc = osv_harris_corners(&r, thr[i], corners, MAXN, &ncorner); toc(c);
    puti(c, rc);
    puti(c, ncorner);
    for (int32_t k = 0; k < ncorner; ++k) {
      puti(c, corners[k].x);
      puti(c, corners[k].y);
      puti(c, corners[k].response);
    }
  }
  end(c);
  rc = osv_harris_corners(&r, 1000, corners, MAXN, &ncorner);
  begin(c, "feature_centroids");
  {
    /* left / middle / right of the bottom half (thesis 6.2.2), and everything */
    osv_rect rects[4] = {{0, h / 2, w / 3, h / 2},
                         {w / 3, h / 2, w / 3, h / 2},
                         {2 * w / 3, h / 2, w - 2 * w / 3, h / 2},
                         {0, 0, w, h}};
    osv_centroid cen[4];
    tic(c); rc = osv_feature_centroids(corners, ncorner, rects, 4, cen); toc(c);
    puti(c, rc);
    for (int k = 0; k < 4; ++k) {
      puti(c, cen[k].count);
      puti(c, cen[k].cx_q8);
      puti(c, cen[k].cy_q8);
    }
  }
  end(c);
  free(s);
  free(r.data);
}

static void g_flow(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_s32 u = new_s32(c, w, h), v = new_s32(c, w, h);
  size_t sb = osv_hs_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  /* fewer iterations on bigger frames keep the simulated run short */
  osv_hs_params p[2] = {{10000, 100, w * h > 20000 ? 1 : 2}, {777, 1, 1}};
  uint64_t left = 0, right = 0;
  begin(c, "horn_schunck");
  for (int i = 0; i < 2; ++i) {
    tic(c); rc = osv_horn_schunck(&c->vgrey, &c->vgrey1, &p[i], &u, &v, s, sb); toc(c);
    puti(c, rc);
    put_s32img(c, u);
    put_s32img(c, v);
  }
  end(c);
  rc = osv_horn_schunck(&c->vgrey, &c->vgrey1, &p[1], &u, &v, s, sb);
  begin(c, "flow_lr_sums");
  puti(c, rc);
  tic(c); rc = osv_flow_lr_sums(&u, &v, &left, &right); toc(c);
  puti(c, rc);
  put64(c, left);
  put64(c, right);
  end(c);
  begin(c, "flow_avoid_decide");
  {
    const uint64_t thr[4] = {0, (left + right) / 2, left + right, left + right - 1};
    for (int i = 0; i < 4; ++i) {
      osv_move m;
      tic(c); m = osv_flow_avoid_decide(left, right, thr[i]); toc(c);
      puti(c, (int32_t)m);
      tic(c); m = osv_flow_avoid_decide(right, left, thr[i]); toc(c);
      puti(c, (int32_t)m);
    }
  }
  end(c);
  free(s);
  free(u.data);
  free(v.data);
}

static void g_remap(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u8 g = new_u8(c, w, h, 1), rgb = new_u8(c, w, h, 3);
  const uint8_t *blob[2] = {c->remap5, c->remap8};
  size_t bytes[2] = {c->remap5_bytes, c->remap8_bytes};
  osv_remap_table t[2];
  int ok[2];
  begin(c, "remap_table_parse");
  for (int i = 0; i < 2; ++i) {
    tic(c); rc = osv_remap_table_parse(blob[i], bytes[i], &t[i]); toc(c);
    ok[i] = rc == OSV_OK;
    puti(c, rc);
    if (ok[i]) {
      puti(c, t[i].width);
      puti(c, t[i].height);
      puti(c, t[i].frac_bits);
      put32(c, (uint32_t)((const uint8_t *)t[i].map - blob[i]));
    }
    tic(c); rc = osv_remap_table_parse(blob[i], bytes[i] - 1, &t[1 - i]); toc(c); /* truncated */
    puti(c, rc);
  }
  /* the truncated call may have written t[1 - i]: parse again */
  for (int i = 0; i < 2; ++i) osv_remap_table_parse(blob[i], bytes[i], &t[i]);
  end(c);
  begin(c, "remap_grey");
  for (int i = 0; i < 2; ++i) {
    if (!ok[i]) continue;
    tic(c); rc = osv_remap_grey(&c->vgrey, &g, &t[i], (uint8_t)(i ? 200 : 0)); toc(c);
    puti(c, rc);
    put_u8img(c, g, 1);
  }
  end(c);
  begin(c, "remap_rgb");
  for (int i = 0; i < 2; ++i) {
    if (!ok[i]) continue;
    tic(c); rc = osv_remap_rgb(&c->vrgb, &rgb, &t[i], (uint8_t)(i ? 0 : 77)); toc(c);
    puti(c, rc);
    put_u8img(c, rgb, 3);
  }
  end(c);
  free(g.data);
  free(rgb.data);
}

static void g_behaviour(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  osv_u16 lab = new_u16(c, w, h);
  osv_u8 map = new_u8(c, w, h, 1);
  int16_t *heights = (int16_t *)xmalloc(c, (size_t)w * sizeof(int16_t));
  size_t sb = osv_region_grow_scratch_bytes(w, h);
  void *s = xmalloc(c, sb);
  int32_t cap = (w * h > 65535 ? 65535 : w * h) + 1, n = 0;
  osv_region *reg = (osv_region *)xmalloc(c, (size_t)cap * sizeof(osv_region));
  osv_avoid_result ar;

  rc = osv_region_grow_grey(&c->vgrey, &lab, 12, reg, cap, &n, s, sb);
  uint16_t gl = osv_u16_row(lab, h - 1)[w / 2];
  begin(c, "ground_map");
  puti(c, rc);
  puti(c, gl);
  tic(c); rc = osv_ground_map(&lab, gl, &map, heights); toc(c);
  puti(c, rc);
  put_u8img(c, map, 1);
  for (int x = 0; x < w; ++x) put16(c, (uint16_t)heights[x]);
  tic(c); rc = osv_ground_map(&lab, 1, NULL, heights); toc(c);
  puti(c, rc);
  for (int x = 0; x < w; ++x) put16(c, (uint16_t)heights[x]);
  end(c);

  begin(c, "column_heights");
  {
    osv_u8 m = threshold_mask(c, 70);
    tic(c); rc = osv_column_heights(&m, heights); toc(c);
    puti(c, rc);
    for (int x = 0; x < w; ++x) put16(c, (uint16_t)heights[x]);
    free(m.data);
  }
  end(c);

  begin(c, "avoid_decide");
  {
    /* heights of the ground map, and a synthetic profile */
    int16_t *syn = (int16_t *)xmalloc(c, (size_t)w * sizeof(int16_t));
    for (int x = 0; x < w; ++x) syn[x] = (int16_t)(20 + (x * 37) % 23 + (x < w / 3 ? 5 : 0));
    osv_ground_map(&lab, gl, NULL, heights);
    const osv_avoid_params ps[4] = {{30, 80}, {0, 1}, {24, 40}, {10, 4 * w}};
    for (int i = 0; i < 4; ++i) {
      tic(c); rc = osv_avoid_decide(heights, w, &ps[i], &ar); toc(c);
      puti(c, rc);
      put_avoid(c, &ar);
      tic(c); rc = osv_avoid_decide(syn, w, &ps[i], &ar); toc(c);
      puti(c, rc);
      put_avoid(c, &ar);
    }
    free(syn);
  }
  end(c);

  begin(c, "boundary_vector");
  {
    int16_t *dist = (int16_t *)xmalloc(c, (size_t)w * sizeof(int16_t));
    int32_t nd = 0;
    static const int32_t steps[3] = {8, 5, 40};
    for (int i = 0; i < 3; ++i) {
      tic(c); rc = osv_boundary_vector(&lab, steps[i], dist, &nd); toc(c);
      puti(c, rc);
      puti(c, nd);
      for (int k = 0; k < nd; ++k) put16(c, (uint16_t)dist[k]);
    }
    free(dist);
  }
  end(c);
  free(s);
  free(reg);

  begin(c, "seg_avoid");
  {
    size_t ab = osv_seg_avoid_scratch_bytes(w, h);
    void *as = xmalloc(c, ab);
    const osv_seg_avoid_params ps[2] = {{12, 30, 3, {30, 80}}, {6, 1, 0, {10, 40}}};
    for (int i = 0; i < 2; ++i) {
      tic(c); rc = osv_seg_avoid(&c->vgrey, &ps[i], &lab, &map, heights, &ar, as, ab); toc(c);
      puti(c, rc);
      put_u16img(c, lab);
      put_u8img(c, map, 1);
      for (int x = 0; x < w; ++x) put16(c, (uint16_t)heights[x]);
      put_avoid(c, &ar);
    }
    free(as);
  }
  end(c);

  begin(c, "path_finder");
  {
    const osv_path_finder_params ps[2] = {{h / 4, 12, {10, 80}}, {h / 2, 20, {30, 40}}};
    for (int i = 0; i < 2; ++i) {
      size_t pb = osv_path_finder_scratch_bytes(w, ps[i].band_rows);
      void *pscr = xmalloc(c, pb);
      osv_u16 band = osv_u16_view(lab.data, w, ps[i].band_rows, w);
      tic(c); rc = osv_path_finder(&c->vgrey, &ps[i], &band, heights, &ar, pscr, pb); toc(c);
      puti(c, rc);
      put_u16img(c, band);
      for (int x = 0; x < w; ++x) put16(c, (uint16_t)heights[x]);
      put_avoid(c, &ar);
      free(pscr);
    }
  }
  end(c);
  free(heights);
  free(map.data);
  free(lab.data);
}

static void put_dock(vc_ctx *c, const osv_dock_result *r) {
  puti(c, (int32_t)r->state);
  put_blob(c, &r->top);
  put_blob(c, &r->bottom);
  put_blob(c, &r->left);
  put_blob(c, &r->right);
  puti(c, r->tb_dist);
  puti(c, r->lr_dist);
  puti(c, r->lr_dx);
  puti(c, r->lr_dy);
  puti(c, r->nblobs);
}

static osv_dock_params dock_params(void) {
  osv_dock_params p;
  p.red = RED;
  p.y_on = 200;
  p.fill_dilate = 5;
  p.grow_dilate = 5;
  p.min_area = 10;
  p.min_tb_dy = 20;
  p.band = 60;
  p.cone_num = 1;
  p.cone_den = 2;
  p.area_ratio = 2;
  p.align_tol = 3;
  return p;
}

static void g_led_dock(vc_ctx *c) {
  int w = c->w, h = c->h, rc;
  const osv_u8 *src[2] = {&c->vsynth, &c->vuyvy};
  begin(c, "find_led");
  {
    size_t lb = osv_led_scratch_bytes(w, h);
    void *ls = xmalloc(c, lb);
    /* the last window (reddish) finds blobs in the real frame too */
    const osv_led_params ps[4] = {
        {RED, 20, 0, 40}, {RED, 20, 3, 40}, {RED, 500, 3, 10}, {{0, 255, 0, 140, 150, 255}, 10, 3, 40}};
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 4; ++k) {
        osv_led_result r;
        tic(c); rc = osv_find_led(src[i], &ps[k], &r, ls, lb); toc(c);
        puti(c, rc);
        puti(c, r.found);
        put_blob(c, &r.blob);
        puti(c, (int32_t)r.move);
      }
    free(ls);
  }
  end(c);

  osv_dock_params dp = dock_params();
  begin(c, "find_dock");
  {
    size_t db = osv_dock_scratch_bytes(w, h);
    void *ds = xmalloc(c, db);
    for (int i = 0; i < 2; ++i) {
      osv_dock_result r;
      tic(c); rc = osv_find_dock(src[i], &dp, &r, ds, db); toc(c);
      puti(c, rc);
      put_dock(c, &r);
    }
    free(ds);
  }
  end(c);

  begin(c, "dock_classify");
  {
    /* on the raw red blobs of the synthetic frame, several tolerances */
    osv_u8 m = new_u8(c, w, h, 1);
    osv_u16 lab = new_u16(c, w, h);
    size_t sb = osv_label_scratch_bytes(w, h);
    void *s = xmalloc(c, sb);
    int32_t cap = blob_cap(w, h), n = 0;
    osv_blob *blobs = (osv_blob *)xmalloc(c, (size_t)cap * sizeof(osv_blob));
    osv_blob_mask_uyvy(&c->vsynth, &RED, &m);
    rc = osv_label(&m, &lab, 8, blobs, cap, &n, s, sb);
    puti(c, rc);
    puti(c, n);
    for (int k = 0; k < 4; ++k) {
      osv_dock_params q = dp;
      q.align_tol = k;
      q.min_tb_dy = 10 + 5 * k;
      q.area_ratio = 1 + k;
      osv_dock_result r;
      tic(c); rc = osv_dock_classify(blobs, n, &q, &r); toc(c);
      puti(c, rc);
      put_dock(c, &r);
    }
    free(blobs);
    free(s);
    free(lab.data);
    free(m.data);
  }
  end(c);
}

/* ---- driver ---------------------------------------------------------------- */
typedef struct {
  const char *name;
  void (*fn)(vc_ctx *);
} group;

static const group GROUPS[] = {
    {"colour", g_colour},   {"downscale", g_downscale},
    {"sobel", g_sobel},     {"canny", g_canny},
    {"colour_gradient", g_colour_gradient},
    {"isqrt", g_isqrt},     {"morph", g_morph},
    {"blob_mask", g_blob_mask},
    {"label", g_label},     {"region", g_region},
    {"harris", g_harris},   {"flow", g_flow},
    {"remap", g_remap},     {"behaviour", g_behaviour},
    {"led_dock", g_led_dock},
};
#define NGROUPS (sizeof GROUPS / sizeof GROUPS[0])

const char *const vc_groups[] = {"colour", "downscale", "sobel", "canny", "colour_gradient", "isqrt", "morph",
                                 "blob_mask", "label", "region", "harris", "flow", "remap", "behaviour",
                                 "led_dock", NULL};

/* name is one of the comma-separated items of list */
static int in_list(const char *list, const char *name) {
  size_t n = strlen(name);
  for (const char *p = list; *p;) {
    size_t len = strcspn(p, ",");
    if (len == n && strncmp(p, name, n) == 0) return 1;
    p += len + (p[len] == ',');
  }
  return 0;
}

int vc_run(const char *which, const char *indir, const char *outdir, int w, int h, vc_counter_fn counter,
           FILE *log) {
  vc_ctx c;
  memset(&c, 0, sizeof c);
  c.w = w;
  c.h = h;
  c.indir = indir;
  c.outdir = outdir;
  c.log = log;
  c.counter = counter;
  int all = strcmp(which, "all") == 0;
  for (const char *p = which; !all && *p; p += strcspn(p, ",") + (p[strcspn(p, ",")] == ',')) {
    size_t len = strcspn(p, ","), i = 0;
    while (i < NGROUPS && !(strlen(GROUPS[i].name) == len && strncmp(p, GROUPS[i].name, len) == 0)) ++i;
    if (i == NGROUPS) {
      fprintf(log, "vc: unknown group '%.*s'\n", (int)len, p);
      return 1;
    }
  }
  if (w < 8 || h < 8 || (w & 3)) {
    fprintf(log, "vc: bad size %dx%d (width a multiple of 4, >= 8)\n", w, h);
    return 1;
  }
  if (!load_inputs(&c)) return 2;
  for (size_t i = 0; i < NGROUPS && !c.io_error; ++i)
    if (all || in_list(which, GROUPS[i].name)) GROUPS[i].fn(&c);
  free(c.grey);
  free(c.grey1);
  free(c.rgb);
  free(c.uyvy);
  free(c.synth);
  free(c.remap5);
  free(c.remap8);
  free(c.out);
  return c.io_error ? 2 : 0;
}
