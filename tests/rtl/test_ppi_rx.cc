// Unit testbench of rtl/ppi/ppi_rx.sv: reset, the 1-sync and 2/3-sync
// receive modes, PPI_DELAY/PPI_COUNT, PACK_EN, SKIP_EN/SKIP_EO, DLEN,
// POLS/POLC, FT_ERR, back-pressure (OVR) and a whole VGA frame. The
// testbench drives PPI_CLK, the syncs and the data like a sensor whose
// outputs change on PPI_CLK's falling edge.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "Vppi_rx.h"
#include "rtl_bench.h"

namespace {

using orgsim::rtl_test::context;

constexpr uint16_t kPortEn = 0x0001, kDir = 0x0002, kXfrGp = 0x000C, kOneSync = 0x0000,
                   kTwoSyncs = 0x0020, kPack = 0x0080, kSkip = 0x0200, kSkipEven = 0x0400,
                   kPolc = 0x4000, kPols = 0x8000;

struct Word {
  uint16_t value;
  bool half;
  uint64_t cycle;
};

struct Ppi {
  std::unique_ptr<Vppi_rx> top{new Vppi_rx(&context())};
  uint64_t cycle = 0;
  std::vector<Word> words;
  unsigned ovr = 0, ft_err = 0, line_ends = 0, frame_starts = 0;

  Ppi() {
    top->fifo_ready = 1;
    // Verilator's first evaluation sets up the edge detection: no edge yet.
    top->ppi_clk = 0;
    top->eval();
    top->rst = 1;
    clock(0, 0, 0);
    top->rst = 0;
    words.clear();
    cycle = 0;
  }
  ~Ppi() { top->final(); }
  void configure(uint16_t control, uint16_t count, uint16_t delay, uint16_t frame) {
    top->control = control;
    top->count = count;
    top->delay = delay;
    top->frame = frame;
  }
  // One PPI_CLK period: the pins change while the clock is low, the PPI
  // samples at the rising edge (falling with POLC).
  void clock(bool fs1, bool fs2, uint16_t data) {
    top->ppi_clk = 0;
    top->fs1 = fs1;
    top->fs2 = fs2;
    top->data = data;
    top->eval();
    collect();
    top->ppi_clk = 1;
    top->eval();
    collect();
    ++cycle;
  }
  void collect() {
    // Outputs are registered at the sample edge; look once per edge.
    const bool edge = (top->ppi_clk != 0) != ((top->control & kPolc) != 0);
    if (!edge) return;
    if (top->word_valid) words.push_back({top->word, bool(top->word_half), cycle});
    ovr += top->ovr;
    ft_err += top->ft_err;
    line_ends += top->line_end;
    frame_starts += top->frame_start;
  }
  // A line: `blank` idle clocks, then HREF for `n` bytes of data(i), then
  // idle. Syncs given as active-high levels, inverted when `low`.
  void line(unsigned n, unsigned blank, bool low = false, bool vsync = false) {
    for (unsigned i = 0; i < blank; ++i) clock(low, vsync != low, 0);
    for (unsigned i = 0; i < n; ++i) clock(!low, vsync != low, uint16_t(0xA500 | (i & 0xFF)));
    for (unsigned i = 0; i < blank; ++i) clock(low, vsync != low, 0);
  }
  void vsync_pulse(unsigned clocks, bool low = false) {
    for (unsigned i = 0; i < clocks; ++i) clock(low, !low, 0);
    for (unsigned i = 0; i < 4; ++i) clock(low, low, 0);
  }
};

TEST(PpiRx, ResetAndDisabledGiveNothing) {
  Ppi p;
  EXPECT_EQ(p.top->word_valid, 0);
  EXPECT_EQ(p.top->ovr, 0);
  p.configure(kXfrGp | kOneSync, 9, 0, 0);  // not enabled
  p.line(10, 4);
  p.configure(kPortEn | kDir | kXfrGp, 9, 0, 0);  // transmit: not modelled
  p.line(10, 4);
  p.configure(kPortEn | kXfrGp | 0x0010, 9, 0, 0);  // internal syncs
  p.line(10, 4);
  p.configure(kPortEn | kXfrGp | 0x0030, 9, 0, 0);  // no syncs
  p.line(10, 4);
  EXPECT_TRUE(p.words.empty());
  EXPECT_EQ(p.line_ends, 0u);
}

TEST(PpiRx, OneSyncTakesCountPlusOneAfterDelay) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync, 5, 3, 0);
  p.line(16, 4);
  ASSERT_EQ(p.words.size(), 6u);
  for (unsigned k = 0; k < 6; ++k) {
    // 8 bits (DLEN 0): the upper bits of the bus are masked.
    EXPECT_EQ(p.words[k].value, 3 + k) << k;
    EXPECT_FALSE(p.words[k].half);
  }
  // The sample at HREF's first edge is sample 0: word k at clock 4 + 3 + k.
  EXPECT_EQ(p.words[0].cycle, 4u + 3u);
  EXPECT_EQ(p.line_ends, 1u);
  // Every FS1 starts a line.
  p.line(16, 4);
  EXPECT_EQ(p.words.size(), 12u);
}

TEST(PpiRx, DlenSixteenKeepsTheWholeBus) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync | 0x3800, 1, 0, 0);
  p.line(2, 2);
  ASSERT_EQ(p.words.size(), 2u);
  EXPECT_EQ(p.words[0].value, 0xA500);
  p.configure(kPortEn | kXfrGp | kOneSync | 0x0800, 1, 0, 0);  // 10 bits
  p.line(2, 2);
  ASSERT_EQ(p.words.size(), 4u);
  EXPECT_EQ(p.words[2].value, 0x0100);
}

TEST(PpiRx, PackEnMakesWordsLowByteFirst) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync | kPack, 7, 0, 0);
  p.line(8, 3);
  ASSERT_EQ(p.words.size(), 4u);
  for (unsigned k = 0; k < 4; ++k) {
    EXPECT_EQ(p.words[k].value, uint16_t((2 * k + 1) << 8 | 2 * k));
    EXPECT_EQ(p.words[k].cycle, 3u + 2 * k + 1);  // at the second byte's edge
  }
  // An odd count leaves the last byte alone in a half word.
  p.words.clear();
  p.configure(kPortEn | kXfrGp | kOneSync | kPack, 2, 0, 0);
  p.line(8, 3);
  ASSERT_EQ(p.words.size(), 2u);
  EXPECT_TRUE(p.words[1].half);
  EXPECT_EQ(p.words[1].value, 2);
  // Packing needs 8-bit data: with DLEN 10 bits every sample is a word.
  p.words.clear();
  p.configure(kPortEn | kXfrGp | kOneSync | kPack | 0x0800, 3, 0, 0);
  p.line(8, 3);
  EXPECT_EQ(p.words.size(), 4u);
}

TEST(PpiRx, SkipEnDropsOddOrEvenSamples) {
  for (const bool even : {false, true}) {
    Ppi p;
    p.configure(kPortEn | kXfrGp | kOneSync | kSkip | (even ? kSkipEven : 0), 7, 1, 0);
    p.line(12, 2);
    ASSERT_EQ(p.words.size(), 4u);
    for (unsigned k = 0; k < 4; ++k) {
      // Taken sample j is byte 1 + j; SKIP_EO = 0 keeps j = 0, 2, 4, 6.
      EXPECT_EQ(p.words[k].value, 1 + 2 * k + (even ? 1 : 0)) << even << " " << k;
    }
  }
  // Skipping with packing: the kept bytes pair up.
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync | kSkip | kPack, 7, 0, 0);
  p.line(8, 2);
  ASSERT_EQ(p.words.size(), 2u);
  EXPECT_EQ(p.words[0].value, 0x0200);
  EXPECT_EQ(p.words[1].value, 0x0604);
}

TEST(PpiRx, TwoSyncsWaitForAFrameAndTakePpiFrameLines) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kTwoSyncs | kPack, 3, 0, 2);
  p.line(4, 2);  // before any frame start: ignored
  EXPECT_TRUE(p.words.empty());
  p.vsync_pulse(5);
  EXPECT_EQ(p.frame_starts, 1u);
  p.line(4, 2);
  p.line(4, 2);
  p.line(4, 2);  // beyond PPI_FRAME: not taken
  EXPECT_EQ(p.words.size(), 4u);
  EXPECT_EQ(p.ft_err, 0u);
  // The next frame start notices 3 lines where PPI_FRAME says 2.
  p.vsync_pulse(5);
  EXPECT_EQ(p.ft_err, 1u);
  p.line(4, 2);
  p.line(4, 2);
  p.vsync_pulse(5);
  EXPECT_EQ(p.ft_err, 1u);
  EXPECT_EQ(p.words.size(), 8u);
  // Disabling forgets the frame: enabled again it waits for FS2.
  p.configure(kXfrGp | kTwoSyncs | kPack, 3, 0, 2);
  p.clock(0, 0, 0);
  p.configure(kPortEn | kXfrGp | kTwoSyncs | kPack, 3, 0, 2);
  p.line(4, 2);
  EXPECT_EQ(p.words.size(), 8u);
}

TEST(PpiRx, PolsTakesActiveLowSyncs) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kTwoSyncs | kPols, 1, 0, 1);
  p.vsync_pulse(3, true);
  p.line(2, 2, true);
  ASSERT_EQ(p.words.size(), 2u);
  EXPECT_EQ(p.words[0].value, 0x00);
  // Active-high syncs with POLS: the line starts where HREF ends (the
  // blanking is sampled), the frame where VSYNC ends.
  Ppi q;
  q.configure(kPortEn | kXfrGp | kTwoSyncs | kPols, 1, 0, 1);
  q.vsync_pulse(3);
  EXPECT_EQ(q.frame_starts, 1u);  // at VSYNC's falling edge
  q.line(2, 2);
  ASSERT_EQ(q.words.size(), 2u);
  EXPECT_EQ(q.words[0].value, 0);  // blanking after HREF
  EXPECT_EQ(q.words[0].cycle, 3u + 4u + 2u + 2u);
}

TEST(PpiRx, PolcSamplesOnTheFallingEdge) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync | kPolc, 3, 0, 0);
  p.line(6, 2);
  ASSERT_EQ(p.words.size(), 4u);
  EXPECT_EQ(p.words[0].value, 0);
  EXPECT_EQ(p.words[3].value, 3);
}

TEST(PpiRx, BackPressureOverrunsAndLosesWords) {
  Ppi p;
  p.configure(kPortEn | kXfrGp | kOneSync | kPack, 7, 0, 0);
  p.top->fifo_ready = 0;
  p.line(8, 2);
  EXPECT_TRUE(p.words.empty());
  EXPECT_EQ(p.ovr, 4u);
  p.top->fifo_ready = 1;
  p.line(8, 2);
  EXPECT_EQ(p.words.size(), 4u);
  EXPECT_EQ(p.ovr, 4u);
}

TEST(PpiRx, WholeVgaFrameAsTheCaptureExampleSetsItUp) {
  // PPI_RX_EXT_FS23 | PACK_EN, PPI_COUNT 1279, PPI_FRAME 480 (firmware
  // runtime ppi_capture_frame for 640 x 480).
  Ppi p;
  p.configure(kPortEn | kXfrGp | kTwoSyncs | kPack, 1279, 0, 480);
  p.vsync_pulse(3 * 1568);
  for (unsigned l = 0; l < 480; ++l) p.line(1280, 144);
  p.vsync_pulse(3 * 1568);
  EXPECT_EQ(p.words.size(), 480u * 640u);
  EXPECT_EQ(p.line_ends, 480u);
  EXPECT_EQ(p.ft_err, 0u);
  EXPECT_EQ(p.words[639].value, uint16_t(0xFF << 8 | 0xFE));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  orgsim::rtl_test::write_coverage();
  return rc;
}
