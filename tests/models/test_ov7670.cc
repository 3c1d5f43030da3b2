// OV7670 model: register file (IDs, reset values, soft reset), VGA / QVGA /
// QQVGA frame and line timing from XCLK, CLKRC and COM14, COM10 sync
// polarity, and the YUV 4:2:2 bytes of a known picture against a host
// computation written here independently (BT.601 full range, TSLB/COM13
// byte order).
#include <gtest/gtest.h>

#include <cmath>
#include <systemc>
#include <vector>

#include "orgsim/models/camera/ov_sensor.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

// A 640x480 picture with a different colour in every pixel.
Image test_picture() {
  Image img;
  img.width = 640;
  img.height = 480;
  img.rgb.resize(640 * 480 * 3);
  for (uint32_t y = 0; y < 480; ++y) {
    for (uint32_t x = 0; x < 640; ++x) {
      uint8_t* p = &img.rgb[(y * 640 + x) * 3];
      p[0] = uint8_t(x * 7 + y);
      p[1] = uint8_t(y * 3 + (x >> 2));
      p[2] = uint8_t(255 - x + y * 5);
    }
  }
  img.id = 1;
  return img;
}

struct StillSource : FrameSource {
  Image img = test_picture();
  bool next_frame(uint64_t, const sc_time&, Image& out) override {
    out = img;
    return true;
  }
  std::string describe() const override { return "test picture"; }
};

// The host's expectation: YUYV/UYVY of pixel pairs, BT.601 full range
// with 16-bit integer coefficients, written out here.
std::vector<uint8_t> expected_yuv(const Image& img, bool uyvy) {
  std::vector<uint8_t> out;
  auto c8 = [](int v) { return uint8_t(v < 0 ? 0 : v > 255 ? 255 : v); };
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; x += 2) {
      const uint8_t* a = &img.rgb[(y * img.width + x) * 3];
      const uint8_t* b = a + 3;
      const uint8_t y0 = c8((19595 * a[0] + 38470 * a[1] + 7471 * a[2] + 32768) >> 16);
      const uint8_t y1 = c8((19595 * b[0] + 38470 * b[1] + 7471 * b[2] + 32768) >> 16);
      const int r = a[0] + b[0], g = a[1] + b[1], bl = a[2] + b[2];
      const uint8_t u = c8(128 + ((-11059 * r - 21709 * g + 32768 * bl + 65536) >> 17));
      const uint8_t v = c8(128 + ((32768 * r - 27439 * g - 5329 * bl + 65536) >> 17));
      if (uyvy) {
        out.insert(out.end(), {u, y0, v, y1});
      } else {
        out.insert(out.end(), {y0, u, y1, v});
      }
    }
  }
  return out;
}

struct Recorder : VideoSink {
  std::vector<VideoFrame> frames;
  std::vector<VideoLine> lines;
  std::vector<std::vector<uint8_t>> data;
  sc_time line_event_time;
  void video_frame(const VideoFrame& f) override { frames.push_back(f); }
  void video_line(const VideoLine& l) override {
    if (l.line == 0) data.clear(), lines.clear();
    lines.push_back(l);
    data.emplace_back(l.data, l.data + l.bytes);
    line_event_time = sc_time_stamp();
  }
};

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Ov7670 camera;
  Ov7670 fast;  // PCLK and frame geometry set by properties
  Recorder rec, fast_rec;
  bool done = false;

  explicit Bench(sc_module_name n)
      : sc_module(n),
        camera("camera", std::make_unique<StillSource>()),
        fast("fast", std::make_unique<StillSource>()) {
    camera.connect(&rec);
    fast.connect(&fast_rec);
    SC_THREAD(run);
  }

  // Waits for the next frame start (VSYNC) and returns its record.
  VideoFrame next_frame() {
    const size_t n = rec.frames.size();
    while (rec.frames.size() == n) wait(100, SC_US);
    return rec.frames.back();
  }
  // Waits until the frame `f` has delivered all its lines.
  void finish_frame(const VideoFrame& f) {
    while (!(rec.lines.size() == f.active_lines && rec.lines.back().frame == f.index)) {
      wait(100, SC_US);
    }
  }
  static sc_time pclks(double n, double hz) {
    return sc_time(double(std::llround(n * 1e12 / hz)), SC_PS);
  }

  void run() {
    // Reset values: IDs and the registers the drivers program.
    EXPECT_EQ(camera.reg(0x0A), 0x76);  // PID
    EXPECT_EQ(camera.reg(0x0B), 0x73);  // VER
    EXPECT_EQ(camera.reg(0x1C), 0x7F);  // MIDH
    EXPECT_EQ(camera.reg(0x1D), 0xA2);  // MIDL
    EXPECT_EQ(camera.reg(0x11), 0x80);  // CLKRC
    EXPECT_EQ(camera.reg(0x12), 0x00);  // COM7
    EXPECT_EQ(camera.reg(0x3A), 0x0C);  // TSLB
    EXPECT_EQ(camera.reg(0x3D), 0x88);  // COM13
    camera.write_register(0x0A, 0x12);  // ID registers are read-only
    EXPECT_EQ(camera.reg(0x0A), 0x76);

    // VGA at XCLK 24 MHz, CLKRC prescale 1: PCLK 24 MHz, VSYNC period
    // 510 lines x 1568 PCLK = 33.32 ms, VSYNC 3 lines, first HREF at line
    // 20, 1280 bytes per line at one PCLK each. Reset order: UYVY.
    wait(1, SC_US);
    ASSERT_EQ(rec.frames.size(), 1u);
    VideoFrame f0 = rec.frames[0];
    EXPECT_EQ(f0.vsync_start, SC_ZERO_TIME);
    EXPECT_EQ(f0.period, pclks(510 * 1568, 24e6));
    EXPECT_EQ(f0.period, sc_time(33320, SC_US));
    EXPECT_EQ(f0.vsync_end - f0.vsync_start, pclks(3 * 1568, 24e6));
    EXPECT_EQ(f0.active_lines, 480u);
    EXPECT_EQ(f0.total_lines, 510u);
    finish_frame(f0);
    ASSERT_EQ(rec.lines.size(), 480u);
    EXPECT_EQ(rec.lines[0].href_start, f0.vsync_start + pclks(20 * 1568, 24e6));
    EXPECT_EQ(rec.lines[1].href_start, f0.vsync_start + pclks(21 * 1568, 24e6));
    EXPECT_EQ(rec.lines[479].href_start, f0.vsync_start + pclks(499 * 1568, 24e6));
    EXPECT_EQ(rec.lines[479].bytes, 1280u);
    EXPECT_EQ(rec.line_event_time, rec.lines[479].href_start);  // the event at HREF's start
    EXPECT_EQ(rec.lines[479].byte_time(1279), f0.vsync_start + pclks(499 * 1568 + 1279, 24e6));
    {
      const std::vector<uint8_t> want = expected_yuv(test_picture(), true);
      std::vector<uint8_t> got;
      for (auto& d : rec.data) got.insert(got.end(), d.begin(), d.end());
      ASSERT_EQ(got.size(), want.size());
      EXPECT_TRUE(got == want) << "UYVY bytes differ from the host conversion";
    }
    VideoFrame f1 = next_frame();
    EXPECT_EQ(f1.vsync_start - f0.vsync_start, sc_time(33320, SC_US));

    // Linux's YUYV set-up (TSLB 0x04, COM13 0xC0) and negative VSYNC
    // (COM10[1]); both take effect at the next frame.
    camera.write_register(0x3A, 0x04);
    camera.write_register(0x3D, 0xC0);
    camera.write_register(0x15, 0x02);
    VideoFrame f2 = next_frame();
    EXPECT_FALSE(f2.vsync_active_high);
    finish_frame(f2);
    {
      const std::vector<uint8_t> want = expected_yuv(test_picture(), false);
      EXPECT_TRUE(std::equal(rec.data[0].begin(), rec.data[0].end(), want.begin()));
      EXPECT_TRUE(std::equal(rec.data[479].begin(), rec.data[479].end(), want.end() - 1280));
    }

    // QVGA as the OmniVision implementation guide programs it: COM3 DCW
    // enable, COM14 0x19 (PCLK / 2), DCWCTR 0x11. The frame period stays
    // 510 x 1568 PCLK; 240 lines, every other sensor line, 640 bytes at
    // 12 MHz.
    camera.write_register(0x0C, 0x04);
    camera.write_register(0x3E, 0x19);
    camera.write_register(0x72, 0x11);
    VideoFrame f3 = next_frame();
    EXPECT_EQ(f3.period, sc_time(33320, SC_US));
    EXPECT_EQ(f3.active_lines, 240u);
    finish_frame(f3);
    EXPECT_EQ(rec.lines[0].bytes, 640u);
    EXPECT_EQ(rec.lines[0].pclk_hz, 12e6);
    EXPECT_EQ(rec.lines[0].href_start, f3.vsync_start + pclks(20 * 1568, 24e6));
    EXPECT_EQ(rec.lines[239].href_start, f3.vsync_start + pclks((20 + 478) * 1568, 24e6));
    EXPECT_EQ(rec.lines[239].byte_time(639), rec.lines[239].href_start + pclks(639, 12e6));
    {
      // The host's 2x2 box average of the picture, then YUYV.
      const Image small = scale_image(test_picture(), 320, 240);
      const uint8_t* p = &small.rgb[(10 * 320 + 20) * 3];
      const uint8_t* q = &test_picture().rgb[(20 * 640 + 40) * 3];
      EXPECT_EQ(p[0], (q[0] + q[3] + q[640 * 3] + q[640 * 3 + 3] + 2) / 4);
      const std::vector<uint8_t> want = expected_yuv(small, false);
      std::vector<uint8_t> got;
      for (auto& d : rec.data) got.insert(got.end(), d.begin(), d.end());
      ASSERT_EQ(got.size(), want.size());
      size_t k = 0;
      while (k < got.size() && got[k] == want[k]) ++k;
      EXPECT_EQ(k, got.size()) << "QVGA bytes differ at " << k << ": " << int(got[k]) << " vs "
                               << int(want[k]);
    }

    // QQVGA: COM14 0x1A (PCLK / 4), DCWCTR 0x22: 160 x 120, 320 bytes at
    // 6 MHz on every 4th sensor line.
    camera.write_register(0x3E, 0x1A);
    camera.write_register(0x72, 0x22);
    VideoFrame f4 = next_frame();
    EXPECT_EQ(f4.period, sc_time(33320, SC_US));
    EXPECT_EQ(f4.active_lines, 120u);
    finish_frame(f4);
    EXPECT_EQ(rec.lines[0].bytes, 320u);
    EXPECT_EQ(rec.lines[0].pclk_hz, 6e6);
    EXPECT_EQ(rec.lines[119].href_start, f4.vsync_start + pclks((20 + 476) * 1568, 24e6));

    // CLKRC prescale 2 (CLKRC = 0x01): PCLK 12 MHz, the frame twice as long.
    camera.write_register(0x11, 0x01);
    VideoFrame f5 = next_frame();
    EXPECT_EQ(f5.period, sc_time(66640, SC_US));
    VideoFrame f6 = next_frame();
    EXPECT_EQ(f6.vsync_start - f5.vsync_start, sc_time(66640, SC_US));

    // COM7 soft reset: registers to their defaults, a new frame at once.
    const sc_time t = sc_time_stamp();
    camera.write_register(0x12, 0x80);
    EXPECT_EQ(camera.reg(0x11), 0x80);
    EXPECT_EQ(camera.reg(0x3E), 0x00);
    EXPECT_EQ(camera.reg(0x12), 0x00);
    VideoFrame f7 = next_frame();
    EXPECT_EQ(f7.vsync_start, t);
    EXPECT_EQ(f7.period, sc_time(33320, SC_US));
    EXPECT_EQ(f7.active_lines, 480u);
    // Property overrides (bench.fast.*): pixel clock 12 MHz, 100 pixel
    // times per line, 100 lines: a frame of 100 x 200 / 12 MHz.
    ASSERT_GE(fast_rec.frames.size(), 2u);
    EXPECT_EQ(fast_rec.frames[0].period, pclks(100 * 200, 12e6));
    EXPECT_EQ(fast_rec.frames[1].vsync_start, pclks(100 * 200, 12e6));
    EXPECT_EQ(fast_rec.frames[0].total_lines, 100u);
    // The vertical layout scales with it: VSYNC 3 x 100/510 -> 1 line.
    EXPECT_EQ(fast_rec.frames[0].vsync_end, pclks(200, 12e6));
    done = true;
    sc_stop();
  }
};

TEST(Ov7670, RegistersFrameTimingAndYuv) {
  PropertyStore::global().set("bench.fast.pclk", "12MHz");
  PropertyStore::global().set("bench.fast.line_tp", "100");
  PropertyStore::global().set("bench.fast.frame_lines", "100");
  Bench bench("bench");
  sc_start(sc_time(2, SC_SEC));
  EXPECT_TRUE(bench.done);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
