// Behaviours (thesis Ch. 4): obstacle avoidance, Path Finder, LED energy
// point, docking pattern, boundary vector. Synthetic scenes with known
// answers; the decision rules are pinned at their thresholds.
#include "vision_test_util.hpp"

namespace {

// Ground (200) with a wall (80) above row 40 and a dark obstacle (40) over
// columns [x0, x1) whose lowest row is `bottom`; +-4 noise.
cv::Mat arena(int x0, int x1, int bottom, unsigned seed = 1) {
  cv::Mat g(120, 160, CV_8UC1, cv::Scalar(200));
  g.rowRange(0, 40).setTo(80);
  if (x1 > x0) g(cv::Rect(x0, 30, x1 - x0, bottom - 30 + 1)).setTo(40);
  std::mt19937 rng(seed);
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.cols; ++x) g.at<uchar>(y, x) = uchar(g.at<uchar>(y, x) + int(rng() % 9) - 4);
  return g;
}

struct SegRun {
  osv_avoid_result r;
  std::vector<int16_t> heights;
};

SegRun seg_avoid(const cv::Mat &g, int dilate = 0) {
  SegRun out{};
  cv::Mat labels(g.size(), CV_16UC1), ground(g.size(), CV_8UC1);
  out.heights.resize(g.cols);
  osv_seg_avoid_params p = {20, 30, dilate, {30, 80}};
  vt::Scratch s(osv_seg_avoid_scratch_bytes(g.cols, g.rows));
  osv_u8 a = vt::v8(g), gm = vt::v8(ground);
  osv_u16 l = vt::vu16(labels);
  EXPECT_EQ(osv_seg_avoid(&a, &p, &l, &gm, out.heights.data(), &out.r, s.p(), s.n()), OSV_OK);
  return out;
}

TEST(VisionBehaviour, SegAvoidFreeArenaGoesForward) {
  SegRun s = seg_avoid(arena(0, 0, 0));
  EXPECT_EQ(s.r.move, OSV_MOVE_FORWARD);
  EXPECT_EQ(s.r.centre_free, 80);
  EXPECT_EQ(s.r.band_min_free, 80);
}

// The 30-pixel rule at its threshold: 31 free pixels -> forward, 30 -> turn.
TEST(VisionBehaviour, SegAvoidThirtyPixelRule) {
  SegRun far = seg_avoid(arena(60, 100, 120 - 31 - 1));
  EXPECT_EQ(far.r.band_min_free, 31);
  EXPECT_EQ(far.r.move, OSV_MOVE_FORWARD);
  SegRun near = seg_avoid(arena(60, 100, 120 - 30 - 1));
  EXPECT_EQ(near.r.band_min_free, 30);
  EXPECT_NE(near.r.move, OSV_MOVE_FORWARD);
}

// The 80-pixel band: an obstacle just outside the band does not stop the
// robot; one just inside does, and it turns away from the obstacle's side.
TEST(VisionBehaviour, SegAvoidEightyPixelBandAndTurnDirection) {
  // band = columns [40, 120)
  EXPECT_EQ(seg_avoid(arena(10, 40, 110)).r.move, OSV_MOVE_FORWARD);
  EXPECT_EQ(seg_avoid(arena(120, 150, 110)).r.move, OSV_MOVE_FORWARD);
  SegRun left = seg_avoid(arena(10, 41, 110));
  EXPECT_EQ(left.r.band_min_free, 9);
  EXPECT_EQ(left.r.move, OSV_MOVE_TURN_RIGHT);
  SegRun right = seg_avoid(arena(119, 150, 110));
  EXPECT_EQ(right.r.move, OSV_MOVE_TURN_LEFT);
  EXPECT_LT(right.r.right_free, right.r.left_free);
  // every column's visible ground is known exactly
  for (int x = 0; x < 160; ++x) EXPECT_EQ(left.heights[x], (x >= 10 && x < 41) ? 9 : 80) << x;
}

// Small dark spots on the ground are removed (min segment 30), so they do
// not shorten the visible ground.
TEST(VisionBehaviour, SegAvoidIgnoresSmallSpots) {
  cv::Mat g = arena(0, 0, 0);
  g(cv::Rect(78, 100, 4, 4)).setTo(20);  // 16 px spot right in front
  SegRun s = seg_avoid(g);
  EXPECT_EQ(s.r.centre_free, 80);
  EXPECT_EQ(s.r.move, OSV_MOVE_FORWARD);
}

// Dilation of the ground map (5x5) grows the free ground by 2 rows.
TEST(VisionBehaviour, SegAvoidDilationRefinesGroundMap) {
  SegRun s = seg_avoid(arena(60, 100, 120 - 30 - 1), 5);
  EXPECT_EQ(s.r.band_min_free, 32);
  EXPECT_EQ(s.r.move, OSV_MOVE_FORWARD);
}

TEST(VisionBehaviour, AvoidDecideRule) {
  std::vector<int16_t> h(160, 50);
  osv_avoid_params p = {30, 80};
  osv_avoid_result r;
  ASSERT_EQ(osv_avoid_decide(h.data(), 160, &p, &r), OSV_OK);
  EXPECT_EQ(r.move, OSV_MOVE_FORWARD);
  h[40] = 30;  // first band column
  ASSERT_EQ(osv_avoid_decide(h.data(), 160, &p, &r), OSV_OK);
  EXPECT_EQ(r.move, OSV_MOVE_TURN_RIGHT);
  h[40] = 50;
  h[119] = 30;  // last band column
  ASSERT_EQ(osv_avoid_decide(h.data(), 160, &p, &r), OSV_OK);
  EXPECT_EQ(r.move, OSV_MOVE_TURN_LEFT);
  h[119] = 50;
  h[39] = 0;
  h[120] = 0;  // just outside the band
  ASSERT_EQ(osv_avoid_decide(h.data(), 160, &p, &r), OSV_OK);
  EXPECT_EQ(r.move, OSV_MOVE_FORWARD);
}

// Path Finder on 320x240: only the bottom 80 rows are segmented.
TEST(VisionBehaviour, PathFinderBottomBand) {
  auto run = [](int obstacle_bottom, osv_avoid_result &r, std::vector<int16_t> &h) {
    cv::Mat g(240, 320, CV_8UC1, cv::Scalar(180));
    g.rowRange(0, 100).setTo(60);                                     // far wall, outside the band
    g(cv::Rect(130, 150, 60, obstacle_bottom - 150 + 1)).setTo(30);  // obstacle
    cv::Mat labels(80, 320, CV_16UC1);
    h.assign(320, 0);
    osv_path_finder_params p = {80, 15, {20, 80}};
    vt::Scratch s(osv_path_finder_scratch_bytes(320, 80));
    osv_u8 a = vt::v8(g);
    osv_u16 l = vt::vu16(labels);
    EXPECT_EQ(osv_path_finder(&a, &p, &l, h.data(), &r, s.p(), s.n()), OSV_OK);
  };
  osv_avoid_result r;
  std::vector<int16_t> h;
  run(214, r, h);  // 25 free rows under the obstacle
  EXPECT_EQ(h[160], 25);
  EXPECT_EQ(h[0], 80);  // whole band is ground outside the obstacle
  EXPECT_EQ(r.move, OSV_MOVE_FORWARD);
  run(225, r, h);  // 14 free rows
  EXPECT_EQ(h[160], 14);
  EXPECT_NE(r.move, OSV_MOVE_FORWARD);
}

TEST(VisionBehaviour, FlowAvoidDecide) {
  EXPECT_EQ(osv_flow_avoid_decide(100, 200, 1000), OSV_MOVE_FORWARD);
  EXPECT_EQ(osv_flow_avoid_decide(600, 500, 1000), OSV_MOVE_TURN_RIGHT);  // closer on the left
  EXPECT_EQ(osv_flow_avoid_decide(500, 600, 1000), OSV_MOVE_TURN_LEFT);
  EXPECT_EQ(osv_flow_avoid_decide(500, 500, 1000), OSV_MOVE_FORWARD);  // sum not above threshold
}

// Flow of a real pair feeds the decision end to end: an expanding scene
// (zoom about the centre) gives large flow; the zoom centre shifted left
// makes the right half move more.
TEST(VisionBehaviour, FlowAvoidOnZoomedScene) {
  cv::Mat base;
  cv::resize(vt::load_grey("baboon.jpg"), base, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(base, base, cv::Size(5, 5), 1.5);
  cv::Mat M = cv::getRotationMatrix2D(cv::Point2f(40, 60), 0, 1.03), f1;
  cv::warpAffine(base, f1, M, base.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::Mat u(base.size(), CV_32SC1), v(base.size(), CV_32SC1);
  vt::Scratch s(osv_hs_scratch_bytes(160, 120));
  osv_u8 a = vt::v8(base), b = vt::v8(f1);
  osv_s32 uu = vt::vs32(u), vv = vt::vs32(v);
  osv_hs_params p = {10000, 100, 100};
  ASSERT_EQ(osv_horn_schunck(&a, &b, &p, &uu, &vv, s.p(), s.n()), OSV_OK);
  uint64_t l = 0, r = 0;
  ASSERT_EQ(osv_flow_lr_sums(&uu, &vv, &l, &r), OSV_OK);
  EXPECT_GT(r, l);
  EXPECT_EQ(osv_flow_avoid_decide(l, r, 0), OSV_MOVE_TURN_LEFT);
}

TEST(VisionBehaviour, BoundaryVector) {
  cv::Mat labels(60, 80, CV_16UC1, cv::Scalar(1));
  labels.rowRange(0, 20).setTo(2);
  labels(cv::Rect(0, 20, 10, 25)).setTo(3);  // columns 0..9: ground from row 45
  int16_t d[16];
  int32_t n = 0;
  osv_u16 l = vt::vu16(labels);
  ASSERT_EQ(osv_boundary_vector(&l, 10, d, &n), OSV_OK);
  ASSERT_EQ(n, 8);
  EXPECT_EQ(d[0], 15);
  for (int i = 1; i < 8; ++i) EXPECT_EQ(d[i], 40);
}

// UYVY frame helpers: grey background, regions written per pixel pair.
cv::Mat uyvy_frame(int w, int h) {
  cv::Mat f(h, w, CV_8UC2);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; x += 2) {
      uchar *p = f.ptr(y) + 2 * x;
      p[0] = 128; p[1] = 120; p[2] = 128; p[3] = 120;
    }
  return f;
}
void fill_yuv(cv::Mat &f, cv::Rect r, uchar Y, uchar U, uchar V) {
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      uchar *p = f.ptr(y) + 2 * (x & ~1);
      p[0] = U; p[2] = V; p[1 + 2 * (x & 1)] = Y;
    }
}

TEST(VisionBehaviour, LedEnergyPoint) {
  cv::Mat f = uyvy_frame(320, 240);
  fill_yuv(f, cv::Rect(244, 54, 12, 12), 80, 100, 220);  // red LED, 144 px
  fill_yuv(f, cv::Rect(20, 200, 2, 2), 80, 100, 220);    // 4 px speck
  osv_led_params p = {{0, 255, 0, 199, 191, 255}, 20, 0, 40};
  osv_led_result r;
  vt::Scratch s(osv_led_scratch_bytes(320, 240));
  osv_u8 a = vt::v8(f);
  ASSERT_EQ(osv_find_led(&a, &p, &r, s.p(), s.n()), OSV_OK);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.blob.area, 144u);
  EXPECT_EQ(r.blob.cx_q8, int(249.5 * 256));
  EXPECT_EQ(r.blob.cy_q8, int(59.5 * 256));
  EXPECT_EQ(r.move, OSV_MOVE_TURN_RIGHT);
  p.dilate = 3;
  ASSERT_EQ(osv_find_led(&a, &p, &r, s.p(), s.n()), OSV_OK);
  EXPECT_EQ(r.blob.area, 196u);
  EXPECT_EQ(r.blob.cx_q8, int(249.5 * 256));
  // centred LED: forward; no LED: nothing
  cv::Mat g = uyvy_frame(320, 240);
  fill_yuv(g, cv::Rect(150, 100, 12, 12), 80, 100, 220);
  osv_u8 b = vt::v8(g);
  ASSERT_EQ(osv_find_led(&b, &p, &r, s.p(), s.n()), OSV_OK);
  EXPECT_EQ(r.move, OSV_MOVE_FORWARD);
  cv::Mat e = uyvy_frame(320, 240);
  osv_u8 c = vt::v8(e);
  ASSERT_EQ(osv_find_led(&c, &p, &r, s.p(), s.n()), OSV_OK);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.move, OSV_MOVE_NONE);
}

// ON LED: red ring with a bright white (non-red) centre, as the camera sees
// it (thesis Fig. 4.44); OFF LED: solid red, dark.
void led_on(cv::Mat &f, int cx, int cy) {
  fill_yuv(f, cv::Rect(cx - 6, cy - 6, 12, 12), 90, 100, 230);
  fill_yuv(f, cv::Rect(cx - 2, cy - 2, 4, 4), 250, 128, 128);
}
void led_off(cv::Mat &f, int cx, int cy) { fill_yuv(f, cv::Rect(cx - 6, cy - 6, 12, 12), 90, 100, 230); }

osv_dock_params dock_params() {
  osv_dock_params p;
  p.red = {0, 255, 0, 199, 191, 255};
  p.y_on = 200;
  p.fill_dilate = 5;
  p.grow_dilate = 5;
  p.min_area = 10;
  p.min_tb_dy = 20;
  p.band = 60;
  p.cone_num = 1;
  p.cone_den = 2;
  p.area_ratio = 2;
  p.align_tol = 3;
  return p;
}

osv_dock_result find_dock(const cv::Mat &f) {
  osv_dock_params p = dock_params();
  osv_dock_result r;
  vt::Scratch s(osv_dock_scratch_bytes(f.cols, f.rows));
  osv_u8 a = vt::v8(f);
  EXPECT_EQ(osv_find_dock(&a, &p, &r, s.p(), s.n()), OSV_OK);
  return r;
}

TEST(VisionBehaviour, DockingPatternAligned) {
  cv::Mat f = uyvy_frame(320, 240);
  led_on(f, 160, 60);
  led_on(f, 160, 120);
  led_on(f, 130, 90);
  led_on(f, 190, 90);
  led_off(f, 250, 90);  // OFF LED in the right search cone: must be ignored
  led_off(f, 60, 60);
  osv_dock_result r = find_dock(f);
  ASSERT_EQ(r.state, OSV_DOCK_ALIGNED);
  EXPECT_EQ(r.nblobs, 4);
  EXPECT_EQ(r.top.cx_q8, int(159.5 * 256));
  EXPECT_EQ(r.top.cy_q8, int(59.5 * 256));
  EXPECT_EQ(r.bottom.cy_q8, int(119.5 * 256));
  EXPECT_EQ(r.left.cx_q8, int(129.5 * 256));
  EXPECT_EQ(r.right.cx_q8, int(189.5 * 256));
  EXPECT_EQ(r.tb_dist, 60);
  EXPECT_EQ(r.lr_dist, 60);
  EXPECT_EQ(r.top.area, 64u);  // 4x4 bright centre grown by a 5x5 dilation
}

TEST(VisionBehaviour, DockingPatternApproachSide) {
  cv::Mat f = uyvy_frame(320, 240);
  led_on(f, 160, 60);
  led_on(f, 160, 120);
  led_on(f, 130, 90);
  led_on(f, 190, 100);  // right blob lower: negative angle -> approaching from the left
  osv_dock_result r = find_dock(f);
  EXPECT_EQ(r.state, OSV_DOCK_FROM_LEFT);
  EXPECT_EQ(r.lr_dy, 10 * 256);
  cv::Mat g = uyvy_frame(320, 240);
  led_on(g, 160, 60);
  led_on(g, 160, 120);
  led_on(g, 130, 90);
  led_on(g, 190, 80);
  EXPECT_EQ(find_dock(g).state, OSV_DOCK_FROM_RIGHT);
  // bottom closer than 20 px below the top: no pattern
  cv::Mat h = uyvy_frame(320, 240);
  led_on(h, 160, 80);
  led_on(h, 160, 98);
  led_on(h, 130, 89);
  led_on(h, 190, 89);
  EXPECT_EQ(find_dock(h).state, OSV_DOCK_NOT_FOUND);
  // only OFF LEDs: nothing
  cv::Mat o = uyvy_frame(320, 240);
  led_off(o, 160, 60);
  led_off(o, 160, 120);
  led_off(o, 130, 90);
  led_off(o, 190, 90);
  osv_dock_result ro = find_dock(o);
  EXPECT_EQ(ro.state, OSV_DOCK_NOT_FOUND);
  EXPECT_EQ(ro.nblobs, 0);
}

}  // namespace
