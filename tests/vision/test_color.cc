// Pixel formats: UYVY -> RGB/grey, RGB -> grey, downscale by 2.
#include "vision_test_util.hpp"

namespace {

cv::Mat my_uyvy_to_rgb(const cv::Mat &uyvy) {
  cv::Mat rgb(uyvy.rows, uyvy.cols, CV_8UC3);
  osv_u8 s = vt::v8(uyvy), d = vt::v8(rgb);
  EXPECT_EQ(osv_uyvy_to_rgb(&s, &d), OSV_OK);
  return rgb;
}

// Exact BT.601 studio-swing conversion in double, rounded half up, clamped.
cv::Mat ref_uyvy_to_rgb(const cv::Mat &uyvy) {
  cv::Mat rgb(uyvy.rows, uyvy.cols, CV_8UC3);
  for (int y = 0; y < uyvy.rows; ++y) {
    const uchar *s = uyvy.ptr(y);
    uchar *d = rgb.ptr(y);
    for (int x = 0; x < uyvy.cols; ++x) {
      int pair = x & ~1;
      double Y = std::max(0, s[2 * x + 1] - 16), U = s[2 * pair] - 128.0, V = s[2 * pair + 2] - 128.0;
      double c[3] = {1.164383 * Y + 1.596027 * V, 1.164383 * Y - 0.391762 * U - 0.812968 * V,
                     1.164383 * Y + 2.017232 * U};
      for (int k = 0; k < 3; ++k) d[3 * x + k] = static_cast<uchar>(std::min(255.0, std::max(0.0, std::floor(c[k] + 0.5))));
    }
  }
  return rgb;
}

// Tolerance 1 against both. This library uses the BT.601 coefficients to 6
// decimals in Q14 (error <= 2^-15 each, times |Y-16| + |U-128| + |V-128| <=
// 495: <= 0.016 before rounding), so it is within 1 of the exactly rounded
// double reference and off by one on only ~1% of samples. OpenCV uses the
// 3-decimal coefficients (1.164, 1.596, 0.391, 0.813, 2.018); the gap to the
// 6-decimal ones is < 0.5 over the whole range (0.000383 * 239 + 0.00077 *
// 128 for the worst channel), so the two rounded results differ by <= 1
// (on ~10% of samples, mostly from the luma coefficient).
TEST(VisionColor, UyvyToRgbMatchesOpenCVAndReference) {
  std::vector<cv::Mat> frames = {vt::random_u8(48, 64, CV_8UC2, 1), vt::rgb_to_uyvy(vt::load_rgb("fruits.jpg")),
                                 vt::rgb_to_uyvy(vt::load_rgb("baboon.jpg"))};
  for (const cv::Mat &f : frames) {
    cv::Mat mine = my_uyvy_to_rgb(f), cv_rgb;
    cv::cvtColor(f, cv_rgb, cv::COLOR_YUV2RGB_UYVY);
    vt::Diff d = vt::diff(mine, cv_rgb);
    EXPECT_LE(d.max_abs, 1) << f.size();
    vt::Diff r = vt::diff(mine, ref_uyvy_to_rgb(f));
    EXPECT_LE(r.max_abs, 1);
    EXPECT_LT(r.count, static_cast<long long>(f.total() * 3 / 50)) << "more than 2% of samples off by one";
  }
}

// Every (Y, U, V) combination: one 512 x 256 frame per U, rows = V, pixel
// pair p carries Y = p and Y = 255 - p.
TEST(VisionColor, UyvyToRgbExhaustiveAgainstReference) {
  cv::Mat f(256, 512, CV_8UC2);
  for (int u = 0; u < 256; ++u) {
    for (int v = 0; v < 256; ++v) {
      uchar *d = f.ptr(v);
      for (int p = 0; p < 256; ++p) {
        d[4 * p + 0] = static_cast<uchar>(u);
        d[4 * p + 1] = static_cast<uchar>(p);
        d[4 * p + 2] = static_cast<uchar>(v);
        d[4 * p + 3] = static_cast<uchar>(255 - p);
      }
    }
    cv::Mat mine = my_uyvy_to_rgb(f);
    vt::Diff r = vt::diff(mine, ref_uyvy_to_rgb(f));
    ASSERT_LE(r.max_abs, 1) << "u=" << u;
  }
}

TEST(VisionColor, UyvyToRgbOnWindowEqualsCopy) {
  cv::Mat f = vt::random_u8(60, 80, CV_8UC2, 2);
  cv::Rect roi(10, 7, 40, 30);  // x even: pixel pairs stay intact
  cv::Mat win = f(roi), copy = f(roi).clone();
  EXPECT_FALSE(win.isContinuous());
  vt::Diff d = vt::diff(my_uyvy_to_rgb(win), my_uyvy_to_rgb(copy));
  EXPECT_EQ(d.count, 0);
  cv::Mat odd(4, 5, CV_8UC2), out(4, 5, CV_8UC3);
  osv_u8 s = vt::v8(odd), o = vt::v8(out);
  EXPECT_EQ(osv_uyvy_to_rgb(&s, &o), OSV_ERR_ARG);
}

TEST(VisionColor, UyvyToGreyIsExactLuma) {
  cv::Mat f = vt::rgb_to_uyvy(vt::load_rgb("fruits.jpg")), cv_grey;
  cv::Mat mine(f.rows, f.cols, CV_8UC1);
  osv_u8 s = vt::v8(f), d = vt::v8(mine);
  ASSERT_EQ(osv_uyvy_to_grey(&s, &d), OSV_OK);
  cv::cvtColor(f, cv_grey, cv::COLOR_YUV2GRAY_UYVY);
  EXPECT_EQ(vt::diff(mine, cv_grey).count, 0);
}

// RGB -> grey with the thesis weights: exact (tolerance 0) against
// floor((30R + 59G + 11B)/100 + 1/2) for all 2^24 colours; the double
// reference is exact here because the numerator is an integer and k + 1/2 is
// representable.
TEST(VisionColor, RgbToGreyExhaustiveExact) {
  cv::Mat rgb(256, 256, CV_8UC3), mine(256, 256, CV_8UC1);
  for (int b = 0; b < 256; ++b) {
    for (int r = 0; r < 256; ++r)
      for (int g = 0; g < 256; ++g) {
        uchar *p = rgb.ptr(r) + 3 * g;
        p[0] = static_cast<uchar>(r); p[1] = static_cast<uchar>(g); p[2] = static_cast<uchar>(b);
      }
    osv_u8 s = vt::v8(rgb), d = vt::v8(mine);
    ASSERT_EQ(osv_rgb_to_grey(&s, &d), OSV_OK);
    for (int r = 0; r < 256; ++r)
      for (int g = 0; g < 256; ++g) {
        int ref = static_cast<int>(std::floor((30.0 * r + 59.0 * g + 11.0 * b) / 100.0 + 0.5));
        ASSERT_EQ(mine.at<uchar>(r, g), ref) << r << "," << g << "," << b;
      }
  }
}

// Against OpenCV's RGB2GRAY (weights 0.299/0.587/0.114, not the thesis'):
// the weight difference 0.001R - 0.003G + 0.004B lies in [-0.77, 1.28], so
// after both roundings the results differ by at most 2.
TEST(VisionColor, RgbToGreyCloseToOpenCV) {
  cv::Mat rgb = vt::load_rgb("fruits.jpg"), cv_grey, mine(rgb.rows, rgb.cols, CV_8UC1);
  osv_u8 s = vt::v8(rgb), d = vt::v8(mine);
  ASSERT_EQ(osv_rgb_to_grey(&s, &d), OSV_OK);
  cv::cvtColor(rgb, cv_grey, cv::COLOR_RGB2GRAY);
  EXPECT_LE(vt::diff(mine, cv_grey).max_abs, 2);
}

// Downscale by 2: exact against cv::resize(INTER_AREA), which for a factor of
// exactly 2 is the rounded 2x2 mean.
TEST(VisionColor, Downscale2MatchesResizeArea) {
  for (const char *name : {"fruits.jpg", "baboon.jpg"}) {
    cv::Mat rgb = vt::load_rgb(name), grey;
    rgb = rgb(cv::Rect(0, 0, rgb.cols & ~1, rgb.rows & ~1));
    cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
    cv::Mat cvg, cvc, g2(grey.rows / 2, grey.cols / 2, CV_8UC1), c2(rgb.rows / 2, rgb.cols / 2, CV_8UC3);
    cv::resize(grey, cvg, g2.size(), 0, 0, cv::INTER_AREA);
    cv::resize(rgb, cvc, c2.size(), 0, 0, cv::INTER_AREA);
    osv_u8 sg = vt::v8(grey), dg = vt::v8(g2), sc = vt::v8(rgb), dc = vt::v8(c2);
    ASSERT_EQ(osv_downscale2_grey(&sg, &dg), OSV_OK);
    ASSERT_EQ(osv_downscale2_rgb(&sc, &dc), OSV_OK);
    EXPECT_EQ(vt::diff(g2, cvg).count, 0) << name;
    EXPECT_EQ(vt::diff(c2, cvc).count, 0) << name;
  }
}

TEST(VisionColor, Downscale2OddSizeDropsLastRowAndColumn) {
  cv::Mat g = vt::random_u8(9, 7, CV_8UC1, 3), out(4, 3, CV_8UC1);
  osv_u8 s = vt::v8(g), d = vt::v8(out);
  ASSERT_EQ(osv_downscale2_grey(&s, &d), OSV_OK);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 3; ++x) {
      int sum = g.at<uchar>(2 * y, 2 * x) + g.at<uchar>(2 * y, 2 * x + 1) + g.at<uchar>(2 * y + 1, 2 * x) +
                g.at<uchar>(2 * y + 1, 2 * x + 1);
      EXPECT_EQ(out.at<uchar>(y, x), static_cast<int>(std::floor(sum / 4.0 + 0.5)));
    }
}

// UYVY downscale: exact against the formula, and its luma is exactly the
// grey downscale of the luma.
TEST(VisionColor, Downscale2UyvyExact) {
  cv::Mat f = vt::rgb_to_uyvy(vt::load_rgb("fruits.jpg"));
  cv::Mat half(f.rows / 2, f.cols / 2, CV_8UC2);
  osv_u8 s = vt::v8(f), d = vt::v8(half);
  ASSERT_EQ(osv_downscale2_uyvy(&s, &d), OSV_OK);
  auto r4 = [](int a, int b, int c, int e) { return int(std::floor((a + b + c + e) / 4.0 + 0.5)); };
  for (int y = 0; y < half.rows; ++y)
    for (int x = 0; x < half.cols; ++x) {
      const uchar *p = f.ptr(2 * y), *q = f.ptr(2 * y + 1);
      int X = 2 * x;  // first input pixel of the 2x2 block
      int yv = r4(p[2 * X + 1], p[2 * X + 3], q[2 * X + 1], q[2 * X + 3]);
      ASSERT_EQ(half.ptr(y)[2 * x + 1], yv);
      int P = 2 * (x & ~1);  // first input pixel of the 4x2 chroma block
      int c = (x & 1) ? 2 : 0;  // U for even output pixels, V for odd
      int cv_ = r4(p[2 * P + c], p[2 * P + 4 + c], q[2 * P + c], q[2 * P + 4 + c]);
      ASSERT_EQ(half.ptr(y)[2 * x], cv_) << x << "," << y;
    }
  cv::Mat g(f.rows, f.cols, CV_8UC1), g2(f.rows / 2, f.cols / 2, CV_8UC1), gh(f.rows / 2, f.cols / 2, CV_8UC1);
  osv_u8 gv = vt::v8(g), g2v = vt::v8(g2), ghv = vt::v8(gh);
  ASSERT_EQ(osv_uyvy_to_grey(&s, &gv), OSV_OK);
  ASSERT_EQ(osv_downscale2_grey(&gv, &g2v), OSV_OK);
  ASSERT_EQ(osv_uyvy_to_grey(&d, &ghv), OSV_OK);
  EXPECT_EQ(vt::diff(g2, gh).count, 0);
  cv::Mat bad(4, 6, CV_8UC2), bo(2, 3, CV_8UC2);
  osv_u8 bs = vt::v8(bad), bd = vt::v8(bo);
  EXPECT_EQ(osv_downscale2_uyvy(&bs, &bd), OSV_ERR_ARG);
}

}  // namespace
