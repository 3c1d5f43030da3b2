#include "orgsim/models/camera/yuv422.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "camera/opencv_backend.h"

namespace orgsim::models {

const char* yuv_order_name(YuvOrder order) {
  switch (order) {
    case YuvOrder::YUYV: return "YUYV";
    case YuvOrder::YVYU: return "YVYU";
    case YuvOrder::UYVY: return "UYVY";
    case YuvOrder::VYUY: return "VYUY";
  }
  return "?";
}

Image scale_image(const Image& src, uint32_t width, uint32_t height) {
  if (src.width == width && src.height == height) return src;
  return camera_backend().scale(src, width, height);
}

std::vector<uint8_t> rgb_to_yuv422(const Image& img, YuvOrder order, YuvRange range) {
  if (img.width % 2) throw std::invalid_argument("rgb_to_yuv422: odd width");
  // BT.601 coefficients in 1/65536 (full range as libjpeg's FIX(); limited
  // range scaled by 219/255 and 224/255). Integer arithmetic: every host
  // computes the same bytes.
  struct Coefficients {
    int32_t yr, yg, yb, ur, ug, ub, vr, vg, vb, y_offset;
  };
  static constexpr Coefficients kFull{19595, 38470, 7471,   -11059, -21709,
                                      32768, 32768, -27439, -5329,  0};
  static constexpr Coefficients kLimited{16829, 33039, 6416,   -9714, -19070,
                                         28784, 28784, -24103, -4681, 16};
  const Coefficients& k = range == YuvRange::Limited ? kLimited : kFull;
  auto clamp8 = [](int32_t v) { return uint8_t(std::clamp<int32_t>(v, 0, 255)); };
  // Arithmetic shifts round half up (towards +infinity), also for negatives.
  auto luma = [&](const uint8_t* p) {
    return clamp8(k.y_offset + ((k.yr * p[0] + k.yg * p[1] + k.yb * p[2] + (1 << 15)) >> 16));
  };
  auto chroma = [&](const uint8_t* a, const uint8_t* b, int32_t cr, int32_t cg, int32_t cb) {
    const int32_t sum = cr * (a[0] + b[0]) + cg * (a[1] + b[1]) + cb * (a[2] + b[2]);
    return clamp8(128 + ((sum + (1 << 16)) >> 17));
  };
  std::vector<uint8_t> out(size_t(img.width) * img.height * 2);
  uint8_t* o = out.data();
  for (uint32_t y = 0; y < img.height; ++y) {
    const uint8_t* row = img.rgb.data() + size_t(y) * img.width * 3;
    for (uint32_t x = 0; x < img.width; x += 2, o += 4) {
      const uint8_t* p0 = row + size_t(x) * 3;
      const uint8_t* p1 = p0 + 3;
      const uint8_t y0 = luma(p0), y1 = luma(p1);
      const uint8_t u = chroma(p0, p1, k.ur, k.ug, k.ub), v = chroma(p0, p1, k.vr, k.vg, k.vb);
      switch (order) {
        case YuvOrder::YUYV: o[0] = y0, o[1] = u, o[2] = y1, o[3] = v; break;
        case YuvOrder::YVYU: o[0] = y0, o[1] = v, o[2] = y1, o[3] = u; break;
        case YuvOrder::UYVY: o[0] = u, o[1] = y0, o[2] = v, o[3] = y1; break;
        case YuvOrder::VYUY: o[0] = v, o[1] = y0, o[2] = u, o[3] = y1; break;
      }
    }
  }
  return out;
}

}  // namespace orgsim::models
