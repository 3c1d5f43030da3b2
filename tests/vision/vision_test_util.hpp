// Shared helpers for the vision tests: OpenCV <-> osv views, test images,
// synthetic frames.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "orgsim/vision/vision.h"

#ifndef ORGSIM_OPENCV_DATA
#define ORGSIM_OPENCV_DATA "/usr/share/doc/opencv-doc/examples/data"
#endif

namespace vt {

inline std::string data_path(const std::string &name) { return std::string(ORGSIM_OPENCV_DATA) + "/" + name; }

// Grey (IMREAD_GRAYSCALE) or RGB (channels swapped from OpenCV's BGR).
inline cv::Mat load_grey(const std::string &name) {
  cv::Mat m = cv::imread(data_path(name), cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(m.empty()) << "missing test image " << data_path(name);
  return m;
}
inline cv::Mat load_rgb(const std::string &name) {
  cv::Mat m = cv::imread(data_path(name), cv::IMREAD_COLOR);
  EXPECT_FALSE(m.empty()) << "missing test image " << data_path(name);
  if (!m.empty()) cv::cvtColor(m, m, cv::COLOR_BGR2RGB);
  return m;
}

// Views. Width is in pixels; for CV_8UC3 a pixel is 3 bytes, for UYVY
// (CV_8UC2) 2 bytes.
inline osv_u8 v8(const cv::Mat &m) {
  CV_Assert(m.depth() == CV_8U);
  return osv_u8_view(const_cast<uchar *>(m.data), m.cols, m.rows, static_cast<int32_t>(m.step));
}
inline osv_s16 vs16(const cv::Mat &m) {
  CV_Assert(m.type() == CV_16SC1);
  return osv_s16_view(reinterpret_cast<int16_t *>(const_cast<uchar *>(m.data)), m.cols, m.rows,
                      static_cast<int32_t>(m.step / 2));
}
inline osv_u16 vu16(const cv::Mat &m) {
  CV_Assert(m.type() == CV_16UC1);
  return osv_u16_view(reinterpret_cast<uint16_t *>(const_cast<uchar *>(m.data)), m.cols, m.rows,
                      static_cast<int32_t>(m.step / 2));
}
inline osv_s32 vs32(const cv::Mat &m) {
  CV_Assert(m.type() == CV_32SC1);
  return osv_s32_view(reinterpret_cast<int32_t *>(const_cast<uchar *>(m.data)), m.cols, m.rows,
                      static_cast<int32_t>(m.step / 4));
}

inline cv::Mat random_u8(int rows, int cols, int type, unsigned seed) {
  cv::Mat m(rows, cols, type);
  std::mt19937 rng(seed);
  for (size_t i = 0; i < m.total() * m.elemSize(); ++i) m.data[i] = static_cast<uchar>(rng() & 0xff);
  return m;
}

// Studio-swing BT.601 UYVY (CV_8UC2) from RGB, double precision; U/V of a
// pixel pair averaged. Only used to make realistic camera-like frames.
inline cv::Mat rgb_to_uyvy(const cv::Mat &rgb) {
  CV_Assert(rgb.type() == CV_8UC3 && rgb.cols % 2 == 0);
  cv::Mat out(rgb.rows, rgb.cols, CV_8UC2);
  auto clamp = [](double v) { return static_cast<uchar>(std::lround(std::min(255.0, std::max(0.0, v)))); };
  for (int y = 0; y < rgb.rows; ++y) {
    const uchar *s = rgb.ptr(y);
    uchar *d = out.ptr(y);
    for (int x = 0; x < rgb.cols; x += 2) {
      double Y[2], U = 0, V = 0;
      for (int k = 0; k < 2; ++k) {
        double r = s[3 * (x + k)] / 255.0, g = s[3 * (x + k) + 1] / 255.0, b = s[3 * (x + k) + 2] / 255.0;
        Y[k] = 16 + 65.481 * r + 128.553 * g + 24.966 * b;
        U += 0.5 * (128 - 37.797 * r - 74.203 * g + 112.0 * b);
        V += 0.5 * (128 + 112.0 * r - 93.786 * g - 18.214 * b);
      }
      d[2 * x + 0] = clamp(U);
      d[2 * x + 1] = clamp(Y[0]);
      d[2 * x + 2] = clamp(V);
      d[2 * x + 3] = clamp(Y[1]);
    }
  }
  return out;
}

// Number of differing elements and the largest absolute difference.
struct Diff {
  long long count = 0;
  double max_abs = 0;
};
inline Diff diff(const cv::Mat &a, const cv::Mat &b) {
  CV_Assert(a.size() == b.size() && a.type() == b.type());
  cv::Mat d;
  cv::absdiff(a, b, d);
  Diff r;
  cv::Mat flat = d.reshape(1);
  double mn, mx;
  cv::minMaxLoc(flat, &mn, &mx);
  r.max_abs = mx;
  r.count = cv::countNonZero(flat);
  return r;
}

// Scratch buffer (8-byte aligned) of at least n bytes.
struct Scratch {
  std::vector<uint64_t> mem;
  explicit Scratch(size_t n) : mem(n / 8 + 2) {}
  void *p() { return mem.data(); }
  size_t n() const { return mem.size() * 8; }
};

}  // namespace vt
