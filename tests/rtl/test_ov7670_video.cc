// Unit testbench of rtl/camera/ov7670_video.sv: the OV7670's pins for every
// output size the model decodes, both sync polarities, the clock dividers,
// the window registers, register latching at frame starts and restarts.
// A receiver samples HREF, VSYNC and D at PCLK's rising edge, as the PPI
// does with POLC = 0.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "Vov7670_video.h"
#include "rtl_bench.h"

namespace {

using orgsim::rtl_test::context;

uint8_t pattern(unsigned line, unsigned col) { return uint8_t(line * 7 + col * 3 + 1); }

struct Line {
  uint64_t first_sample = 0;  // PCLK rising edges since the frame start
  uint64_t first_clock = 0;   // master clocks since the frame start
  std::vector<uint8_t> bytes;
};

struct Frame {
  std::vector<Line> lines;
  uint64_t vsync_samples = 0;
  uint64_t samples = 0;  // PCLK rising edges in the frame
  uint64_t clocks = 0;   // master clocks in the frame
  bool href_idle_level = false, vsync_idle_level = false;
};

struct Sensor {
  std::unique_ptr<Vov7670_video> top{new Vov7670_video(&context())};
  uint64_t clocks = 0;
  bool prev_pclk = false;

  Sensor() {
    top->reg_clkrc = 0x80;
    top->reg_com3 = 0;
    top->reg_com7 = 0;
    top->reg_com10 = 0;
    top->reg_com14 = 0;
    top->reg_dcw = 0x11;
    top->reg_hstart = 0x11;
    top->reg_hstop = 0x61;
    top->reg_href = 0x80;
    top->reg_vstrt = 0x03;
    top->reg_vstop = 0x7B;
    top->reg_vref = 0;
    top->line_tp = 784;
    top->frame_lines = 510;
    top->rd_data = 0;
    // Verilator's first evaluation sets up the edge detection: no edge yet.
    top->clk = 0;
    top->eval();
  }
  ~Sensor() { top->final(); }

  // One master clock: rising edge (the sensor's registers), the byte it
  // asked for, falling edge. `on_sample` sees every PCLK rising edge.
  template <typename F>
  void clock(F&& on_sample) {
    for (int edge = 1; edge >= 0; --edge) {
      top->clk = edge;
      top->eval();
      if (edge == 1 && top->rd_en) top->rd_data = pattern(top->rd_line, top->rd_col);
      if (top->pclk && !prev_pclk) on_sample();
      prev_pclk = top->pclk;
    }
    ++clocks;
  }
  void clock() {
    clock([] {});
  }
  void restart() {
    top->rst = 1;
    clock();
    top->rst = 0;
  }

  // From a frame start on the pins (after restart() or the previous
  // frame) to the next: the lines as a receiver sees them.
  Frame frame(bool href_low = false, bool vsync_low = false) {
    Frame f;
    bool prev_href = false;
    uint64_t clocks_at_start = 0;
    bool started = false, last_vsync = false;
    bool rose = false;  // a PCLK rising edge in the clock just done
    auto sample = [&] {
      rose = true;
      if (!started) return;
      const bool href = bool(top->href) != href_low, vsync = bool(top->vsync) != vsync_low;
      if (href) {
        if (!prev_href) f.lines.push_back({f.samples, clocks - clocks_at_start, {}});
        f.lines.back().bytes.push_back(top->d);
      } else {
        if (top->d != 0) ADD_FAILURE() << "D not 0 outside HREF at sample " << f.samples;
      }
      if (vsync) ++f.vsync_samples;
      last_vsync = vsync;
      prev_href = href;
      ++f.samples;
    };
    for (uint64_t guard = 0; guard < 20'000'000; ++guard) {
      rose = false;
      clock(sample);
      // frame_start shows after the rising edge of the frame's first clock.
      if (top->frame_start) {
        if (started) {
          f.clocks = clocks - 1 - clocks_at_start;
          // That first clock's sample belongs to the next frame.
          if (rose) {
            --f.samples;
            if (last_vsync) --f.vsync_samples;
          }
          return f;
        }
        started = true;
        clocks_at_start = clocks - 1;  // the index of the clock just done
        f.samples = 0;
        if (rose) sample();  // this clock's PCLK edge went by before `started`
      }
    }
    ADD_FAILURE() << "no frame end";
    return f;
  }
};

constexpr uint64_t kLineClocks = 1568, kFrameLines = 510;

void expect_geometry(const Frame& f, unsigned width, unsigned height, unsigned line_step,
                     uint64_t clocks_per_byte, unsigned first_line = 20, uint64_t href_offset = 0,
                     uint64_t pclk_rise = 0) {
  ASSERT_EQ(f.lines.size(), height);
  for (unsigned k = 0; k < height; ++k) {
    const Line& l = f.lines[k];
    ASSERT_EQ(l.bytes.size(), width * 2u) << "line " << k;
    const uint64_t want = (first_line + uint64_t(k) * line_step) * kLineClocks * clocks_per_byte +
                          href_offset * clocks_per_byte + pclk_rise;
    ASSERT_EQ(l.first_clock, want) << "line " << k;
    for (unsigned c = 0; c < width * 2; ++c) ASSERT_EQ(l.bytes[c], pattern(k, c)) << k << "," << c;
  }
}

TEST(Ov7670Video, ResetVgaFrameAsTheDatasheet) {
  Sensor s;
  s.restart();
  const Frame f = s.frame();
  EXPECT_EQ(f.clocks, kLineClocks * kFrameLines);
  EXPECT_EQ(f.samples, kLineClocks * kFrameLines);  // PCLK = master clock
  EXPECT_EQ(f.vsync_samples, 3 * kLineClocks);
  expect_geometry(f, 640, 480, 1, 1);
  // The next frame is the same.
  const Frame g = s.frame();
  EXPECT_EQ(g.clocks, f.clocks);
  EXPECT_EQ(g.lines.size(), 480u);
}

TEST(Ov7670Video, QvgaByCom7TakesEverySecondLine) {
  Sensor s;
  s.top->reg_com7 = 0x10;
  s.restart();
  expect_geometry(s.frame(), 320, 240, 2, 1);
}

TEST(Ov7670Video, QqvgaByDcwTakesEveryFourthLine) {
  Sensor s;
  s.top->reg_com3 = 0x04;
  s.top->reg_dcw = 0x22;
  s.restart();
  expect_geometry(s.frame(), 160, 120, 4, 1);
}

TEST(Ov7670Video, CifLinesFollowFloorOfKTimesWindowOverHeight) {
  Sensor s;
  s.top->reg_com7 = 0x20;
  s.restart();
  const Frame f = s.frame();
  ASSERT_EQ(f.lines.size(), 288u);
  for (unsigned k = 0; k < 288; ++k) {
    ASSERT_EQ(f.lines[k].first_clock, (20 + k * 480 / 288) * kLineClocks) << k;
    ASSERT_EQ(f.lines[k].bytes.size(), 704u);
  }
}

TEST(Ov7670Video, Com10InvertsHrefAndVsync) {
  Sensor s;
  s.top->reg_com10 = 0x0A;
  s.restart();
  // Before the frame: idle levels are high for active-low syncs.
  s.clock();
  EXPECT_EQ(s.top->vsync, 0);  // VSYNC asserted (low) in the first lines
  const Frame f = s.frame(true, true);
  EXPECT_EQ(f.vsync_samples, 3 * kLineClocks);
  expect_geometry(f, 640, 480, 1, 1);
}

TEST(Ov7670Video, ClkrcPrescalerStretchesEverything) {
  Sensor s;
  s.top->reg_clkrc = 0x01;  // XCLK / 2
  s.restart();
  const Frame f = s.frame();
  EXPECT_EQ(f.clocks, 2 * kLineClocks * kFrameLines);
  EXPECT_EQ(f.samples, kLineClocks * kFrameLines);
  // PCLK rises one master clock into each byte.
  expect_geometry(f, 640, 480, 1, 2, 20, 0, 1);
}

TEST(Ov7670Video, ClkrcBypassIgnoresTheDivider) {
  Sensor s;
  s.top->reg_clkrc = 0x45;
  s.restart();
  EXPECT_EQ(s.frame().clocks, kLineClocks * kFrameLines);
}

TEST(Ov7670Video, Com14DividesPclkAndTheData) {
  Sensor s;
  s.top->reg_com7 = 0x10;   // QVGA: 640 bytes
  s.top->reg_com14 = 0x11;  // PCLK / 2: 1280 pixel clocks of HREF
  s.restart();
  const Frame f = s.frame();
  EXPECT_EQ(f.clocks, kLineClocks * kFrameLines);
  EXPECT_EQ(f.samples, kLineClocks * kFrameLines / 2);
  expect_geometry(f, 320, 240, 2, 1, 20, 0, 1);
}

TEST(Ov7670Video, WindowRegistersMoveHrefAndVsyncSpacing) {
  Sensor s;
  s.top->reg_hstart = 0x12;  // 144: HREF 8 tP = 16 pixel clocks later
  s.top->reg_hstop = 0x62;
  s.top->reg_vstrt = 0x04;  // 16: four lines later
  s.top->reg_vstop = 0x7C;
  s.restart();
  expect_geometry(s.frame(), 640, 480, 1, 1, 24, 16);
}

TEST(Ov7670Video, NarrowWindowsCrop) {
  Sensor s;
  s.top->reg_hstop = 0x31;  // 392 - 136 = 256 tP
  s.top->reg_vstop = 0x3B;  // 236 - 12 = 224 lines
  s.restart();
  const Frame f = s.frame();
  ASSERT_EQ(f.lines.size(), 224u);
  EXPECT_EQ(f.lines[0].bytes.size(), 512u);
}

TEST(Ov7670Video, RegistersTakeEffectAtTheNextFrame) {
  Sensor s;
  s.restart();
  // Half-way through a VGA frame the output switches to QVGA.
  for (uint64_t c = 0; c < kLineClocks * 100; ++c) s.clock();
  s.top->reg_com7 = 0x10;
  // The rest of this frame stays VGA: lines 80.. of 480 still 1280 bytes.
  bool prev = false;
  unsigned long_lines = 0;
  while (!s.top->frame_start) {
    s.clock([&] {
      if (s.top->href && !prev) ++long_lines;
      prev = s.top->href;
    });
  }
  EXPECT_EQ(long_lines, 480u - 80u);
  // The frame that just started is QVGA: 240 lines of 640 bytes.
  unsigned lines = 0, bytes = 0;
  prev = false;
  do {
    s.clock([&] {
      if (s.top->href) {
        if (!prev) ++lines;
        ++bytes;
      }
      prev = s.top->href;
    });
  } while (!s.top->frame_start);
  EXPECT_EQ(lines, 240u);
  EXPECT_EQ(bytes, 240u * 640u);
}

TEST(Ov7670Video, RestartMidFrameBeginsANewFrame) {
  Sensor s;
  s.restart();
  for (uint64_t c = 0; c < kLineClocks * 300 + 17; ++c) s.clock();
  s.restart();
  s.clock();
  EXPECT_EQ(s.top->frame_start, 1);
  EXPECT_EQ(s.top->vsync, 1);
}

TEST(Ov7670Video, PclkEdgesAgainstTheDataEdge) {
  // Normally D changes with PCLK falling (master clock rising) and PCLK
  // rises half a clock later; COM10[4] reverses PCLK.
  for (const uint8_t com10 : {uint8_t(0x00), uint8_t(0x10)}) {
    Sensor s;
    s.top->reg_com10 = com10;
    s.restart();
    for (int c = 0; c < 100; ++c) {
      s.top->clk = 1;
      s.top->eval();
      ASSERT_EQ(s.top->pclk, com10 ? 1 : 0);
      s.top->clk = 0;
      s.top->eval();
      ASSERT_EQ(s.top->pclk, com10 ? 0 : 1);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  orgsim::rtl_test::write_coverage();
  return rc;
}
