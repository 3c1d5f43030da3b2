#include <gtest/gtest.h>

#include "Vcam_timing.h"
#include "verilated.h"

namespace {

struct Bench {
  Vcam_timing top;
  void tick() {
    top.clk = 0;
    top.eval();
    top.clk = 1;
    top.eval();
  }
};

// Geometry the library was Verilated with (rtl/CMakeLists.txt).
constexpr int kWidth = 160, kHeight = 120, kHblank = 20, kVsyncLines = 2, kVblankLines = 3;
constexpr int kLineClocks = kWidth * 2 + kHblank;
constexpr int kFrameLines = kVsyncLines + kVblankLines + kHeight;

}  // namespace

TEST(CamTiming, OneFrameHasExactLineAndByteCounts) {
  Bench b;
  b.top.rst = 1;
  b.tick();
  b.top.rst = 0;
  int href_clocks = 0, lines = 0, vsync_clocks = 0;
  bool prev_href = false;
  int first_line = -1, last_line = -1;
  for (int c = 0; c < kLineClocks * kFrameLines; ++c) {
    b.top.eval();
    if (b.top.href) {
      ++href_clocks;
      if (first_line < 0) first_line = b.top.line;
      last_line = b.top.line;
    }
    if (b.top.href && !prev_href) ++lines;
    if (b.top.vsync) ++vsync_clocks;
    prev_href = b.top.href;
    b.tick();
  }
  EXPECT_EQ(href_clocks, kWidth * 2 * kHeight);
  EXPECT_EQ(lines, kHeight);
  EXPECT_EQ(vsync_clocks, kVsyncLines * kLineClocks);
  EXPECT_EQ(first_line, 0);
  EXPECT_EQ(last_line, kHeight - 1);
}

TEST(CamTiming, ColumnCountsBytesWithinALine) {
  Bench b;
  b.top.rst = 1;
  b.tick();
  b.top.rst = 0;
  // Skip to the first active line.
  for (int c = 0; c < kLineClocks * (kVsyncLines + kVblankLines); ++c) b.tick();
  b.top.eval();
  ASSERT_TRUE(b.top.href);
  for (int col = 0; col < kWidth * 2; ++col) {
    b.top.eval();
    ASSERT_TRUE(b.top.href);
    ASSERT_EQ(b.top.column, col);
    b.tick();
  }
  b.top.eval();
  EXPECT_FALSE(b.top.href);
}
