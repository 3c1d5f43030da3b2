// Harris corners and feature centroids.
#include "vision_test_util.hpp"

namespace {

cv::Mat my_harris(const cv::Mat &g, int block, int k_q16, int shift) {
  cv::Mat r(g.size(), CV_32SC1);
  vt::Scratch s(osv_harris_scratch_bytes(g.cols, g.rows));
  osv_u8 a = vt::v8(g);
  osv_s32 b = vt::vs32(r);
  EXPECT_EQ(osv_harris_response(&a, &b, block, k_q16, shift, s.p(), s.n()), OSV_OK);
  return r;
}

// Plain integer reference of the documented formula (no sliding sums).
long long ref_harris_at(const cv::Mat &g, int x, int y, int block, int k_q16) {
  long long a = 0, b = 0, c = 0;
  int r = block / 2;
  for (int j = y - r; j <= y + r; ++j)
    for (int i = x - r; i <= x + r; ++i) {
      auto p = [&](int yy, int xx) { return int(g.at<uchar>(yy, xx)); };
      int ix = (p(j - 1, i + 1) - p(j - 1, i - 1)) + 2 * (p(j, i + 1) - p(j, i - 1)) + (p(j + 1, i + 1) - p(j + 1, i - 1));
      int iy = (p(j + 1, i - 1) - p(j - 1, i - 1)) + 2 * (p(j + 1, i) - p(j - 1, i)) + (p(j + 1, i + 1) - p(j - 1, i + 1));
      a += (long long)ix * ix; c += (long long)iy * iy; b += (long long)ix * iy;
    }
  __int128 tr = a + c;
  return (long long)((__int128)a * c - (__int128)b * b - ((tr * tr * k_q16) >> 16));
}

// Exact against the integer reference (interior), zero in the margin.
TEST(VisionFeatures, HarrisResponseExactVsIntegerReference) {
  cv::Mat g = vt::load_grey("building.jpg");
  cv::Mat small = g(cv::Rect(100, 80, 90, 70)).clone();
  for (int block : {3, 5}) {
    const int shift = 20;
    cv::Mat r = my_harris(small, block, 2621, shift);
    int m = block / 2 + 1;
    for (int y = 0; y < small.rows; ++y)
      for (int x = 0; x < small.cols; ++x) {
        bool inner = x >= m && y >= m && x < small.cols - m && y < small.rows - m;
        long long want = inner ? (ref_harris_at(small, x, y, block, 2621) >> shift) : 0;
        want = std::min<long long>(INT32_MAX, std::max<long long>(INT32_MIN, want));
        ASSERT_EQ(r.at<int>(y, x), want) << x << "," << y << " block " << block;
      }
  }
}

// Extreme case for the 64-bit arithmetic: black/white checkerboard,
// largest block, k = 1.
TEST(VisionFeatures, HarrisResponseNoOverflowAtExtremes) {
  cv::Mat g(40, 40, CV_8UC1);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) g.at<uchar>(y, x) = ((x / 2 + y / 2) & 1) ? 255 : 0;
  for (int k : {2621, 65536}) {
    cv::Mat r = my_harris(g, 15, k, 24);
    for (int y = 8; y < 32; ++y)
      for (int x = 8; x < 32; ++x) {
        long long want = ref_harris_at(g, x, y, 15, k) >> 24;
        want = std::min<long long>(INT32_MAX, std::max<long long>(INT32_MIN, want));
        ASSERT_EQ(r.at<int>(y, x), want) << x << "," << y << " k " << k;
      }
  }
}

// Against cv::cornerHarris (float). OpenCV scales the gradients by
// 1/(4 * 255 * block), so R_cv = R_int / (4*255*block)^4 up to float
// rounding. k is given to OpenCV as exactly our Q16 value (2621/65536; the
// Q16 rounding of 0.04 itself changes the k term by 1.7e-4 relative). With
// the same k, the difference is float rounding in OpenCV (eps 6e-8 on box
// sums and on A*C - B^2 - k(A+C)^2, whose terms exceed |R| where edges make
// R cancel): observed <= 3e-7 of the largest |R|; tolerance 4e-6 of it,
// on interior pixels (outside the border margin, where the border rules
// differ). Our response is taken with shift 16 (R >> 16 cannot saturate);
// the truncation adds < 2^16 integer units, negligible at this scale.
TEST(VisionFeatures, HarrisResponseVsOpenCV) {
  for (const char *name : {"building.jpg", "left01.jpg"}) {
    cv::Mat g = vt::load_grey(name);
    for (int block : {3, 5}) {
      cv::Mat cvr;
      cv::cornerHarris(g, cvr, block, 3, 2621.0 / 65536.0);
      double s4 = std::pow(1.0 / (4.0 * 255.0 * block), 4);
      cv::Mat r16 = my_harris(g, block, 2621, 16);
      double mx = 0;
      int m = block / 2 + 1;
      cv::Rect inner(m, m, g.cols - 2 * m, g.rows - 2 * m);
      cv::minMaxLoc(cv::abs(cvr(inner)), nullptr, &mx);
      ASSERT_GT(mx, 0);
      double worst = 0;
      for (int y = inner.y; y < inner.y + inner.height; ++y)
        for (int x = inner.x; x < inner.x + inner.width; ++x) {
          double mine = double(r16.at<int>(y, x)) * 65536.0 * s4;
          worst = std::max(worst, std::fabs(mine - cvr.at<float>(y, x)));
        }
      EXPECT_LE(worst, 4e-6 * mx) << name << " block " << block;
    }
  }
}

// Known answer: two filled rectangles; the 8 strongest corners are the 8
// rectangle corners (within 1 px: the response peak of an ideal corner
// sits on the pixel just inside or outside the corner).
TEST(VisionFeatures, HarrisCornersKnownScene) {
  cv::Mat g(120, 160, CV_8UC1, cv::Scalar(30));
  cv::rectangle(g, cv::Rect(20, 30, 40, 30), 220, cv::FILLED);
  cv::rectangle(g, cv::Rect(90, 50, 50, 45), 160, cv::FILLED);
  cv::GaussianBlur(g, g, cv::Size(3, 3), 0.8);
  cv::Mat r = my_harris(g, 3, 2621, 16);
  std::vector<osv_corner> c(8);
  int32_t n = 0;
  osv_s32 rv = vt::vs32(r);
  ASSERT_EQ(osv_harris_corners(&rv, 0, c.data(), 8, &n), OSV_OK);
  ASSERT_EQ(n, 8);
  std::vector<cv::Point> truth = {{20, 30}, {59, 30}, {20, 59}, {59, 59}, {90, 50}, {139, 50}, {90, 94}, {139, 94}};
  for (const cv::Point &t : truth) {
    bool hit = false;
    for (int i = 0; i < n; ++i) hit = hit || (std::abs(c[i].x - t.x) <= 1 && std::abs(c[i].y - t.y) <= 1);
    EXPECT_TRUE(hit) << "no corner near " << t;
  }
  for (int i = 1; i < n; ++i) EXPECT_GE(c[i - 1].response, c[i].response);
}

// Non-maximum suppression and top-N against a plain reference on the
// OpenCV-independent integer response of a real image.
TEST(VisionFeatures, HarrisCornersVsReference) {
  cv::Mat g = vt::load_grey("left01.jpg");
  cv::Mat r = my_harris(g, 3, 2621, 16);
  const int thr = 1000, N = 50;
  std::vector<osv_corner> ref;
  for (int y = 0; y < r.rows; ++y)
    for (int x = 0; x < r.cols; ++x) {
      int v = r.at<int>(y, x);
      if (v <= thr) continue;
      bool ok = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int xx = x + dx, yy = y + dy;
          if ((!dx && !dy) || xx < 0 || yy < 0 || xx >= r.cols || yy >= r.rows) continue;
          bool before = dy < 0 || (dy == 0 && dx < 0);
          int o = r.at<int>(yy, xx);
          if (before ? !(v > o) : !(v >= o)) ok = false;
        }
      if (ok) ref.push_back({x, y, v});
    }
  std::stable_sort(ref.begin(), ref.end(), [](const osv_corner &a, const osv_corner &b) { return a.response > b.response; });
  ASSERT_GE(ref.size(), size_t(N));
  std::vector<osv_corner> mine(N);
  int32_t n = 0;
  osv_s32 rv = vt::vs32(r);
  ASSERT_EQ(osv_harris_corners(&rv, thr, mine.data(), N, &n), OSV_OK);
  ASSERT_EQ(n, N);
  for (int i = 0; i < N; ++i) {
    EXPECT_EQ(mine[i].x, ref[i].x) << i;
    EXPECT_EQ(mine[i].y, ref[i].y) << i;
    EXPECT_EQ(mine[i].response, ref[i].response) << i;
  }
}

// Centroids per region (thesis 6.2.2: left / middle / right of the bottom).
TEST(VisionFeatures, FeatureCentroidsVsReference) {
  std::vector<osv_corner> c = {{10, 100, 5}, {20, 110, 5}, {150, 150, 5}, {300, 200, 5}, {310, 210, 5}, {5, 5, 5}};
  osv_rect rects[3] = {{0, 80, 107, 160}, {107, 80, 106, 160}, {213, 80, 107, 160}};
  osv_centroid out[3];
  ASSERT_EQ(osv_feature_centroids(c.data(), int32_t(c.size()), rects, 3, out), OSV_OK);
  EXPECT_EQ(out[0].count, 2);
  EXPECT_EQ(out[0].cx_q8, 15 * 256);
  EXPECT_EQ(out[0].cy_q8, 105 * 256);
  EXPECT_EQ(out[1].count, 1);
  EXPECT_EQ(out[1].cx_q8, 150 * 256);
  EXPECT_EQ(out[2].count, 2);
  EXPECT_EQ(out[2].cy_q8, 205 * 256);
  // Harris corners of a real frame: compare with a double-precision mean.
  cv::Mat g = vt::load_grey("left02.jpg");
  cv::Mat r = my_harris(g, 3, 2621, 16);
  std::vector<osv_corner> corners(200);
  int32_t n = 0;
  osv_s32 rv = vt::vs32(r);
  ASSERT_EQ(osv_harris_corners(&rv, 100, corners.data(), 200, &n), OSV_OK);
  osv_rect bottom[3] = {{0, 240, 213, 240}, {213, 240, 214, 240}, {427, 240, 213, 240}};
  ASSERT_EQ(osv_feature_centroids(corners.data(), n, bottom, 3, out), OSV_OK);
  for (int k = 0; k < 3; ++k) {
    double sx = 0, sy = 0;
    int cnt = 0;
    for (int i = 0; i < n; ++i)
      if (corners[i].x >= bottom[k].x && corners[i].x < bottom[k].x + bottom[k].w && corners[i].y >= bottom[k].y &&
          corners[i].y < bottom[k].y + bottom[k].h) {
        sx += corners[i].x; sy += corners[i].y; ++cnt;
      }
    ASSERT_EQ(out[k].count, cnt);
    if (cnt) {
      EXPECT_NEAR(out[k].cx_q8 / 256.0, sx / cnt, 1.0 / 512 + 1e-9);
      EXPECT_NEAR(out[k].cy_q8 / 256.0, sy / cnt, 1.0 / 512 + 1e-9);
    }
  }
}

}  // namespace
