#include "orgsim/models/camera/yuv422.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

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
  Image out;
  out.width = width;
  out.height = height;
  out.id = src.id;
  out.rgb.assign(size_t(width) * height * 3, 0);
  if (src.width == 0 || src.height == 0 || width == 0 || height == 0) return out;
  const cv::Mat in(int(src.height), int(src.width), CV_8UC3, const_cast<uint8_t*>(src.rgb.data()));
  cv::Mat dst(int(height), int(width), CV_8UC3, out.rgb.data());
  cv::resize(in, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

std::vector<uint8_t> rgb_to_yuv422(const Image& img, YuvOrder order, YuvRange range) {
  if (img.width % 2) throw std::invalid_argument("rgb_to_yuv422: odd width");
  const bool limited = range == YuvRange::Limited;
  auto clamp8 = [](double v) { return uint8_t(std::clamp<long>(std::lround(v), 0, 255)); };
  auto luma = [&](const uint8_t* p) {
    const double y = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    return limited ? 16.0 + y * 219.0 / 255.0 : y;
  };
  auto cb = [&](const uint8_t* p) {
    const double c = -0.168736 * p[0] - 0.331264 * p[1] + 0.5 * p[2];
    return 128.0 + (limited ? c * 224.0 / 255.0 : c);
  };
  auto cr = [&](const uint8_t* p) {
    const double c = 0.5 * p[0] - 0.418688 * p[1] - 0.081312 * p[2];
    return 128.0 + (limited ? c * 224.0 / 255.0 : c);
  };
  std::vector<uint8_t> out(size_t(img.width) * img.height * 2);
  uint8_t* o = out.data();
  for (uint32_t y = 0; y < img.height; ++y) {
    const uint8_t* row = img.rgb.data() + size_t(y) * img.width * 3;
    for (uint32_t x = 0; x < img.width; x += 2, o += 4) {
      const uint8_t* p0 = row + size_t(x) * 3;
      const uint8_t* p1 = p0 + 3;
      const uint8_t y0 = clamp8(luma(p0)), y1 = clamp8(luma(p1));
      const uint8_t u = clamp8((cb(p0) + cb(p1)) / 2), v = clamp8((cr(p0) + cr(p1)) / 2);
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
