// The OpenCV side of the camera frame sources (opencv_backend.h): built
// into liborgsim_camera_opencv.so, loaded on demand by frame_source.cc.
#include "camera/opencv_backend.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace orgsim::models {

namespace {

bool to_image(const cv::Mat& bgr, uint64_t id, Image& out) {
  if (bgr.empty()) return false;
  cv::Mat rgb;
  if (bgr.channels() == 1) {
    cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB);
  } else if (bgr.channels() == 4) {
    cv::cvtColor(bgr, rgb, cv::COLOR_BGRA2RGB);
  } else {
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  }
  if (rgb.depth() != CV_8U) rgb.convertTo(rgb, CV_8U);
  out.width = uint32_t(rgb.cols);
  out.height = uint32_t(rgb.rows);
  out.rgb.resize(size_t(rgb.cols) * rgb.rows * 3);
  for (int y = 0; y < rgb.rows; ++y) {
    std::copy_n(rgb.ptr<uint8_t>(y), size_t(rgb.cols) * 3,
                out.rgb.data() + size_t(y) * rgb.cols * 3);
  }
  out.id = id;
  return true;
}

std::string lower_extension(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

bool is_video(const std::string& path) {
  static const char* const kVideo[] = {"avi", "mp4", "mkv", "mov", "webm", "mpg", "mpeg", "m4v"};
  const std::string e = lower_extension(path);
  return std::any_of(std::begin(kVideo), std::end(kVideo), [&](const char* v) { return e == v; });
}

// Still images, frame n showing file n modulo their number. The decoded
// picture of the current file is kept; files are decoded when shown.
class ImageListSource : public FrameSource {
 public:
  explicit ImageListSource(std::vector<std::string> files) : files_(std::move(files)) {
    for (const std::string& f : files_) {
      if (!std::filesystem::is_regular_file(f)) {
        throw std::runtime_error("camera source: no such file " + f);
      }
      if (!cv::haveImageReader(f)) {
        throw std::runtime_error("camera source: not an image OpenCV reads: " + f);
      }
    }
    // Decode the first now: a corrupt file fails before the simulation.
    cv::Mat m = cv::imread(files_[0], cv::IMREAD_COLOR);
    if (m.empty() || !to_image(m, 0, current_)) {
      throw std::runtime_error("camera source: cannot decode image " + files_[0]);
    }
    current_index_ = 0;
  }

  bool next_frame(uint64_t index, const sc_core::sc_time&, Image& out) override {
    const size_t k = size_t(index % files_.size());
    if (k != current_index_) {
      cv::Mat m = cv::imread(files_[k], cv::IMREAD_COLOR);
      if (!to_image(m, k, current_)) return false;
      current_index_ = k;
    }
    out = current_;
    return true;
  }
  std::string describe() const override {
    return files_.size() == 1 ? files_[0]
                              : std::to_string(files_.size()) + " images from " + files_[0];
  }

 private:
  std::vector<std::string> files_;
  Image current_;
  size_t current_index_ = ~size_t(0);
};

// A video file: frame n is video frame n; at its end the video restarts.
class VideoSource : public FrameSource {
 public:
  explicit VideoSource(std::string path) : path_(std::move(path)) {
    if (!std::filesystem::is_regular_file(path_)) {
      throw std::runtime_error("camera source: no such file " + path_);
    }
    if (!open() || !read_next())
      throw std::runtime_error("camera source: cannot read video " + path_);
  }

  bool next_frame(uint64_t index, const sc_core::sc_time&, Image& out) override {
    if (frames_ != 0) index %= frames_;
    if (index < position_) {
      if (!open()) return false;
    }
    while (position_ <= index) {
      if (!read_next()) {
        // The end: now the length is known; continue from the start.
        frames_ = position_;
        if (frames_ == 0 || !open()) return false;
        index %= frames_;
      }
    }
    out = current_;
    out.id = index;
    return true;
  }
  std::string describe() const override { return path_; }

 private:
  bool open() {
    capture_.release();
    position_ = 0;
    return capture_.open(path_);
  }
  // Reads the frame at position_ and advances.
  bool read_next() {
    cv::Mat m;
    if (!capture_.read(m) || !to_image(m, position_, current_)) return false;
    ++position_;
    return true;
  }
  std::string path_;
  cv::VideoCapture capture_;
  Image current_;
  uint64_t position_ = 0;  // frames read since open
  uint64_t frames_ = 0;    // the length once known
};

std::vector<std::string> expand_glob(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> files;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0) {
    for (size_t k = 0; k < g.gl_pathc; ++k) files.emplace_back(g.gl_pathv[k]);
  }
  globfree(&g);
  std::sort(files.begin(), files.end());
  return files;
}

std::unique_ptr<FrameSource> open_source(const std::string& spec) {
  if (spec.empty()) throw std::runtime_error("camera source: empty file name");
  if (spec.find_first_of("*?[") != std::string::npos) {
    std::vector<std::string> files = expand_glob(spec);
    if (files.empty()) throw std::runtime_error("camera source: no file matches " + spec);
    if (files.size() == 1 && is_video(files[0])) return std::make_unique<VideoSource>(files[0]);
    return std::make_unique<ImageListSource>(std::move(files));
  }
  if (spec.find(',') != std::string::npos) {
    std::vector<std::string> files;
    size_t from = 0;
    while (from <= spec.size()) {
      const size_t comma = std::min(spec.find(',', from), spec.size());
      if (comma > from) files.push_back(spec.substr(from, comma - from));
      from = comma + 1;
    }
    if (files.empty()) throw std::runtime_error("camera source: no file in " + spec);
    return std::make_unique<ImageListSource>(std::move(files));
  }
  if (is_video(spec)) return std::make_unique<VideoSource>(spec);
  return std::make_unique<ImageListSource>(std::vector<std::string>{spec});
}

// Area interpolation (box averaging when shrinking, as a sensor's binning).
Image scale(const Image& src, uint32_t width, uint32_t height) {
  Image out;
  out.width = width;
  out.height = height;
  out.id = src.id;
  out.rgb.assign(size_t(width) * height * 3, 0);
  if (src.width == 0 || src.height == 0 || width == 0 || height == 0) return out;
  const cv::Mat in(int(src.height), int(src.width), CV_8UC3, const_cast<uint8_t*>(src.rgb.data()));
  cv::Mat dst(int(height), int(width), CV_8UC3, out.rgb.data());
  cv::resize(in, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const CameraBackend* orgsim_camera_backend() {
  static const CameraBackend backend{open_source, scale};
  return &backend;
}

}  // namespace orgsim::models
