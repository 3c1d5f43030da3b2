// Host twin of firmware/apps/vision_check: prepares the input files and runs
// the same kernel suite (firmware/apps/vision_check/vc_suite.c) on the host
// build of orgsim_vision.
//
//   vision_check_host prepare IMAGE DIR WxH...   write DIR/<input>_WxH.* (see vc_suite.h)
//   vision_check_host run INDIR OUTDIR GROUP[,GROUP...]|all WxH...
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "vc_suite.h"

namespace {

bool parse_size(const char* s, int* w, int* h) {
  return std::sscanf(s, "%dx%d", w, h) == 2 && *w > 0 && *h > 0;
}

std::string name(const std::string& dir, const char* stem, int w, int h, const char* ext) {
  return dir + "/" + stem + "_" + std::to_string(w) + "x" + std::to_string(h) + "." + ext;
}

bool write_file(const std::string& path, const std::string& header, const uint8_t* data, size_t n) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size() &&
            std::fwrite(data, 1, n, f) == n;
  return std::fclose(f) == 0 && ok;
}

// Binary PNM: P5 with `cols` bytes per row, or P6 with 3 * cols.
bool write_pnm(const std::string& path, const cv::Mat& m, bool colour) {
  cv::Mat c = m.isContinuous() ? m : m.clone();
  const int cols = colour ? c.cols : c.cols * c.channels();
  std::string header = std::string(colour ? "P6" : "P5") + "\n" + std::to_string(cols) + " " +
                       std::to_string(c.rows) + "\n255\n";
  return write_file(path, header, c.data, c.total() * c.elemSize());
}

uint8_t clamp8(double v) {
  return static_cast<uint8_t>(std::lround(std::min(255.0, std::max(0.0, v))));
}

// BT.601 studio swing, U/V of each pixel pair averaged (camera-like frames).
cv::Mat rgb_to_uyvy(const cv::Mat& rgb) {
  cv::Mat out(rgb.rows, rgb.cols, CV_8UC2);
  for (int y = 0; y < rgb.rows; ++y) {
    const uint8_t* s = rgb.ptr(y);
    uint8_t* d = out.ptr(y);
    for (int x = 0; x < rgb.cols; x += 2) {
      double Y[2], U = 0, V = 0;
      for (int k = 0; k < 2; ++k) {
        const double r = s[3 * (x + k)] / 255.0, g = s[3 * (x + k) + 1] / 255.0,
                     b = s[3 * (x + k) + 2] / 255.0;
        Y[k] = 16 + 65.481 * r + 128.553 * g + 24.966 * b;
        U += 0.5 * (128 - 37.797 * r - 74.203 * g + 112.0 * b);
        V += 0.5 * (128 + 112.0 * r - 93.786 * g - 18.214 * b);
      }
      d[2 * x + 0] = clamp8(U);
      d[2 * x + 1] = clamp8(Y[0]);
      d[2 * x + 2] = clamp8(V);
      d[2 * x + 3] = clamp8(Y[1]);
    }
  }
  return out;
}

void fill_yuv(cv::Mat& f, int x0, int y0, int w, int h, uint8_t Y, uint8_t U, uint8_t V) {
  for (int y = std::max(0, y0); y < std::min(f.rows, y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(f.cols, x0 + w); ++x) {
      uint8_t* p = f.ptr(y) + 2 * (x & ~1);
      p[0] = U;
      p[2] = V;
      p[1 + 2 * (x & 1)] = Y;
    }
}

// Synthetic camera frame: shaded, noisy background; an OFF LED (solid red)
// as the energy point; an ON-LED docking pattern (red ring, white centre;
// thesis Fig. 4.44) of Top/Bottom/Left/Right; a few red specks.
cv::Mat synthetic_uyvy(int w, int h) {
  cv::Mat f(h, w, CV_8UC2);
  uint32_t seed = 4242;
  auto rnd = [&seed]() {
    seed = seed * 1103515245u + 12345u;
    return (seed >> 16) & 0x7fff;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; x += 2) {
      uint8_t* p = f.ptr(y) + 2 * x;
      p[0] = static_cast<uint8_t>(120 + rnd() % 17);
      p[2] = static_cast<uint8_t>(120 + rnd() % 17);
      for (int k = 0; k < 2; ++k)
        p[1 + 2 * k] = static_cast<uint8_t>(50 + 90 * (x + k) / w + 30 * y / h + rnd() % 16);
    }
  auto sx = [w](int v) { return v * w / 320; };
  auto sy = [h](int v) { return v * h / 240; };
  auto led_on = [&](int cx, int cy) {
    fill_yuv(f, cx - 6, cy - 6, 12, 12, 90, 100, 230);
    fill_yuv(f, cx - 2, cy - 2, 4, 4, 250, 128, 128);
  };
  led_on(sx(160), sy(60));
  led_on(sx(160), sy(120));
  led_on(sx(130), sy(90));
  led_on(sx(190), sy(96));
  fill_yuv(f, sx(262) - 7, sy(180) - 7, 14, 14, 80, 100, 220);  // OFF LED: energy point
  fill_yuv(f, sx(40), sy(200), 2, 2, 80, 100, 220);             // specks
  fill_yuv(f, sx(300), sy(20), 3, 2, 80, 100, 220);
  return f;
}

// Remap table: radial distortion around the centre, a slight shift, so some
// taps fall outside the source (border value).
bool write_remap(const std::string& path, int w, int h, int b) {
  std::vector<uint8_t> out;
  auto put32 = [&out](uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
  };
  const char magic[] = "OSVRMAP1";
  out.insert(out.end(), magic, magic + 8);
  put32(static_cast<uint32_t>(w));
  put32(static_cast<uint32_t>(h));
  put32(static_cast<uint32_t>(b));
  const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0, f = 0.8 * w, one = std::ldexp(1.0, b);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double nx = (x - cx) / f, ny = (y - cy) / f, r2 = nx * nx + ny * ny,
                   s = 1 + 0.3 * r2 - 0.05 * r2 * r2;
      double src[2] = {cx + (x - cx) * s + 0.37, cy + (y - cy) * s - 0.21};
      int16_t ip[2];
      uint8_t fp[2];
      for (int k = 0; k < 2; ++k) {
        double fl = std::floor(src[k]);
        long q = std::lround((src[k] - fl) * one);
        if (q >= static_cast<long>(one)) {
          fl += 1;
          q = 0;
        }
        ip[k] = static_cast<int16_t>(fl);
        fp[k] = static_cast<uint8_t>(q);
      }
      for (int k = 0; k < 2; ++k) {
        out.push_back(static_cast<uint8_t>(ip[k]));
        out.push_back(static_cast<uint8_t>(static_cast<uint16_t>(ip[k]) >> 8));
      }
      out.push_back(fp[0]);
      out.push_back(fp[1]);
    }
  return write_file(path, "", out.data(), out.size());
}

int prepare(const char* image, const std::string& dir, int nsizes, char** sizes) {
  cv::Mat bgr = cv::imread(image, cv::IMREAD_COLOR), grey = cv::imread(image, cv::IMREAD_GRAYSCALE);
  if (bgr.empty() || grey.empty()) {
    std::fprintf(stderr, "vision_check_host: cannot read %s\n", image);
    return 2;
  }
  for (int i = 0; i < nsizes; ++i) {
    int w, h;
    if (!parse_size(sizes[i], &w, &h) || (w & 3)) {
      std::fprintf(stderr, "vision_check_host: bad size %s\n", sizes[i]);
      return 1;
    }
    cv::Mat g, g1, rgb, shifted;
    cv::resize(grey, g, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    cv::resize(bgr, rgb, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    cv::cvtColor(rgb, rgb, cv::COLOR_BGR2RGB);
    // next frame: the scene moved by (0.6, -0.3) pixels at the target size
    cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, 0.6 * grey.cols / w, 0, 1, -0.3 * grey.rows / h);
    cv::warpAffine(grey, shifted, t, grey.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::resize(shifted, g1, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    bool ok = write_pnm(name(dir, "grey", w, h, "pgm"), g, false) &&
              write_pnm(name(dir, "grey1", w, h, "pgm"), g1, false) &&
              write_pnm(name(dir, "rgb", w, h, "ppm"), rgb, true) &&
              write_pnm(name(dir, "uyvy", w, h, "pgm"), rgb_to_uyvy(rgb), false) &&
              write_pnm(name(dir, "synth", w, h, "pgm"), synthetic_uyvy(w, h), false) &&
              write_remap(name(dir, "remap5", w, h, "bin"), w, h, 5) &&
              write_remap(name(dir, "remap8", w, h, "bin"), w, h, 8);
    if (!ok) {
      std::fprintf(stderr, "vision_check_host: cannot write inputs in %s\n", dir.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 5 && std::strcmp(argv[1], "prepare") == 0)
    return prepare(argv[2], argv[3], argc - 4, argv + 4);
  if (argc >= 6 && std::strcmp(argv[1], "run") == 0) {
    for (int i = 5; i < argc; ++i) {
      int w, h;
      if (!parse_size(argv[i], &w, &h)) {
        std::fprintf(stderr, "vision_check_host: bad size %s\n", argv[i]);
        return 1;
      }
      int rc = vc_run(argv[4], argv[2], argv[3], w, h, nullptr, stdout);
      if (rc) return rc;
    }
    return 0;
  }
  std::fprintf(stderr,
               "usage: vision_check_host prepare IMAGE DIR WxH...\n"
               "       vision_check_host run INDIR OUTDIR GROUP[,GROUP...]|all WxH...\n");
  return 1;
}
