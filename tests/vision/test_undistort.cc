// Undistortion through the integer remap table; the table written by the
// osv-calibrate tool from the opencv-doc chessboards.
#include <fstream>
#include <iterator>

#include <opencv2/calib3d.hpp>

#include "remap_table.hpp"
#include "vision_test_util.hpp"

namespace {

// A distorting map for a w x h frame: pinhole + radial/tangential
// distortion (OpenCV model), partly reaching outside the source.
void distortion_maps(int w, int h, cv::Mat &mx, cv::Mat &my) {
  cv::Mat K = (cv::Mat_<double>(3, 3) << 0.9 * w, 0, w / 2.0 + 3.3, 0, 0.9 * w, h / 2.0 - 2.1, 0, 0, 1);
  cv::Mat d = (cv::Mat_<double>(1, 5) << -0.31, 0.12, 0.001, -0.0007, 0.0);
  cv::Mat Knew = K.clone();
  Knew.at<double>(0, 0) *= 0.8;  // zoom out so that the corners read outside the source
  Knew.at<double>(1, 1) *= 0.8;
  cv::initUndistortRectifyMap(K, d, cv::Mat(), Knew, cv::Size(w, h), CV_32FC1, mx, my);
}

struct Table {
  std::vector<osv_remap_entry> e;
  osv_remap_table t;
};
Table make_table(const cv::Mat &mx, const cv::Mat &my, int bits) {
  Table tb;
  tb.e = osv_host::quantise_maps(mx, my, bits);
  tb.t = {mx.cols, mx.rows, bits, tb.e.data()};
  return tb;
}

cv::Mat my_remap(const cv::Mat &src, const osv_remap_table &t, uchar border) {
  cv::Mat dst(t.height, t.width, src.type());
  osv_u8 s = vt::v8(src), d = vt::v8(dst);
  int rc = src.channels() == 1 ? osv_remap_grey(&s, &d, &t, border) : osv_remap_rgb(&s, &d, &t, border);
  EXPECT_EQ(rc, OSV_OK);
  return dst;
}

// Exact against cv::remap's fixed-point bilinear path fed the very same
// quantised coordinates (CV_16SC2 integer part + CV_16UC1 table index with
// 5 fractional bits). For 1/32 fractions OpenCV's Q15 weights are exact
// (32x ours) and it rounds the same way, so every pixel must agree,
// including partly-outside taps with a constant border.
TEST(VisionUndistort, RemapExactVsOpenCVFixedPoint) {
  cv::Mat rgb = vt::load_rgb("fruits.jpg");
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::Mat mx, my;
  distortion_maps(grey.cols, grey.rows, mx, my);
  Table tb = make_table(mx, my, 5);
  cv::Mat m1(mx.size(), CV_16SC2), m2(mx.size(), CV_16UC1);
  for (int y = 0; y < mx.rows; ++y)
    for (int x = 0; x < mx.cols; ++x) {
      const osv_remap_entry &e = tb.e[size_t(y) * mx.cols + x];
      m1.at<cv::Vec2s>(y, x) = cv::Vec2s(e.x, e.y);
      m2.at<ushort>(y, x) = ushort(e.fy * 32 + e.fx);
    }
  for (const cv::Mat *src : {&grey, &rgb}) {
    for (uchar border : {uchar(0), uchar(77)}) {
      cv::Mat ref;
      cv::remap(*src, ref, m1, m2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(border));
      cv::Mat mine = my_remap(*src, tb.t, border);
      EXPECT_EQ(vt::diff(mine, ref).count, 0) << "channels " << src->channels() << " border " << int(border);
    }
  }
}

// Exact against a double-precision bilinear interpolation at the quantised
// coordinates for 8 fractional bits (weights are multiples of 2^-16, so the
// double sums are exact and both round half up).
TEST(VisionUndistort, RemapExactVsDoubleBilinear) {
  cv::Mat grey = vt::load_grey("baboon.jpg");
  cv::Mat mx, my;
  distortion_maps(grey.cols, grey.rows, mx, my);
  Table tb = make_table(mx, my, 8);
  cv::Mat mine = my_remap(grey, tb.t, 0);
  auto P = [&](int x, int y) { return (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows) ? 0.0 : double(grey.at<uchar>(y, x)); };
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) {
      const osv_remap_entry &e = tb.e[size_t(y) * grey.cols + x];
      double a = e.fx / 256.0, b = e.fy / 256.0;
      double v = (1 - a) * (1 - b) * P(e.x, e.y) + a * (1 - b) * P(e.x + 1, e.y) + (1 - a) * b * P(e.x, e.y + 1) +
                 a * b * P(e.x + 1, e.y + 1);
      ASSERT_EQ(mine.at<uchar>(y, x), int(std::floor(v + 0.5))) << x << "," << y;
    }
}

TEST(VisionUndistort, ParseRejectsBadBlobs) {
  cv::Mat mx(2, 2, CV_32FC1, cv::Scalar(0.5f)), my = mx.clone();
  std::vector<uint8_t> b = osv_host::serialise(2, 2, 5, osv_host::quantise_maps(mx, my, 5));
  osv_remap_table t;
  ASSERT_EQ(osv_remap_table_parse(b.data(), b.size(), &t), OSV_OK);
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.map[3].fx, 16);
  EXPECT_EQ(osv_remap_table_parse(b.data(), b.size() - 1, &t), OSV_ERR_SIZE);
  b[0] = 'X';
  EXPECT_EQ(osv_remap_table_parse(b.data(), b.size(), &t), OSV_ERR_ARG);
}

// RMS distance of the detected chessboard corners from the best straight
// line through each board row and column (a pinhole image of a plane keeps
// lines straight; lens distortion bends them).
double straightness(const std::vector<cv::Point2f> &c, cv::Size board) {
  double ss = 0;
  int n = 0;
  auto fit = [&](const std::vector<cv::Point2f> &pts) {
    cv::Vec4f l;
    cv::fitLine(pts, l, cv::DIST_L2, 0, 1e-6, 1e-6);
    for (const cv::Point2f &p : pts) {
      double d = (p.x - l[2]) * l[1] - (p.y - l[3]) * l[0];
      ss += d * d;
      ++n;
    }
  };
  for (int r = 0; r < board.height; ++r)
    fit(std::vector<cv::Point2f>(c.begin() + r * board.width, c.begin() + (r + 1) * board.width));
  for (int col = 0; col < board.width; ++col) {
    std::vector<cv::Point2f> pts;
    for (int r = 0; r < board.height; ++r) pts.push_back(c[r * board.width + col]);
    fit(pts);
  }
  return std::sqrt(ss / n);
}

// The table written by osv-calibrate (CTest fixture vision_osv_calibrate):
// undistorting the calibration views straightens the board lines. Known
// answer: the residual drops below 0.25 px and below half the original.
TEST(VisionUndistort, CalibratedTableStraightensChessboards) {
  std::ifstream f(ORGSIM_VISION_TABLE, std::ios::binary);
  // A missing table means the calibration failed (or its fixture did not run):
  // a failure, not a skip.
  ASSERT_TRUE(f) << "no table at " << ORGSIM_VISION_TABLE
                 << " (run the vision_osv_calibrate test first)";
  std::vector<uint8_t> blob((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<uint16_t> aligned((blob.size() + 1) / 2);
  std::memcpy(aligned.data(), blob.data(), blob.size());
  osv_remap_table t;
  ASSERT_EQ(osv_remap_table_parse(aligned.data(), blob.size(), &t), OSV_OK);
  ASSERT_EQ(t.width, 640);
  ASSERT_EQ(t.height, 480);
  const cv::Size board(9, 6);
  int checked = 0;
  for (const char *name : {"left01.jpg", "left03.jpg", "left12.jpg", "left14.jpg"}) {
    cv::Mat g = vt::load_grey(name);
    cv::Mat u = my_remap(g, t, 0);
    std::vector<cv::Point2f> c0, c1;
    bool ok0 = cv::findChessboardCorners(g, board, c0), ok1 = cv::findChessboardCorners(u, board, c1);
    ASSERT_TRUE(ok0 && ok1) << name;
    auto crit = cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01);
    cv::cornerSubPix(g, c0, cv::Size(11, 11), cv::Size(-1, -1), crit);
    cv::cornerSubPix(u, c1, cv::Size(11, 11), cv::Size(-1, -1), crit);
    double s0 = straightness(c0, board), s1 = straightness(c1, board);
    EXPECT_LT(s1, 0.25) << name << " before " << s0;
    EXPECT_LT(s1, 0.5 * s0) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

}  // namespace
