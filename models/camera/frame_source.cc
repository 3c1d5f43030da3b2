// Frame sources without OpenCV in this library: the work is in the camera
// backend (opencv_backend.h), a shared library loaded the first time it is
// needed, so that programs whose camera never shows a picture do not load
// OpenCV at start-up.
#include "orgsim/models/camera/frame_source.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "camera/opencv_backend.h"

namespace orgsim::models {

namespace {

// The opencv-doc package's sample data (Debian/Ubuntu path).
constexpr const char* kOpencvSamples = "/usr/share/doc/opencv-doc/examples/data/";

// The backend library: $ORGSIM_CAMERA_BACKEND if set, else where the build
// put it (ORGSIM_CAMERA_BACKEND_PATH, set by models/CMakeLists.txt).
const CameraBackend* load_backend() {
  const char* env = std::getenv("ORGSIM_CAMERA_BACKEND");
  const std::string path = env && *env ? env : ORGSIM_CAMERA_BACKEND_PATH;
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    throw std::runtime_error(std::string("camera: cannot load the OpenCV backend: ") + dlerror());
  }
  auto entry = reinterpret_cast<const CameraBackend* (*)()>(dlsym(lib, kCameraBackendSymbol));
  if (!entry) {
    throw std::runtime_error("camera: " + path + " has no " + kCameraBackendSymbol);
  }
  return entry();
}

class OpenedWhenNeeded : public FrameSource {
 public:
  OpenedWhenNeeded(std::string spec, std::function<void(const std::string&)> on_error)
      : spec_(std::move(spec)), on_error_(std::move(on_error)) {}

  bool next_frame(uint64_t index, const sc_core::sc_time& at, Image& out) override {
    if (!source_ && !failed_) {
      try {
        source_ = open_frame_source(spec_);
      } catch (const std::exception& e) {
        failed_ = true;
        if (on_error_) on_error_(e.what());
      }
    }
    return source_ && source_->next_frame(index, at, out);
  }
  std::string describe() const override { return spec_; }

 private:
  std::string spec_;
  std::function<void(const std::string&)> on_error_;
  std::unique_ptr<FrameSource> source_;
  bool failed_ = false;
};

}  // namespace

const CameraBackend& camera_backend() {
  static std::mutex mutex;
  static const CameraBackend* backend = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (!backend) backend = load_backend();
  return *backend;
}

std::string default_camera_source() {
  return std::string(kOpencvSamples) + "fruits.jpg," + kOpencvSamples + "baboon.jpg";
}

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec) {
  if (spec.empty()) throw std::runtime_error("camera source: empty file name");
  return camera_backend().open(spec);
}

}  // namespace orgsim::models

namespace orgsim::models {

std::unique_ptr<FrameSource> open_frame_source_when_needed(
    const std::string& spec, std::function<void(const std::string&)> on_error) {
  return std::make_unique<OpenedWhenNeeded>(spec, std::move(on_error));
}

}  // namespace orgsim::models
