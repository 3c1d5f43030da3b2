// Horn-Schunck optical flow in scaled integers.
#include "vision_test_util.hpp"

namespace {

struct Flow {
  cv::Mat u, v;  // CV_32S, scaled
};

Flow my_hs(const cv::Mat &f0, const cv::Mat &f1, int scale, int alpha2, int iters) {
  Flow r{cv::Mat(f0.size(), CV_32SC1), cv::Mat(f0.size(), CV_32SC1)};
  vt::Scratch s(osv_hs_scratch_bytes(f0.cols, f0.rows));
  osv_u8 a = vt::v8(f0), b = vt::v8(f1);
  osv_s32 u = vt::vs32(r.u), v = vt::vs32(r.v);
  osv_hs_params p = {scale, alpha2, iters};
  EXPECT_EQ(osv_horn_schunck(&a, &b, &p, &u, &v, s.p(), s.n()), OSV_OK);
  return r;
}

// Double-precision Horn-Schunck with the same derivative estimates (eqs.
// 4.18-4.20, clamped at the last row/column), the same 1/6-1/12 average with
// replicate border, Jacobi updates from zero.
void ref_hs(const cv::Mat &f0, const cv::Mat &f1, double alpha2, int iters, cv::Mat &u, cv::Mat &v) {
  int w = f0.cols, h = f0.rows;
  cv::Mat ex(h, w, CV_64F), ey(h, w, CV_64F), et(h, w, CV_64F);
  auto E = [&](const cv::Mat &f, int y, int x) { return double(f.at<uchar>(std::min(y, h - 1), std::min(x, w - 1))); };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      ex.at<double>(y, x) = 0.25 * (E(f0, y, x + 1) - E(f0, y, x) + E(f0, y + 1, x + 1) - E(f0, y + 1, x) +
                                    E(f1, y, x + 1) - E(f1, y, x) + E(f1, y + 1, x + 1) - E(f1, y + 1, x));
      ey.at<double>(y, x) = 0.25 * (E(f0, y + 1, x) - E(f0, y, x) + E(f0, y + 1, x + 1) - E(f0, y, x + 1) +
                                    E(f1, y + 1, x) - E(f1, y, x) + E(f1, y + 1, x + 1) - E(f1, y, x + 1));
      et.at<double>(y, x) = 0.25 * (E(f1, y, x) - E(f0, y, x) + E(f1, y, x + 1) - E(f0, y, x + 1) +
                                    E(f1, y + 1, x) - E(f0, y + 1, x) + E(f1, y + 1, x + 1) - E(f0, y + 1, x + 1));
    }
  u = cv::Mat::zeros(h, w, CV_64F);
  v = cv::Mat::zeros(h, w, CV_64F);
  cv::Mat un(h, w, CV_64F), vn(h, w, CV_64F);
  auto avg = [&](const cv::Mat &p, int y, int x) {
    auto P = [&](int yy, int xx) { return p.at<double>(std::clamp(yy, 0, h - 1), std::clamp(xx, 0, w - 1)); };
    return (P(y - 1, x) + P(y + 1, x) + P(y, x - 1) + P(y, x + 1)) / 6.0 +
           (P(y - 1, x - 1) + P(y - 1, x + 1) + P(y + 1, x - 1) + P(y + 1, x + 1)) / 12.0;
  };
  for (int it = 0; it < iters; ++it) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double ub = avg(u, y, x), vb = avg(v, y, x);
        double gx = ex.at<double>(y, x), gy = ey.at<double>(y, x), gt = et.at<double>(y, x);
        double t = (gx * ub + gy * vb + gt) / (alpha2 + gx * gx + gy * gy);
        un.at<double>(y, x) = ub - gx * t;
        vn.at<double>(y, x) = vb - gy * t;
      }
    std::swap(u, un);
    std::swap(v, vn);
  }
}

cv::Mat small(const char *name) {
  cv::Mat g = vt::load_grey(name), s;
  cv::resize(g, s, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
  return s;
}

// Tolerance N * 1.5 / scale pixels after N iterations. Each iteration adds
// at most 1/2 (rounded average) + 1/2 (rounded update) + |t| * 2^-25 (Q24
// factor; |t| < 2^22 here, so < 1/8) scaled units per component, and the
// Jacobi step does not amplify earlier errors: the average is a convex
// combination and the update multiplies the error by I - g g^T/(a^2+|g|^2),
// whose norm is <= 1.
TEST(VisionFlow, HornSchunckVsDoubleReference) {
  const struct { const char *a, *b; } pairs[] = {{"basketball1.png", "basketball2.png"},
                                                 {"rubberwhale1.png", "rubberwhale2.png"}};
  for (auto &pr : pairs) {
    cv::Mat f0 = small(pr.a), f1 = small(pr.b);
    for (int scale : {10000, 1000}) {
      for (int iters : {1, 20, 100}) {
        const int alpha2 = 100;
        Flow mine = my_hs(f0, f1, scale, alpha2, iters);
        cv::Mat ru, rv;
        ref_hs(f0, f1, alpha2, iters, ru, rv);
        double worst = 0, peak = 0;
        for (int y = 0; y < f0.rows; ++y)
          for (int x = 0; x < f0.cols; ++x) {
            worst = std::max(worst, std::fabs(mine.u.at<int>(y, x) / double(scale) - ru.at<double>(y, x)));
            worst = std::max(worst, std::fabs(mine.v.at<int>(y, x) / double(scale) - rv.at<double>(y, x)));
            peak = std::max(peak, std::hypot(ru.at<double>(y, x), rv.at<double>(y, x)));
          }
        EXPECT_LE(worst, iters * 1.5 / scale) << pr.a << " scale " << scale << " iters " << iters;
        EXPECT_GT(peak, 0.05) << "flow field is not trivially zero";
      }
    }
  }
}

// Known answer: a smooth pattern translated by (0.5, -0.25) px. At
// convergence (1000 iterations) the interior mean flow must be within 10 %
// of the true displacement per component. This tolerance is the model's bias,
// not arithmetic error (the test above pins that): linearised brightness
// constancy with first-difference derivatives averaged over the 2x2x2 cube
// underestimates sub-pixel motion by a few per cent (observed ~3 % here,
// ~10 % after only 200 iterations).
TEST(VisionFlow, HornSchunckKnownTranslation) {
  const double sx = 0.5, sy = -0.25;
  cv::Mat f0(120, 160, CV_8UC1), f1(120, 160, CV_8UC1);
  auto I = [](double x, double y) { return 128 + 60 * std::sin(x / 9.0) * std::cos(y / 11.0) + 30 * std::sin((x + y) / 17.0); };
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      f0.at<uchar>(y, x) = uchar(std::lround(I(x, y)));
      f1.at<uchar>(y, x) = uchar(std::lround(I(x - sx, y - sy)));
    }
  Flow f = my_hs(f0, f1, 10000, 100, 1000);
  double mu = 0, mv = 0;
  int n = 0;
  for (int y = 20; y < 100; ++y)
    for (int x = 20; x < 140; ++x) {
      mu += f.u.at<int>(y, x) / 10000.0;
      mv += f.v.at<int>(y, x) / 10000.0;
      ++n;
    }
  EXPECT_NEAR(mu / n, sx, 0.1 * std::fabs(sx));
  EXPECT_NEAR(mv / n, sy, 0.1 * std::fabs(sy));
}

// Left/right sums: exact against round(hypot) summed in double.
TEST(VisionFlow, LeftRightSumsExact) {
  Flow f = my_hs(small("basketball1.png"), small("basketball2.png"), 10000, 100, 30);
  uint64_t l = 0, r = 0;
  osv_s32 u = vt::vs32(f.u), v = vt::vs32(f.v);
  ASSERT_EQ(osv_flow_lr_sums(&u, &v, &l, &r), OSV_OK);
  double rl = 0, rr = 0;
  for (int y = 0; y < f.u.rows; ++y)
    for (int x = 0; x < f.u.cols; ++x) {
      double m = std::floor(std::hypot(double(f.u.at<int>(y, x)), double(f.v.at<int>(y, x))) + 0.5);
      (x < f.u.cols / 2 ? rl : rr) += m;
    }
  EXPECT_EQ(double(l), rl);
  EXPECT_EQ(double(r), rr);
  EXPECT_GT(l + r, 0u);
}

TEST(VisionFlow, RejectsBadParameters) {
  cv::Mat f0(8, 8, CV_8UC1, cv::Scalar(0)), f1 = f0.clone();
  cv::Mat u(8, 8, CV_32SC1), v(8, 8, CV_32SC1);
  vt::Scratch s(osv_hs_scratch_bytes(8, 8));
  osv_u8 a = vt::v8(f0), b = vt::v8(f1);
  osv_s32 uu = vt::vs32(u), vv = vt::vs32(v);
  osv_hs_params p = {10000, 0, 10};
  EXPECT_EQ(osv_horn_schunck(&a, &b, &p, &uu, &vv, s.p(), s.n()), OSV_ERR_ARG);
  p.alpha2 = 1;
  EXPECT_EQ(osv_horn_schunck(&a, &b, &p, &uu, &vv, s.p(), 8), OSV_ERR_SCRATCH);
}

}  // namespace
