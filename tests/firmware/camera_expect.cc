// The checksum a camera capture of firmware/apps/camera_capture must have:
// the picture of `image` scaled to WIDTH x HEIGHT and converted to YUV 4:2:2
// (YUYV, full range) with the camera model's own functions, CRC-32 over the
// bytes as they lie in memory. usage: camera_expect IMAGE WIDTH HEIGHT
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "orgsim/models/camera/frame_source.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/emac/ethernet_port.h"

namespace {
// The CRC-32 of IEEE 802.3 (the firmware's rt_crc32 is the same).
uint32_t crc32(const std::vector<uint8_t>& bytes) {
  return orgsim::models::ethernet::crc32(bytes.data(), bytes.size());
}
}  // namespace

int sc_main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: camera_expect IMAGE WIDTH HEIGHT\n");
    return 2;
  }
  try {
    using namespace orgsim::models;
    auto source = open_frame_source(argv[1]);
    Image picture;
    if (!source->next_frame(0, sc_core::SC_ZERO_TIME, picture)) {
      std::fprintf(stderr, "camera_expect: %s has no frame\n", argv[1]);
      return 1;
    }
    const uint32_t w = uint32_t(std::atoi(argv[2])), h = uint32_t(std::atoi(argv[3]));
    const std::vector<uint8_t> yuv =
        rgb_to_yuv422(scale_image(picture, w, h), YuvOrder::YUYV, YuvRange::Full);
    std::printf("crc32 %08x\n", crc32(yuv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "camera_expect: %s\n", e.what());
    return 1;
  }
  return 0;
}
