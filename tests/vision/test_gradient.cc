// Gradients: Sobel, magnitude, Canny, colour gradient.
#include "vision_test_util.hpp"

namespace {

std::vector<cv::Mat> grey_inputs() {
  std::vector<cv::Mat> v = {vt::load_grey("building.jpg"), vt::load_grey("sudoku.png"),
                            vt::load_grey("fruits.jpg"), vt::random_u8(37, 53, CV_8UC1, 7),
                            vt::random_u8(1, 9, CV_8UC1, 8), vt::random_u8(9, 1, CV_8UC1, 9),
                            vt::random_u8(2, 2, CV_8UC1, 10)};
  return v;
}

void my_sobel(const cv::Mat &g, cv::Mat &gx, cv::Mat &gy) {
  gx.create(g.size(), CV_16SC1);
  gy.create(g.size(), CV_16SC1);
  osv_u8 s = vt::v8(g);
  osv_s16 a = vt::vs16(gx), b = vt::vs16(gy);
  ASSERT_EQ(osv_sobel(&s, &a, &b), OSV_OK);
}

// Exact: integer Sobel, same kernel and border (replicate) as OpenCV's.
TEST(VisionGradient, SobelExactVsOpenCV) {
  for (const cv::Mat &g : grey_inputs()) {
    cv::Mat gx, gy, cx, cy;
    my_sobel(g, gx, gy);
    cv::Sobel(g, cx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(g, cy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
    EXPECT_EQ(vt::diff(gx, cx).count, 0) << g.size();
    EXPECT_EQ(vt::diff(gy, cy).count, 0) << g.size();
  }
}

// A window never reads outside itself: its result equals that of a copy.
TEST(VisionGradient, SobelOnWindowEqualsCopy) {
  cv::Mat g = vt::load_grey("building.jpg");
  cv::Rect roi(33, 41, 120, 77);
  cv::Mat ax, ay, bx, by;
  my_sobel(g(roi), ax, ay);
  my_sobel(g(roi).clone(), bx, by);
  EXPECT_EQ(vt::diff(ax, bx).count, 0);
  EXPECT_EQ(vt::diff(ay, by).count, 0);
}

// L1 exact; L2 exact against round(sqrt()) in double (integer square root
// with exact rounding).
TEST(VisionGradient, MagnitudeExact) {
  cv::Mat g = vt::load_grey("fruits.jpg"), gx, gy;
  my_sobel(g, gx, gy);
  cv::Mat l1(g.size(), CV_16UC1), l2(g.size(), CV_16UC1);
  osv_s16 a = vt::vs16(gx), b = vt::vs16(gy);
  osv_u16 d1 = vt::vu16(l1), d2 = vt::vu16(l2);
  ASSERT_EQ(osv_grad_mag_l1(&a, &b, &d1), OSV_OK);
  ASSERT_EQ(osv_grad_mag_l2(&a, &b, &d2), OSV_OK);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) {
      int u = gx.at<short>(y, x), v = gy.at<short>(y, x);
      ASSERT_EQ(l1.at<ushort>(y, x), std::abs(u) + std::abs(v));
      ASSERT_EQ(l2.at<ushort>(y, x), std::lround(std::sqrt(double(u) * u + double(v) * v)));
    }
  // all representable magnitudes, including the extremes
  for (int u = -1020; u <= 1020; u += 3)
    for (int v = -1020; v <= 1020; v += 7) {
      int16_t uu = int16_t(u), vv = int16_t(v);
      uint16_t out = 0;
      osv_s16 ua = osv_s16_view(&uu, 1, 1, 1), va = osv_s16_view(&vv, 1, 1, 1);
      osv_u16 o = osv_u16_view(&out, 1, 1, 1);
      ASSERT_EQ(osv_grad_mag_l2(&ua, &va, &o), OSV_OK);
      ASSERT_EQ(out, std::lround(std::sqrt(double(u) * u + double(v) * v)));
    }
}

cv::Mat my_canny(const cv::Mat &g, int lo, int hi, bool l2) {
  cv::Mat e(g.size(), CV_8UC1);
  vt::Scratch s(osv_canny_scratch_bytes(g.cols, g.rows));
  osv_u8 a = vt::v8(g), b = vt::v8(e);
  EXPECT_EQ(osv_canny(&a, &b, lo, hi, l2 ? 1 : 0, s.p(), s.n()), OSV_OK);
  return e;
}

// Exact (0 differing pixels): same Sobel, same integer magnitude, the same
// tan(22.5) test in Q15 and the same tie rules in non-maximum suppression,
// and hysteresis is order independent.
TEST(VisionGradient, CannyExactVsOpenCV) {
  const int th[][2] = {{50, 150}, {100, 200}, {20, 60}, {200, 200}};
  for (const cv::Mat &g : grey_inputs()) {
    for (auto &t : th) {
      for (bool l2 : {false, true}) {
        cv::Mat ref;
        cv::Canny(g, ref, t[0], t[1], 3, l2);
        cv::Mat mine = my_canny(g, t[0], t[1], l2);
        EXPECT_EQ(vt::diff(mine, ref).count, 0) << g.size() << " " << t[0] << "/" << t[1] << " l2=" << l2;
        if (g.total() > 10000) {
          EXPECT_GT(cv::countNonZero(ref), 500);  // not vacuous
        }
      }
    }
  }
}

TEST(VisionGradient, CannyWindowAndScratchChecks) {
  cv::Mat g = vt::load_grey("building.jpg");
  cv::Rect roi(20, 30, 200, 150);
  EXPECT_EQ(vt::diff(my_canny(g(roi), 50, 150, false), my_canny(g(roi).clone(), 50, 150, false)).count, 0);
  cv::Mat e(g.size(), CV_8UC1);
  osv_u8 a = vt::v8(g), b = vt::v8(e);
  char small[16];
  EXPECT_EQ(osv_canny(&a, &b, 1, 2, 0, small, sizeof small), OSV_ERR_SCRATCH);
}

// Double-precision reference of eqs. 4.8-4.12 as printed: theta from
// eq. 4.11 and the magnitude of eq. 4.12, taking the larger of theta and
// theta + 90 deg (arctan alone may give the minimising direction).
cv::Mat ref_color_gradient(const cv::Mat &rgb) {
  std::vector<cv::Mat> ch(3);
  cv::split(rgb, ch);
  std::vector<cv::Mat> gx(3), gy(3);
  for (int c = 0; c < 3; ++c) {
    cv::Sobel(ch[c], gx[c], CV_64F, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(ch[c], gy[c], CV_64F, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  }
  cv::Mat out(rgb.size(), CV_64FC1);
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      double gxx = 0, gyy = 0, gxy = 0;
      for (int c = 0; c < 3; ++c) {
        double a = gx[c].at<double>(y, x), b = gy[c].at<double>(y, x);
        gxx += a * a; gyy += b * b; gxy += a * b;
      }
      double theta = (gxx == gyy) ? (gxy == 0 ? 0.0 : M_PI / 4) : 0.5 * std::atan(2 * gxy / (gxx - gyy));
      auto F = [&](double t) {
        return 0.5 * ((gxx + gyy) + (gxx - gyy) * std::cos(2 * t) + 2 * gxy * std::sin(2 * t));
      };
      double f = std::max(F(theta), F(theta + M_PI / 2));
      out.at<double>(y, x) = std::sqrt(std::max(0.0, f));
    }
  return out;
}

// Tolerance 1 (after rounding): the inner square root is rounded (error
// <= 1/2 on 2F), the outer one is taken on 16F and rounded, so the result is
// within 1/2 + 1/(8 sqrt(F)) + rounding of the exact magnitude; never more
// than 1 off. Also checks that most pixels are exact.
TEST(VisionGradient, ColorGradientVsDoubleReference) {
  for (const char *name : {"fruits.jpg", "baboon.jpg"}) {
    cv::Mat rgb = vt::load_rgb(name);
    cv::Mat mine(rgb.size(), CV_16UC1);
    osv_u8 s = vt::v8(rgb);
    osv_u16 d = vt::vu16(mine);
    ASSERT_EQ(osv_color_gradient(&s, &d), OSV_OK);
    cv::Mat ref = ref_color_gradient(rgb);
    long long off = 0;
    double worst = 0;
    for (int y = 0; y < rgb.rows; ++y)
      for (int x = 0; x < rgb.cols; ++x) {
        double e = std::fabs(mine.at<ushort>(y, x) - ref.at<double>(y, x));
        worst = std::max(worst, e);
        if (std::lround(ref.at<double>(y, x)) != mine.at<ushort>(y, x)) ++off;
      }
    EXPECT_LE(worst, 1.0) << name;
    EXPECT_LT(off, static_cast<long long>(rgb.total() / 100)) << name;
  }
}

// Integer atan2: within 1 centidegree of the double value (CORDIC residual
// < 3e-5 deg, table rounding 22 * 2^-17 deg, then rounding to 1/100 deg).
TEST(VisionGradient, Atan2WithinOneCentidegree) {
  auto check = [](long long y, long long x) {
    double ref = std::atan2(double(y), double(x)) * 18000.0 / M_PI;
    int32_t got = osv_atan2_cdeg(y, x);
    double d = std::fabs(got - ref);
    d = std::min(d, 36000 - d);  // +-180 deg are the same direction
    ASSERT_LE(d, 1.0) << "atan2(" << y << ", " << x << ") = " << got << " vs " << ref;
    ASSERT_GT(got, -18000);
    ASSERT_LE(got, 18000);
  };
  for (int y = -300; y <= 300; y += 3)
    for (int x = -300; x <= 300; x += 7) check(y, x);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200000; ++i) {
    long long y = (long long)(rng() % (1ull << 45)) - (1ll << 44), x = (long long)(rng() % (1ull << 45)) - (1ll << 44);
    check(y >> (rng() % 40), x >> (rng() % 40));
  }
  EXPECT_EQ(osv_atan2_cdeg(0, 0), 0);
  EXPECT_EQ(osv_atan2_cdeg(0, -5), 18000);
  EXPECT_EQ(osv_atan2_cdeg(5, 0), 9000);
  EXPECT_EQ(osv_atan2_cdeg(-5, 0), -9000);
}

// Orientation of eq. 4.11 at the maximum: within 1 centidegree of
// 1/2 atan2(2 Gxy, Gxx - Gyy) in double (atan2 error <= 0.52, halved, plus
// rounding of the half); 0 where the tensor is isotropic. The magnitude of
// osv_color_gradient_dir equals osv_color_gradient's.
TEST(VisionGradient, ColorGradientOrientation) {
  cv::Mat rgb = vt::load_rgb("fruits.jpg");
  cv::Mat mag(rgb.size(), CV_16UC1), mag2(rgb.size(), CV_16UC1), dir(rgb.size(), CV_16SC1);
  osv_u8 s = vt::v8(rgb);
  osv_u16 m = vt::vu16(mag), m2 = vt::vu16(mag2);
  osv_s16 d = vt::vs16(dir);
  ASSERT_EQ(osv_color_gradient_dir(&s, &m, &d), OSV_OK);
  ASSERT_EQ(osv_color_gradient(&s, &m2), OSV_OK);
  EXPECT_EQ(vt::diff(mag, mag2).count, 0);
  std::vector<cv::Mat> ch(3), gx(3), gy(3);
  cv::split(rgb, ch);
  for (int c = 0; c < 3; ++c) {
    cv::Sobel(ch[c], gx[c], CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
    cv::Sobel(ch[c], gy[c], CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  }
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x) {
      long long gxx = 0, gyy = 0, gxy = 0;
      for (int c = 0; c < 3; ++c) {
        long long a = gx[c].at<short>(y, x), b = gy[c].at<short>(y, x);
        gxx += a * a; gyy += b * b; gxy += a * b;
      }
      int got = dir.at<short>(y, x);
      ASSERT_GT(got, -9000);
      ASSERT_LE(got, 9000);
      if (gxy == 0 && gxx == gyy) {
        ASSERT_EQ(got, 0);
        continue;
      }
      double ref = 0.5 * std::atan2(2.0 * gxy, double(gxx - gyy)) * 18000.0 / M_PI;
      double e = std::fabs(got - ref);
      e = std::min(e, 18000 - e);  // orientations are modulo 180 degrees
      ASSERT_LE(e, 1.0) << x << "," << y;
    }
}

// Grey image as RGB: the colour gradient is sqrt(3) times the grey L2 magnitude.
TEST(VisionGradient, ColorGradientOfGreyIsScaledSobel) {
  cv::Mat g = vt::load_grey("building.jpg"), rgb;
  cv::cvtColor(g, rgb, cv::COLOR_GRAY2RGB);
  cv::Mat mine(g.size(), CV_16UC1), gx, gy;
  osv_u8 s = vt::v8(rgb);
  osv_u16 d = vt::vu16(mine);
  ASSERT_EQ(osv_color_gradient(&s, &d), OSV_OK);
  my_sobel(g, gx, gy);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) {
      double m = std::sqrt(3.0 * (double(gx.at<short>(y, x)) * gx.at<short>(y, x) +
                                  double(gy.at<short>(y, x)) * gy.at<short>(y, x)));
      ASSERT_LE(std::fabs(mine.at<ushort>(y, x) - m), 1.0);
    }
}

}  // namespace
