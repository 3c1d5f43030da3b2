// The outputs firmware/apps/vision_camera must print: the same kernels and
// digests (vision_bench.c built for the host with VB_HOST and VB_CAMERA, the
// host build of vision/) on the host's conversion of the same pictures —
// frames FIRST and SECOND of the camera source SOURCE, scaled to 320 x 240
// and converted to UYVY (full range) with the camera model's own functions.
// Prints "vbc frame K crc32 X" for both, then vision_bench's result lines
// (cycles 0: nothing is timed on the host).
// usage: vision_camera_host SOURCE FIRST SECOND
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "orgsim/models/camera/frame_source.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/emac/ethernet_port.h"
#include "vb_camera.h"

vb_memory_map vb_memory;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;
std::vector<uint8_t> g_frames[2];

// The CRC-32 of IEEE 802.3 (the firmware's rt_crc32 is the same).
uint32_t crc32(const std::vector<uint8_t>& bytes) {
  return orgsim::models::ethernet::crc32(bytes.data(), bytes.size());
}

}  // namespace

extern "C" int vb_camera_frames(int32_t w, int32_t h, uint8_t* uyvy0, uint8_t* uyvy1) {
  if (uint32_t(w) != kWidth || uint32_t(h) != kHeight) return -1;
  std::memcpy(uyvy0, g_frames[0].data(), g_frames[0].size());
  if (uyvy1) std::memcpy(uyvy1, g_frames[1].data(), g_frames[1].size());
  return 0;
}

int sc_main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: vision_camera_host SOURCE FIRST SECOND\n");
    return 2;
  }
  try {
    using namespace orgsim::models;
    auto source = open_frame_source(argv[1]);
    for (int k = 0; k < 2; ++k) {
      const uint64_t index = std::strtoull(argv[2 + k], nullptr, 10);
      Image picture;
      if (!source->next_frame(index, sc_core::SC_ZERO_TIME, picture)) {
        std::fprintf(stderr, "vision_camera_host: %s has no frame %s\n", argv[1], argv[2 + k]);
        return 1;
      }
      g_frames[k] =
          rgb_to_yuv422(scale_image(picture, kWidth, kHeight), YuvOrder::UYVY, YuvRange::Full);
      std::printf("vbc frame %d crc32 %08x\n", k, crc32(g_frames[k]));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vision_camera_host: %s\n", e.what());
    return 1;
  }
  // As much room as the firmware gives vb_main.
  constexpr size_t kHeapBytes = size_t(8) << 20;
  std::vector<uint8_t> heap(kHeapBytes + 32);
  const uintptr_t base = (uintptr_t(heap.data()) + 31) & ~uintptr_t(31);
  vb_memory.heap_start = base;
  vb_memory.heap_end = base + kHeapBytes;
  std::fflush(stdout);
  const int rc = vb_main(VB_CAMERA_CMDLINE);
  std::fflush(stdout);
  return rc ? 1 : 0;
}
