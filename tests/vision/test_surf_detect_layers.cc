// osv_surf_fixed_detect_layers (the detector with its response layers from
// an accelerator) gives osv_surf_fixed_detect's keypoints byte for byte:
// without a layer function, with one that supplies every layer (computed
// independently through osv_surf_fixed_hessian), and with one that takes
// only the layers a 51-pixel filter limit allows (the FPGA's), on real
// pictures. A layer function that corrupts a layer changes the result
// (the comparison can fail), and an error from it is returned.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "orgsim/vision/surf.h"
#include "vision_test_util.hpp"

namespace {

struct LayerCtx {
  int32_t max_filter = 1 << 30;
  int calls = 0, taken = 0;
  bool corrupt = false, fail = false;
};

int layer_by_hessian(void *p, const osv_u32 *ii, int32_t L, int32_t step, int32_t i0, int32_t i1,
                     int32_t j0, int32_t j1, int32_t *layer, int32_t cols) {
  auto *c = static_cast<LayerCtx *>(p);
  ++c->calls;
  if (c->fail) return -1;
  if (L > c->max_filter) return 0;
  ++c->taken;
  for (int32_t i = i0; i <= i1; ++i)
    for (int32_t j = j0; j <= j1; ++j) {
      int32_t det = 0;
      if (osv_surf_fixed_hessian(ii, j * step, i * step, L, &det, nullptr) != OSV_OK) return -1;
      layer[i * cols + j] = det;
    }
  // Corrupt: octave 0's second layer (the middle one of its first
  // non-maximum suppression) all zero.
  if (c->corrupt && c->taken == 2)
    for (int32_t i = i0; i <= i1; ++i)
      for (int32_t j = j0; j <= j1; ++j) layer[i * cols + j] = 0;
  return 1;
}

struct Result {
  int rc;
  std::vector<osv_surf_kp> kps;
};

Result detect(const cv::Mat &g, osv_surf_layer_fn fn, LayerCtx *ctx) {
  osv_u8 src = osv_u8_view(g.data, g.cols, g.rows, int32_t(g.step));
  std::vector<uint32_t> iid(size_t(g.cols + 1) * (g.rows + 1));
  osv_u32 ii = osv_u32_view(iid.data(), g.cols + 1, g.rows + 1, g.cols + 1);
  EXPECT_EQ(osv_surf_integral(&src, &ii), OSV_OK);
  osv_surf_params p;
  osv_surf_default_params(&p);
  const size_t bytes = osv_surf_detect_scratch_bytes(g.cols, g.rows, &p);
  std::vector<uint8_t> scratch(bytes);
  Result r;
  r.kps.resize(512);
  int32_t n = 0;
  if (fn == nullptr && ctx == nullptr) {
    r.rc = osv_surf_fixed_detect(&ii, &p, r.kps.data(), 512, &n, scratch.data(), bytes);
  } else {
    r.rc = osv_surf_fixed_detect_layers(&ii, &p, r.kps.data(), 512, &n, scratch.data(), bytes, fn,
                                        ctx);
  }
  r.kps.resize(size_t(n));
  return r;
}

bool same(const Result &a, const Result &b) {
  return a.rc == b.rc && a.kps.size() == b.kps.size() &&
         std::memcmp(a.kps.data(), b.kps.data(), a.kps.size() * sizeof(osv_surf_kp)) == 0;
}

TEST(VisionSurfDetectLayers, SameKeypointsAsTheDetector) {
  for (const char *name : {"box.png", "box_in_scene.png", "graf1.png"}) {
    cv::Mat g = vt::load_grey(name);
    const Result ref = detect(g, nullptr, nullptr);
    ASSERT_EQ(ref.rc, OSV_OK);
    ASSERT_GT(ref.kps.size(), 20u) << name;
    LayerCtx none;
    EXPECT_TRUE(same(detect(g, nullptr, &none), ref)) << name;
    LayerCtx all;
    EXPECT_TRUE(same(detect(g, layer_by_hessian, &all), ref)) << name;
    EXPECT_EQ(all.taken, all.calls);
    LayerCtx fpga;
    fpga.max_filter = 51;
    EXPECT_TRUE(same(detect(g, layer_by_hessian, &fpga), ref)) << name;
    EXPECT_GT(fpga.taken, 0);
    EXPECT_LT(fpga.taken, fpga.calls);
  }
}

TEST(VisionSurfDetectLayers, ACorruptLayerOrAnErrorShows) {
  cv::Mat g = vt::load_grey("box.png");
  const Result ref = detect(g, nullptr, nullptr);
  LayerCtx bad;
  bad.corrupt = true;
  const Result r = detect(g, layer_by_hessian, &bad);
  EXPECT_EQ(r.rc, OSV_OK);
  EXPECT_FALSE(same(r, ref));
  LayerCtx fail;
  fail.fail = true;
  EXPECT_EQ(detect(g, layer_by_hessian, &fail).rc, OSV_ERR_ARG);
}

}  // namespace
