// Equivalence of the camera paths (issue 15): two modules in one SystemC
// kernel run firmware/apps/camera_capture with the same picture, one with
// the transaction-level sensor output and PPI (module.camera.model=tlm),
// one with the Verilated pins (rtl). Asserts the frame buffers are
// byte-identical and equal to the host's conversion of the picture, and
// that every frame's DMA completion (the work unit of the PPI's channel)
// lies within one PCLK of the TLM path's.
//
// usage: rtl_camera_equivalence CAMERA_CAPTURE.elf PICTURE SIZE SYNC
//   SIZE vga|qvga|qqvga, SYNC high|low (one case per process: a SystemC
//   kernel elaborates once).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/isa/elf.h"
#include "orgsim/models/camera/frame_source.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

std::string g_elf, g_picture, g_size, g_sync;

struct Path {
  std::unique_ptr<Bf537Module> module;
  std::vector<sc_time> dma_done;
};

TEST(CameraEquivalence, TlmAndRtlCaptureTheSameFrameAtTheSameTime) {
  PropertyStore& props = PropertyStore::global();
  for (const char* m : {"tlm", "rtl"}) {
    props.set(std::string(m) + ".camera.source", g_picture);
    props.set(std::string(m) + ".camera.model", m);
    props.set(std::string(m) + ".uart0.backend", "none");
  }
  Path tlm{std::make_unique<Bf537Module>("tlm"), {}};
  Path rtl{std::make_unique<Bf537Module>("rtl"), {}};
  ASSERT_EQ(tlm.module->rtl_camera, nullptr);
  ASSERT_NE(rtl.module->rtl_camera, nullptr);
  orgsim::isa::ElfImage image;
  std::string error;
  ASSERT_TRUE(orgsim::isa::read_elf_file(g_elf, &image, &error)) << error;
  uint32_t frame_addr = 0;
  // C symbols carry a leading underscore on bfin-elf.
  ASSERT_TRUE(image.lookup("_frame", &frame_addr)) << "no symbol _frame in " << g_elf;
  for (Path* p : {&tlm, &rtl}) {
    p->module->load_elf(image, false, {"camera_capture.elf", "size=" + g_size, "sync=" + g_sync});
    p->module->dma.on_work_unit_done(DMA_PMAP_PPI,
                                     [p](const sc_time& t) { p->dma_done.push_back(t); });
  }
  while (!(tlm.module->core.finished() && rtl.module->core.finished()) &&
         sc_time_stamp() < sc_time(2, SC_SEC)) {
    sc_start(sc_time(1, SC_MS));
  }
  for (Path* p : {&tlm, &rtl}) {
    ASSERT_TRUE(p->module->core.finished()) << p->module->name();
    EXPECT_EQ(p->module->core.exit_code(), 0) << p->module->name() << ":\n"
                                              << p->module->uart0.transmitted();
  }
  const uint32_t width = g_size == "vga" ? 640 : g_size == "qvga" ? 320 : 160;
  const uint32_t height = width * 3 / 4;
  const size_t bytes = size_t(width) * height * 2;
  std::vector<uint8_t> a(bytes), b(bytes);
  ASSERT_TRUE(tlm.module->debug_read(frame_addr, a.data(), uint32_t(bytes)));
  ASSERT_TRUE(rtl.module->debug_read(frame_addr, b.data(), uint32_t(bytes)));
  // What the sensor's ISP makes of the picture (the firmware's set-up:
  // YUYV, full range).
  auto source = open_frame_source(g_picture);
  Image picture;
  ASSERT_TRUE(source->next_frame(0, SC_ZERO_TIME, picture));
  const std::vector<uint8_t> want =
      rgb_to_yuv422(scale_image(picture, width, height), YuvOrder::YUYV, YuvRange::Full);
  EXPECT_TRUE(a == want) << "the TLM path's frame differs from the host's conversion";
  size_t first_diff = 0;
  while (first_diff < bytes && a[first_diff] == b[first_diff]) ++first_diff;
  EXPECT_EQ(first_diff, bytes) << "the frames differ from byte " << first_diff << " (line "
                               << first_diff / (width * 2) << ")";
  // Both captures' DMA completions, within one PCLK (24 MHz) of each other.
  const sc_time pclk(1e12 / 24e6, SC_PS);
  ASSERT_EQ(tlm.dma_done.size(), 2u);
  ASSERT_EQ(rtl.dma_done.size(), tlm.dma_done.size());
  for (size_t k = 0; k < tlm.dma_done.size(); ++k) {
    const sc_time d = rtl.dma_done[k] > tlm.dma_done[k] ? rtl.dma_done[k] - tlm.dma_done[k]
                                                        : tlm.dma_done[k] - rtl.dma_done[k];
    EXPECT_LE(d, pclk) << "frame " << k << ": TLM " << tlm.dma_done[k] << ", RTL "
                       << rtl.dma_done[k];
    std::printf("frame %zu: DMA done TLM %s RTL %s (difference %s)\n", k,
                tlm.dma_done[k].to_string().c_str(), rtl.dma_done[k].to_string().c_str(),
                d.to_string().c_str());
  }
  // The RTL ran the pins the whole time (24 MHz master clock).
  EXPECT_GT(rtl.module->rtl_camera->clocks(), uint64_t(sc_time_stamp().to_seconds() * 24e6 * 0.5));
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 5) {
    std::fprintf(stderr,
                 "usage: rtl_camera_equivalence CAMERA_CAPTURE.elf PICTURE vga|qvga|qqvga "
                 "high|low\n");
    return 2;
  }
  g_elf = argv[1];
  g_picture = argv[2];
  g_size = argv[3];
  g_sync = argv[4];
  if ((g_size != "vga" && g_size != "qvga" && g_size != "qqvga") ||
      (g_sync != "high" && g_sync != "low")) {
    std::fprintf(stderr, "rtl_camera_equivalence: SIZE is vga, qvga or qqvga, SYNC high or low\n");
    return 2;
  }
  return RUN_ALL_TESTS();
}
