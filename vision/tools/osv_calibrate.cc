// osv-calibrate: calibrate a camera from chessboard images with OpenCV and
// write the integer undistortion table used by osv_remap_grey/rgb.
//
//   osv-calibrate [--board 9x6] [--square 1.0] [--size WxH] [--frac-bits 5]
//                 [--alpha A] -o table.bin image...
//
// --size rescales the intrinsics to another frame size (e.g. the robot's
// 320x240 stream calibrated from full-size images); --alpha is passed to
// getOptimalNewCameraMatrix (default: keep the calibrated camera matrix).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "remap_table.hpp"

static void usage() {
  std::fprintf(stderr,
               "usage: osv-calibrate [--board CxR] [--square S] [--size WxH] [--frac-bits B] [--alpha A] "
               "-o out.bin image...\n");
  std::exit(2);
}

int main(int argc, char **argv) {
  cv::Size board(9, 6), out_size(0, 0);
  double square = 1.0, alpha = -1.0;
  int frac_bits = 5;
  std::string out;
  std::vector<std::string> images;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage();
      return argv[++i];
    };
    if (a == "--board") {
      if (std::sscanf(next().c_str(), "%dx%d", &board.width, &board.height) != 2) usage();
    } else if (a == "--square") {
      square = std::atof(next().c_str());
    } else if (a == "--size") {
      if (std::sscanf(next().c_str(), "%dx%d", &out_size.width, &out_size.height) != 2) usage();
    } else if (a == "--frac-bits") {
      frac_bits = std::atoi(next().c_str());
    } else if (a == "--alpha") {
      alpha = std::atof(next().c_str());
    } else if (a == "-o") {
      out = next();
    } else if (!a.empty() && a[0] == '-') {
      usage();
    } else {
      images.push_back(a);
    }
  }
  if (out.empty() || images.empty() || frac_bits < 0 || frac_bits > 8) usage();

  std::vector<std::vector<cv::Point2f>> img_pts;
  std::vector<std::vector<cv::Point3f>> obj_pts;
  std::vector<cv::Point3f> grid;
  for (int r = 0; r < board.height; ++r)
    for (int c = 0; c < board.width; ++c) grid.emplace_back(float(c * square), float(r * square), 0.f);
  cv::Size img_size;
  for (const std::string &path : images) {
    cv::Mat g = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (g.empty()) {
      std::fprintf(stderr, "osv-calibrate: cannot read %s\n", path.c_str());
      return 1;
    }
    if (img_size.area() == 0) img_size = g.size();
    if (g.size() != img_size) {
      std::fprintf(stderr, "osv-calibrate: %s has a different size, skipped\n", path.c_str());
      continue;
    }
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(g, board, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      std::fprintf(stderr, "osv-calibrate: no %dx%d board in %s, skipped\n", board.width, board.height,
                   path.c_str());
      continue;
    }
    cv::cornerSubPix(g, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
    img_pts.push_back(corners);
    obj_pts.push_back(grid);
  }
  if (img_pts.size() < 3) {
    std::fprintf(stderr, "osv-calibrate: only %zu usable views\n", img_pts.size());
    return 1;
  }
  cv::Mat K, dist;
  std::vector<cv::Mat> rv, tv;
  double rms = cv::calibrateCamera(obj_pts, img_pts, img_size, K, dist, rv, tv);
  if (out_size.area() == 0) out_size = img_size;
  cv::Mat Ks = K.clone();
  Ks.row(0) *= double(out_size.width) / img_size.width;
  Ks.row(1) *= double(out_size.height) / img_size.height;
  cv::Mat Knew = alpha >= 0 ? cv::getOptimalNewCameraMatrix(Ks, dist, out_size, alpha, out_size) : Ks;
  cv::Mat mx, my;
  cv::initUndistortRectifyMap(Ks, dist, cv::Mat(), Knew, out_size, CV_32FC1, mx, my);
  std::vector<osv_remap_entry> m = osv_host::quantise_maps(mx, my, frac_bits);
  if (!osv_host::write_file(out, osv_host::serialise(out_size.width, out_size.height, frac_bits, m))) {
    std::fprintf(stderr, "osv-calibrate: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("views %zu  rms %.4f px  image %dx%d  table %dx%d (frac bits %d)\n", img_pts.size(), rms,
              img_size.width, img_size.height, out_size.width, out_size.height, frac_bits);
  std::printf("K  fx %.3f fy %.3f cx %.3f cy %.3f\n", K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2),
              K.at<double>(1, 2));
  std::printf("dist");
  for (int i = 0; i < dist.cols * dist.rows; ++i) std::printf(" %.6f", dist.at<double>(i));
  std::printf("\n");
  return 0;
}
