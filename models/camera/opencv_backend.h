// The part of the camera models that needs OpenCV (decoding image files and
// videos, area-interpolated scaling), built as its own shared library
// (liborgsim_camera_opencv.so) that frame_source.cc loads with dlopen the
// first time a frame source is opened or a picture scaled. A program that
// never shows the camera a picture (the vision bench, the SURF ladder, every
// firmware that does not capture) never loads OpenCV and its dependencies
// (docs/performance.md "Platform": they were most of the platform's
// start-up).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "orgsim/models/camera/frame_source.h"

namespace orgsim::models {

struct CameraBackend {
  // open_frame_source's work (frame_source.h); throws std::runtime_error.
  std::unique_ptr<FrameSource> (*open)(const std::string& spec);
  // scale_image's work (yuv422.h) for sizes that differ.
  Image (*scale)(const Image& src, uint32_t width, uint32_t height);
};

// The backend, loaded on the first call (thread-safe); throws
// std::runtime_error when the library cannot be loaded (frame_source.cc).
const CameraBackend& camera_backend();

// The plugin's one exported symbol.
extern "C" const CameraBackend* orgsim_camera_backend();
constexpr const char* kCameraBackendSymbol = "orgsim_camera_backend";

}  // namespace orgsim::models
