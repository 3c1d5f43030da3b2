// Where a camera's pictures come from: the scene in front of the lens for
// each frame. Image files, a glob of files or a video (read with OpenCV)
// today; the organism's world model implements the same interface later.
// The sensor model scales the picture to its output resolution and converts
// it to YUV 4:2:2 as the sensor would (camera/yuv422.h).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <systemc>
#include <vector>

namespace orgsim::models {

// An RGB picture, 8 bits per channel, rows top to bottom, R G B per pixel.
struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
  // Identifies the content: equal ids mean equal pixels, so a sensor can
  // reuse its conversion (a still image keeps its id frame after frame).
  uint64_t id = 0;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The picture of frame `index` (0, 1, 2, ... in the sensor's order),
  // whose exposure starts at simulated time `at`. False when there is none
  // (the sensor then outputs black).
  virtual bool next_frame(uint64_t index, const sc_core::sc_time& at, Image& out) = 0;
  // For log lines: what the source reads.
  virtual std::string describe() const = 0;
};

// The opencv-doc sample images (Debian package opencv-doc), the camera's
// default source: a comma-separated list of files.
std::string default_camera_source();

// Opens `spec`: one image file, a comma-separated list of image files, a
// glob pattern (* ? [ ]: the matching files, sorted by name) — frame n shows
// file n modulo their number — or a video file (.avi .mp4 .mkv .mov .webm
// .mpg: frame n is video frame n, the video restarting at its end). Checks
// that every file can be read; throws std::runtime_error naming the file.
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec);

// `spec` opened when the first picture is asked for, not now: the camera
// backend (OpenCV) is loaded only by a run whose sensor delivers a frame.
// When it cannot be opened then, on_error gets the message once and every
// frame is black.
std::unique_ptr<FrameSource> open_frame_source_when_needed(
    const std::string& spec, std::function<void(const std::string&)> on_error);

}  // namespace orgsim::models
