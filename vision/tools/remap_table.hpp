// Host-side helpers (C++/OpenCV) to turn floating-point remap maps into the
// integer table consumed by osv_remap_* and to (de)serialise it. Used by the
// osv-calibrate tool and by the tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "orgsim/vision/undistort.h"

namespace osv_host {

// mapx/mapy: CV_32FC1 source coordinates per destination pixel. Each is
// quantised to 1/2^frac_bits (round to nearest, as cv::convertMaps does)
// and split into floor + fraction. Far-outside coordinates are clamped to
// the int16 range (they read the border value either way).
inline std::vector<osv_remap_entry> quantise_maps(const cv::Mat &mapx, const cv::Mat &mapy, int frac_bits) {
  CV_Assert(mapx.type() == CV_32FC1 && mapy.type() == CV_32FC1 && mapx.size() == mapy.size());
  const int one = 1 << frac_bits;
  std::vector<osv_remap_entry> out(static_cast<size_t>(mapx.rows) * mapx.cols);
  for (int y = 0; y < mapx.rows; ++y) {
    for (int x = 0; x < mapx.cols; ++x) {
      auto q = [&](float v, int16_t &i, uint8_t &f) {
        double s = std::nearbyint(static_cast<double>(v) * one);
        const double lim = 30000.0 * one;
        if (!(s > -lim)) s = -lim;  // also catches NaN
        if (s > lim) s = lim;
        long long qi = static_cast<long long>(s);
        long long fl = qi >= 0 ? qi / one : -((-qi + one - 1) / one);
        i = static_cast<int16_t>(fl);
        f = static_cast<uint8_t>(qi - fl * one);
      };
      osv_remap_entry &e = out[static_cast<size_t>(y) * mapx.cols + x];
      q(mapx.at<float>(y, x), e.x, e.fx);
      q(mapy.at<float>(y, x), e.y, e.fy);
    }
  }
  return out;
}

inline void put32(std::vector<uint8_t> &b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

inline std::vector<uint8_t> serialise(int width, int height, int frac_bits, const std::vector<osv_remap_entry> &m) {
  static const uint8_t magic[8] = {'O', 'S', 'V', 'R', 'M', 'A', 'P', '1'};
  std::vector<uint8_t> b(magic, magic + 8);
  b.reserve(OSV_REMAP_HEADER_BYTES + 6 * m.size());
  put32(b, static_cast<uint32_t>(width));
  put32(b, static_cast<uint32_t>(height));
  put32(b, static_cast<uint32_t>(frac_bits));
  for (const osv_remap_entry &e : m) {
    uint16_t x = static_cast<uint16_t>(e.x), y = static_cast<uint16_t>(e.y);
    b.push_back(static_cast<uint8_t>(x));
    b.push_back(static_cast<uint8_t>(x >> 8));
    b.push_back(static_cast<uint8_t>(y));
    b.push_back(static_cast<uint8_t>(y >> 8));
    b.push_back(e.fx);
    b.push_back(e.fy);
  }
  return b;
}

inline bool write_file(const std::string &path, const std::vector<uint8_t> &b) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char *>(b.data()), static_cast<std::streamsize>(b.size()));
  return static_cast<bool>(f);
}

}  // namespace osv_host
