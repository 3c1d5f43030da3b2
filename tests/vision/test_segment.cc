// Segmentation: erosion/dilation, labelling + blob statistics, colour blob
// masks, region growing, small-segment removal.
#include <deque>
#include <map>

#include "vision_test_util.hpp"

namespace {

cv::Mat morph(const cv::Mat &g, int kw, int kh, bool dilate) {
  cv::Mat out(g.size(), CV_8UC1);
  vt::Scratch s(osv_morph_scratch_bytes(g.cols, g.rows));
  osv_u8 a = vt::v8(g), b = vt::v8(out);
  EXPECT_EQ(dilate ? osv_dilate(&a, &b, kw, kh, s.p(), s.n()) : osv_erode(&a, &b, kw, kh, s.p(), s.n()), OSV_OK);
  return out;
}

// Exact: min/max over the same rectangle, window clipped at the border
// (OpenCV's default border value for erode/dilate is neutral).
TEST(VisionSegment, ErodeDilateExactVsOpenCV) {
  cv::Mat bin;
  cv::threshold(vt::load_grey("smarties.png"), bin, 128, 255, cv::THRESH_BINARY);
  std::vector<cv::Mat> inputs = {vt::load_grey("fruits.jpg"), bin, vt::random_u8(23, 31, CV_8UC1, 4)};
  const int ks[][2] = {{1, 1}, {2, 2}, {3, 3}, {5, 5}, {7, 7}, {3, 5}, {6, 1}, {40, 40}};
  for (const cv::Mat &g : inputs)
    for (auto &k : ks) {
      cv::Mat el = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k[0], k[1])), ce, cd;
      cv::erode(g, ce, el);
      cv::dilate(g, cd, el);
      EXPECT_EQ(vt::diff(morph(g, k[0], k[1], false), ce).count, 0) << k[0] << "x" << k[1];
      EXPECT_EQ(vt::diff(morph(g, k[0], k[1], true), cd).count, 0) << k[0] << "x" << k[1];
    }
}

TEST(VisionSegment, MorphologyInPlaceAndOnWindow) {
  cv::Mat g = vt::load_grey("fruits.jpg");
  cv::Rect roi(50, 60, 100, 90);
  cv::Mat ref = morph(g(roi).clone(), 5, 5, true);
  cv::Mat w = g.clone();
  cv::Mat win = w(roi);
  vt::Scratch s(osv_morph_scratch_bytes(roi.width, roi.height));
  osv_u8 a = vt::v8(win);
  ASSERT_EQ(osv_dilate(&a, &a, 5, 5, s.p(), s.n()), OSV_OK);  // in place
  EXPECT_EQ(vt::diff(win, ref).count, 0);
  // outside the window untouched
  cv::Mat outside = w.clone();
  g(roi).copyTo(outside(roi));
  EXPECT_EQ(vt::diff(outside, g).count, 0);
}

struct Labelled {
  cv::Mat labels;
  std::vector<osv_blob> blobs;
  int n = 0;
};

Labelled my_label(const cv::Mat &mask, int conn) {
  Labelled r;
  r.labels.create(mask.size(), CV_16UC1);
  r.blobs.resize(mask.total() / 2 + 3);
  vt::Scratch s(osv_label_scratch_bytes(mask.cols, mask.rows));
  osv_u8 m = vt::v8(mask);
  osv_u16 l = vt::vu16(r.labels);
  int32_t n = 0;
  EXPECT_EQ(osv_label(&m, &l, conn, r.blobs.data(), int32_t(r.blobs.size()), &n, s.p(), s.n()), OSV_OK);
  r.n = n;
  return r;
}

// Exact against connectedComponentsWithStats up to the numbering of the
// components: the label images must be related by a bijection, and area and
// bounding box must be identical. Centroid: the exact coordinate sums
// reproduce OpenCV's double centroid to 1e-9, and the Q8 centroid is the
// sum rounded to 1/256 (|error| <= 1/512 + 1e-9).
void check_labels(const cv::Mat &mask, int conn) {
  Labelled mine = my_label(mask, conn);
  cv::Mat lab, stats, cent;
  int n = cv::connectedComponentsWithStats(mask, lab, stats, cent, conn, CV_32S);
  ASSERT_EQ(mine.n, n - 1) << "component count";
  std::vector<int> to_cv(mine.n + 1, -1), to_me(n, -1);
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      int a = mine.labels.at<ushort>(y, x), b = lab.at<int>(y, x);
      if (to_cv[a] == -1) to_cv[a] = b;
      if (to_me[b] == -1) to_me[b] = a;
      ASSERT_EQ(to_cv[a], b) << "not a bijection at " << x << "," << y;
      ASSERT_EQ(to_me[b], a) << "not a bijection at " << x << "," << y;
    }
  for (int a = 1; a <= mine.n; ++a) {
    int b = to_cv[a];
    const osv_blob &bl = mine.blobs[a];
    ASSERT_EQ(int(bl.area), stats.at<int>(b, cv::CC_STAT_AREA));
    ASSERT_EQ(bl.x0, stats.at<int>(b, cv::CC_STAT_LEFT));
    ASSERT_EQ(bl.y0, stats.at<int>(b, cv::CC_STAT_TOP));
    ASSERT_EQ(bl.x1 - bl.x0 + 1, stats.at<int>(b, cv::CC_STAT_WIDTH));
    ASSERT_EQ(bl.y1 - bl.y0 + 1, stats.at<int>(b, cv::CC_STAT_HEIGHT));
    ASSERT_NEAR(double(bl.sum_x) / bl.area, cent.at<double>(b, 0), 1e-9);
    ASSERT_NEAR(double(bl.sum_y) / bl.area, cent.at<double>(b, 1), 1e-9);
    ASSERT_NEAR(bl.cx_q8 / 256.0, cent.at<double>(b, 0), 1.0 / 512 + 1e-9);
    ASSERT_NEAR(bl.cy_q8 / 256.0, cent.at<double>(b, 1), 1.0 / 512 + 1e-9);
  }
  // our numbering: raster order of each component's first pixel
  int next = 1;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      int a = mine.labels.at<ushort>(y, x);
      if (a >= next) { ASSERT_EQ(a, next); ++next; }
    }
}

TEST(VisionSegment, LabellingExactVsOpenCV) {
  cv::Mat smarties, fruits, noise;
  cv::threshold(vt::load_grey("smarties.png"), smarties, 100, 255, cv::THRESH_BINARY_INV);
  cv::threshold(vt::load_grey("fruits.jpg"), fruits, 140, 255, cv::THRESH_BINARY);
  cv::threshold(vt::random_u8(120, 160, CV_8UC1, 5), noise, 127, 255, cv::THRESH_BINARY);
  for (const cv::Mat *m : {&smarties, &fruits, &noise}) {
    check_labels(*m, 8);
    check_labels(*m, 4);
  }
}

TEST(VisionSegment, LabellingKnownScene) {
  cv::Mat m = cv::Mat::zeros(60, 80, CV_8UC1);
  cv::rectangle(m, cv::Rect(5, 5, 10, 4), 255, cv::FILLED);   // 40 px
  cv::rectangle(m, cv::Rect(30, 20, 7, 7), 255, cv::FILLED);  // 49 px
  m.at<uchar>(50, 70) = 255;
  m.at<uchar>(51, 71) = 255;  // diagonal pair: one blob in 8-conn, two in 4-conn
  Labelled a = my_label(m, 8), b = my_label(m, 4);
  ASSERT_EQ(a.n, 3);
  ASSERT_EQ(b.n, 4);
  EXPECT_EQ(a.blobs[1].area, 40u);
  EXPECT_EQ(a.blobs[1].cx_q8, int(9.5 * 256));
  EXPECT_EQ(a.blobs[1].cy_q8, int(6.5 * 256));
  EXPECT_EQ(a.blobs[2].area, 49u);
  EXPECT_EQ(a.blobs[2].cx_q8, 33 * 256);
  EXPECT_EQ(a.blobs[3].x0, 70);
  EXPECT_EQ(a.blobs[3].y1, 51);
  // capacity overflow reported
  cv::Mat lab(m.size(), CV_16UC1);
  osv_blob few[2];
  vt::Scratch s(osv_label_scratch_bytes(m.cols, m.rows));
  osv_u8 mv = vt::v8(m);
  osv_u16 lv = vt::vu16(lab);
  int32_t n;
  EXPECT_EQ(osv_label(&mv, &lv, 8, few, 2, &n, s.p(), s.n()), OSV_ERR_OVERFLOW);
}

// Colour blob mask: exact against cv::inRange on YUV with every pixel given
// its pair's U and V.
TEST(VisionSegment, BlobMaskExactVsInRange) {
  cv::Mat uyvy = vt::rgb_to_uyvy(vt::load_rgb("fruits.jpg"));
  cv::Mat yuv(uyvy.rows, uyvy.cols, CV_8UC3);
  for (int y = 0; y < uyvy.rows; ++y)
    for (int x = 0; x < uyvy.cols; ++x) {
      const uchar *s = uyvy.ptr(y) + 4 * (x / 2);
      yuv.at<cv::Vec3b>(y, x) = cv::Vec3b(s[1 + 2 * (x & 1)], s[0], s[2]);
    }
  const osv_yuv_range ranges[] = {{0, 255, 0, 199, 191, 255},  // thesis red: V > 190, U < 200
                                  {60, 200, 90, 140, 150, 255},
                                  {0, 255, 0, 255, 0, 255},
                                  {200, 100, 0, 255, 0, 255}};  // empty
  for (const osv_yuv_range &r : ranges) {
    cv::Mat mine(uyvy.rows, uyvy.cols, CV_8UC1), ref;
    osv_u8 s = vt::v8(uyvy), d = vt::v8(mine);
    ASSERT_EQ(osv_blob_mask_uyvy(&s, &r, &d), OSV_OK);
    cv::inRange(yuv, cv::Scalar(r.y_min, r.u_min, r.v_min), cv::Scalar(r.y_max, r.u_max, r.v_max), ref);
    EXPECT_EQ(vt::diff(mine, ref).count, 0);
  }
}

// Plain reference for region growing with the same visiting order, the
// criterion evaluated in double precision as |v - mean| <= thr.
struct RefRegions {
  cv::Mat labels;  // CV_32S
  std::vector<double> area, mean[3];
};
RefRegions ref_region_grow(const cv::Mat &img, int thr) {
  const int ch = img.channels();
  RefRegions r;
  r.labels = cv::Mat::zeros(img.size(), CV_32SC1);
  r.area.push_back(0);
  for (auto &m : r.mean) m.push_back(0);
  const int dx[8] = {-1, 0, 1, -1, 1, -1, 0, 1}, dy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
  int n = 0;
  for (int sy = 0; sy < img.rows; ++sy)
    for (int sx = 0; sx < img.cols; ++sx) {
      if (r.labels.at<int>(sy, sx)) continue;
      ++n;
      double sum[3] = {0, 0, 0}, cnt = 1;
      for (int c = 0; c < ch; ++c) sum[c] = img.ptr(sy)[sx * ch + c];
      r.labels.at<int>(sy, sx) = n;
      std::deque<cv::Point> q{cv::Point(sx, sy)};
      while (!q.empty()) {
        cv::Point p = q.front();
        q.pop_front();
        for (int k = 0; k < 8; ++k) {
          int x = p.x + dx[k], y = p.y + dy[k];
          if (x < 0 || y < 0 || x >= img.cols || y >= img.rows || r.labels.at<int>(y, x)) continue;
          bool ok = true;
          for (int c = 0; c < ch; ++c) ok = ok && std::fabs(img.ptr(y)[x * ch + c] - sum[c] / cnt) <= thr;
          if (!ok) continue;
          for (int c = 0; c < ch; ++c) sum[c] += img.ptr(y)[x * ch + c];
          cnt += 1;
          r.labels.at<int>(y, x) = n;
          q.push_back(cv::Point(x, y));
        }
      }
      r.area.push_back(cnt);
      for (int c = 0; c < 3; ++c) r.mean[c].push_back(c < ch ? sum[c] / cnt : 0);
    }
  return r;
}

struct MyRegions {
  cv::Mat labels;
  std::vector<osv_region> reg;
  int n = 0;
};
MyRegions my_region_grow(const cv::Mat &img, int thr) {
  MyRegions r;
  r.labels.create(img.size(), CV_16UC1);
  r.reg.resize(img.total() + 1);
  vt::Scratch s(osv_region_grow_scratch_bytes(img.cols, img.rows));
  osv_u8 a = vt::v8(img);
  osv_u16 l = vt::vu16(r.labels);
  int32_t n = 0;
  int rc = img.channels() == 1
               ? osv_region_grow_grey(&a, &l, thr, r.reg.data(), int32_t(r.reg.size()), &n, s.p(), s.n())
               : osv_region_grow_rgb(&a, &l, thr, r.reg.data(), int32_t(r.reg.size()), &n, s.p(), s.n());
  EXPECT_EQ(rc, OSV_OK);
  r.n = n;
  return r;
}

// Exact: |v*n - S| <= thr*n is the same decision as |v - S/n| <= thr.
TEST(VisionSegment, RegionGrowingExactVsReference) {
  cv::Mat grey = vt::load_grey("fruits.jpg"), rgb = vt::load_rgb("fruits.jpg"), g2, c2;
  cv::resize(grey, g2, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  cv::resize(rgb, c2, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  for (const cv::Mat *img : {&g2, &c2}) {
    for (int thr : {0, 8, 20, 60}) {
      MyRegions mine = my_region_grow(*img, thr);
      RefRegions ref = ref_region_grow(*img, thr);
      ASSERT_EQ(mine.n + 1, int(ref.area.size())) << "thr " << thr;
      cv::Mat l32;
      mine.labels.convertTo(l32, CV_32S);
      EXPECT_EQ(vt::diff(l32, ref.labels).count, 0) << "thr " << thr;
      for (int l = 1; l <= mine.n; ++l) {
        ASSERT_EQ(double(mine.reg[l].area), ref.area[l]);
        for (int c = 0; c < img->channels(); ++c)
          ASSERT_NEAR(double(mine.reg[l].sum[c]) / mine.reg[l].area, ref.mean[c][l], 1e-9);
      }
    }
  }
}

// Known answer: four flat quadrants (grey 40, 90, 140, 190) with noise of
// +-5: threshold 20 recovers exactly the four quadrants.
TEST(VisionSegment, RegionGrowingKnownScene) {
  cv::Mat g(40, 60, CV_8UC1);
  std::mt19937 rng(11);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x)
      g.at<uchar>(y, x) = uchar(40 + 50 * ((y >= 20) * 2 + (x >= 30)) + int(rng() % 11) - 5);
  MyRegions r = my_region_grow(g, 20);
  ASSERT_EQ(r.n, 4);
  EXPECT_EQ(r.labels.at<ushort>(0, 0), 1);
  EXPECT_EQ(r.labels.at<ushort>(0, 59), 2);
  EXPECT_EQ(r.labels.at<ushort>(39, 0), 3);
  EXPECT_EQ(r.labels.at<ushort>(39, 59), 4);
  for (int l = 1; l <= 4; ++l) EXPECT_EQ(r.reg[l].area, 600u);
  // colour: same layout in the red channel only
  cv::Mat rgb(g.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat ch[] = {g, cv::Mat(g.size(), CV_8UC1, cv::Scalar(100)), cv::Mat(g.size(), CV_8UC1, cv::Scalar(7))};
  cv::merge(ch, 3, rgb);
  MyRegions c = my_region_grow(rgb, 20);
  EXPECT_EQ(c.n, 4);
}

// Small-segment removal on a scene with known answer: ground with dark
// spots, an obstacle and a spot inside the obstacle.
TEST(VisionSegment, MergeSmallKnownScene) {
  cv::Mat g(50, 70, CV_8UC1, cv::Scalar(200));
  cv::rectangle(g, cv::Rect(10, 5, 25, 20), 60, cv::FILLED);  // obstacle, 500 px
  cv::rectangle(g, cv::Rect(20, 10, 3, 3), 250, cv::FILLED);  // 9 px spot inside the obstacle
  cv::rectangle(g, cv::Rect(50, 40, 4, 2), 20, cv::FILLED);   // 8 px dark spot on the ground
  g.at<uchar>(45, 5) = 120;                                   // 1 px
  MyRegions r = my_region_grow(g, 10);
  ASSERT_EQ(r.n, 5);
  vt::Scratch s(osv_regions_merge_small_scratch_bytes(r.n));
  osv_u16 l = vt::vu16(r.labels);
  int32_t n2 = 0;
  ASSERT_EQ(osv_regions_merge_small(&l, r.reg.data(), r.n, 10, &n2, s.p(), s.n()), OSV_OK);
  ASSERT_EQ(n2, 2);
  EXPECT_EQ(r.reg[1].area, uint32_t(70 * 50 - 500));
  EXPECT_EQ(r.reg[2].area, 500u);
  // ground: 2991 px of 200 plus the merged 8 px spot (20) and 1 px (120);
  // obstacle: 491 px of 60 plus the merged 9 px spot (250)
  EXPECT_EQ(r.reg[1].sum[0], uint32_t(200 * 2991 + 20 * 8 + 120));
  EXPECT_EQ(r.reg[2].sum[0], uint32_t(60 * 491 + 250 * 9));
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) {
      bool obstacle = x >= 10 && x < 35 && y >= 5 && y < 25;
      ASSERT_EQ(r.labels.at<ushort>(y, x), obstacle ? 2 : 1) << x << "," << y;
    }
}

// Against a plain reference of the documented rule on a real frame.
TEST(VisionSegment, MergeSmallVsReference) {
  cv::Mat g;
  cv::resize(vt::load_grey("fruits.jpg"), g, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  MyRegions r = my_region_grow(g, 12);
  cv::Mat before = r.labels.clone();
  std::vector<osv_region> reg0(r.reg.begin(), r.reg.begin() + r.n + 1);
  const uint32_t min_area = 30;
  // reference: target of a small region = target of the label above (left on
  // row 0) its first pixel; then renumber survivors in order.
  std::vector<int> nbr(r.n + 1, 0), target(r.n + 1, 0), seen(r.n + 1, 0);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) {
      int l = before.at<ushort>(y, x);
      if (seen[l]) continue;
      seen[l] = 1;
      nbr[l] = y > 0 ? before.at<ushort>(y - 1, x) : (x > 0 ? before.at<ushort>(y, x - 1) : 0);
    }
  for (int l = 1; l <= r.n; ++l) target[l] = (reg0[l].area >= min_area || nbr[l] == 0) ? l : target[nbr[l]];
  std::map<int, int> renum;
  for (int l = 1; l <= r.n; ++l)
    if (target[l] == l) renum[l] = int(renum.size()) + 1;
  vt::Scratch s(osv_regions_merge_small_scratch_bytes(r.n));
  osv_u16 lv = vt::vu16(r.labels);
  int32_t n2 = 0;
  ASSERT_EQ(osv_regions_merge_small(&lv, r.reg.data(), r.n, min_area, &n2, s.p(), s.n()), OSV_OK);
  ASSERT_EQ(n2, int(renum.size()));
  std::vector<uint32_t> area(n2 + 1, 0);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) {
      int want = renum[target[before.at<ushort>(y, x)]];
      ASSERT_EQ(r.labels.at<ushort>(y, x), want);
      area[want]++;
    }
  for (int l = 1; l <= n2; ++l) ASSERT_EQ(r.reg[l].area, area[l]);
  EXPECT_LT(n2, r.n);
}

}  // namespace
