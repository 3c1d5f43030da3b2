// The camera path of the BF537 module with the real DMA controller,
// programmed as a driver does (SRV-1 i2c.c/camera.c, the firmware runtime's
// twi.c/ppi.c): the OV7670 reset and set to QVGA YUYV over the TWI in SCCB
// mode, its PID read back, one frame through the PPI (2/3 external syncs,
// PACK_EN) and 2D DMA channel 0 into SDRAM. The bytes equal the host's
// conversion of the source picture; the last sample is at the PCLK edge the
// frame timing gives, DMA completes after it within the bus time, and
// DMA_DONE reaches the SIC as IRQ_PPI. The core is held: the test is the
// firmware.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <systemc>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using namespace orgsim::models;
using orgsim::test::MmrInitiator;

namespace {

constexpr uint32_t kBuffer = 0x00100000;  // SDRAM
constexpr uint32_t kWidth = 320, kHeight = 240;

// A 640x480 binary PPM (OpenCV reads it) with a colour per pixel.
std::string write_picture() {
  const std::string path = testing::TempDir() + "camera_module_picture.ppm";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f, "P6\n640 480\n255\n");
  for (uint32_t y = 0; y < 480; ++y) {
    for (uint32_t x = 0; x < 640; ++x) {
      const uint8_t p[3] = {uint8_t(x ^ y), uint8_t(x * 2 + y), uint8_t(255 - y)};
      std::fwrite(p, 1, 3, f);
    }
  }
  std::fclose(f);
  return path;
}

uint32_t dma0(uint32_t off) { return DMA0_BASE + off; }

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Bf537Module module{"module"};
  MmrInitiator cpu{"cpu"};
  sc_time dma_done_at;
  bool finished = false;

  explicit Bench(sc_module_name n) : sc_module(n) {
    cpu.socket.bind(module.bus.target);
    module.core.hold();
    module.pll.preset(20 << PLL_CTL_MSEL_SHIFT, 0x0005);  // SCLK 100 MHz
    module.dma.on_work_unit_done(DMA_PMAP_PPI, [this](const sc_time& t) { dma_done_at = t; });
    SC_THREAD(run);
  }

  // One SCCB register write as the runtime's sccb_write: 3 phases.
  sc_time sccb_write(uint8_t reg, uint8_t value) {
    cpu.write16(TWI_INT_STAT, 0xFF);
    cpu.write16(TWI_XMT_DATA8, reg);
    const sc_time t0 = sc_time_stamp();
    cpu.write16(TWI_MASTER_CTL, 2 << TWI_DCNT_SHIFT | TWI_MEN);
    cpu.write16(TWI_XMT_DATA8, value);
    while (!(cpu.read16(TWI_INT_STAT) & (TWI_INT_MCOMP | TWI_INT_MERR))) wait(1, SC_US);
    EXPECT_EQ(cpu.read16(TWI_INT_STAT) & TWI_INT_MERR, 0u);
    return t0;
  }
  uint8_t sccb_read(uint8_t reg) {
    cpu.write16(TWI_INT_STAT, 0xFF);
    cpu.write16(TWI_XMT_DATA8, reg);
    cpu.write16(TWI_MASTER_CTL, 1 << TWI_DCNT_SHIFT | TWI_MEN);
    while (!(cpu.read16(TWI_INT_STAT) & TWI_INT_MCOMP)) wait(1, SC_US);
    cpu.write16(TWI_INT_STAT, 0xFF);
    cpu.write16(TWI_MASTER_CTL, 1 << TWI_DCNT_SHIFT | TWI_MEN | TWI_MDIR);
    while (!(cpu.read16(TWI_INT_STAT) & TWI_INT_MCOMP)) wait(1, SC_US);
    return uint8_t(cpu.read16(TWI_RCV_DATA8));
  }

  void run() {
    ASSERT_TRUE(module.camera);
    EXPECT_STREQ(module.camera->model(), "OV7670");
    // TWI: 100 kHz from SCLK 100 MHz, SCCB.
    cpu.write16(TWI_CONTROL, TWI_ENA | TWI_SCCB | 10);
    cpu.write16(TWI_CLKDIV, TWI_CLKLOW(50) | TWI_CLKHI(50));
    cpu.write16(TWI_MASTER_ADDR, 0x21);
    // COM7 reset: the register is written at the end of the data byte,
    // 1 + 3 x 9 bit times after the start; frames restart there.
    const sc_time reset = sccb_write(0x12, 0x80) + sc_time(280, SC_US);
    wait(2, SC_MS);
    EXPECT_EQ(sccb_read(0x0A), 0x76);
    EXPECT_EQ(sccb_read(0x0B), 0x73);
    // QVGA (COM7[4]), YUYV, full range: the firmware example's set-up.
    for (auto [r, v] :
         {std::pair<uint8_t, uint8_t>{0x12, 0x10}, {0x3A, 0x04}, {0x3D, 0xC0}, {0x40, 0xC0}}) {
      sccb_write(r, v);
    }
    EXPECT_EQ(sccb_read(0x12), 0x10);
    wait(40, SC_MS);  // the new mode from the next frame on

    // DMA0: 2D, 16-bit words, one row per line, interrupt at the end.
    cpu.write32(dma0(DMA_START_ADDR), kBuffer);
    cpu.write16(dma0(DMA_X_COUNT), kWidth);
    cpu.write16(dma0(DMA_X_MODIFY), 2);
    cpu.write16(dma0(DMA_Y_COUNT), kHeight);
    cpu.write16(dma0(DMA_Y_MODIFY), 2);
    cpu.write16(dma0(DMA_CONFIG), WNR | WDSIZE_16 | DMA2D | DI_EN | DMAEN);
    // PPI as the SRV-1's camera_init.
    const uint32_t ctl = PPI_PACK_EN | 2 << PPI_PORT_CFG_SHIFT | 3 << PPI_XFR_TYPE_SHIFT;
    cpu.write16(PPI_CONTROL, ctl);
    cpu.write16(PPI_COUNT, 2 * kWidth - 1);
    cpu.write16(PPI_DELAY, 0);
    cpu.write16(PPI_FRAME, kHeight);
    const sc_time enable = sc_time_stamp();
    cpu.write16(PPI_CONTROL, ctl | PPI_PORT_EN);
    while (!(cpu.read16(dma0(DMA_IRQ_STATUS)) & DMA_DONE)) wait(10, SC_US);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_PPI));
    cpu.write16(PPI_CONTROL, ctl);
    EXPECT_EQ(cpu.read16(PPI_STATUS), 0u);

    // The frame: the first VSYNC after the enable, frames 33.32 ms apart
    // from the reset; line 239 on sensor line 20 + 478; byte 639 at PCLK
    // 24 MHz (COM7 QVGA, no PCLK divider).
    const sc_time period(33320, SC_US);
    const double n = std::ceil((enable - reset) / period);
    const sc_time vsync = reset + period * n;
    auto pclks = [](double k) { return sc_time(double(std::llround(k * 1e12 / 24e6)), SC_PS); };
    const sc_time last = vsync + pclks(498 * 1568) + pclks(639);
    EXPECT_EQ(module.ppi.last_sample_time(), last);
    EXPECT_GE(dma_done_at, last);
    EXPECT_LT(dma_done_at, last + sc_time(1, SC_US));  // the last burst's bus time
    std::printf("frame at %s, last sample %s, DMA done %s\n", vsync.to_string().c_str(),
                last.to_string().c_str(), dma_done_at.to_string().c_str());

    // The bytes: the host's conversion of the source picture.
    Image picture;
    auto source = open_frame_source(testing::TempDir() + "camera_module_picture.ppm");
    ASSERT_TRUE(source->next_frame(0, SC_ZERO_TIME, picture));
    const std::vector<uint8_t> want =
        rgb_to_yuv422(scale_image(picture, kWidth, kHeight), YuvOrder::YUYV, YuvRange::Full);
    std::vector<uint8_t> got(want.size());
    ASSERT_TRUE(module.debug_read(kBuffer, got.data(), uint32_t(got.size())));
    size_t k = 0;
    while (k < got.size() && got[k] == want[k]) ++k;
    EXPECT_EQ(k, got.size()) << "SDRAM frame differs from the host conversion at byte " << k
                             << (k < got.size() ? ": " + std::to_string(got[k]) + " vs " +
                                                      std::to_string(want[k])
                                                : std::string());
    finished = true;
    sc_stop();
  }
};

TEST(CameraModule, Ov7670QvgaFrameThroughTwiPpiAndDma) {
  const std::string picture = write_picture();
  // The module is "bench.module": its properties are "bench.module.*".
  PropertyStore::global().set("bench.module.camera.source", picture);
  Bench bench("bench");
  sc_start(sc_time(1, SC_SEC));
  EXPECT_TRUE(bench.finished);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
