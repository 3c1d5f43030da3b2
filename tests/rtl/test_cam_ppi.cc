// Unit testbench of rtl/top/cam_ppi.sv: the OV7670 output side on the PPI
// receive front end, a whole frame per output size and sync polarity, the
// words as the capture example's DMA would store them.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "Vcam_ppi.h"
#include "rtl_bench.h"

namespace {

using orgsim::rtl_test::context;

uint8_t pattern(unsigned line, unsigned col) { return uint8_t(line * 5 + col * 11 + 3); }

struct Case {
  uint8_t com7, com3, dcw, com10;
  unsigned width, height;
  uint16_t pols;
  // PCLK divided by the CLKRC prescaler (which stretches the frame by
  // `prescaler` master clocks per pixel clock) or by COM14, the PPI sampling
  // on PCLK's falling edge.
  uint8_t clkrc = 0x80, com14 = 0x00;
  unsigned prescaler = 1;
  uint16_t polc = 0;
};

struct Connector {
  std::unique_ptr<Vcam_ppi> top{new Vcam_ppi(&context())};
  std::vector<uint16_t> words;
  std::vector<bool> halves;
  unsigned ft_err = 0, ovr = 0;

  explicit Connector(const Case& c) {
    top->reg_clkrc = c.clkrc;
    top->reg_com3 = c.com3;
    top->reg_com7 = c.com7;
    top->reg_com10 = c.com10;
    top->reg_com14 = c.com14;
    top->reg_dcw = c.dcw;
    top->reg_hstart = 0x11;
    top->reg_hstop = 0x61;
    top->reg_href = 0x80;
    top->reg_vstrt = 0x03;
    top->reg_vstop = 0x7B;
    top->reg_vref = 0;
    top->line_tp = 784;
    top->frame_lines = 510;
    top->fifo_ready = 1;
    // Verilator's first evaluation sets up the edge detection: no edge yet.
    top->clk = 0;
    top->eval();
    top->ppi_rst = 1;
    top->sensor_rst = 1;
    clock();
    top->ppi_rst = 0;
    top->sensor_rst = 0;
  }
  ~Connector() { top->final(); }
  void clock() {
    top->clk = 1;
    top->eval();
    if (top->rd_en) top->rd_data = pattern(top->rd_line, top->rd_col);
    top->clk = 0;
    top->eval();
    // The PPI's outputs hold until its next sample (every master clock
    // undivided, every byte's PCLK edge divided).
    if (!top->ppi_sampled) return;
    if (top->word_valid) {
      words.push_back(top->word);
      halves.push_back(top->word_half);
    }
    ft_err += top->ft_err;
    ovr += top->ovr;
  }
};

class CamPpi : public testing::TestWithParam<Case> {};

TEST_P(CamPpi, FramesArriveWordForWord) {
  const Case c = GetParam();
  Connector k(c);
  // PPI_RX_EXT_FS23 | PACK_EN | POLS as the capture example programs it.
  k.top->ppi_control = uint16_t(0x0001 | 0x000C | 0x0020 | 0x0080 | c.pols | c.polc);
  k.top->ppi_count = uint16_t(2 * c.width - 1);
  k.top->ppi_delay = 0;
  k.top->ppi_frame = uint16_t(c.height);
  // The first frame start syncs the PPI; two frames follow.
  for (uint64_t n = 0; n < 3ull * 510 * 1568 * c.prescaler; ++n) k.clock();
  ASSERT_EQ(k.words.size(), 3ull * c.width * c.height);
  for (unsigned f = 0; f < 3; ++f) {
    for (unsigned l = 0; l < c.height; ++l) {
      for (unsigned x = 0; x < c.width; ++x) {
        const uint16_t w = k.words[(size_t(f) * c.height + l) * c.width + x];
        ASSERT_EQ(w, uint16_t(pattern(l, 2 * x + 1) << 8 | pattern(l, 2 * x)))
            << "frame " << f << " line " << l << " pixel " << x;
      }
    }
  }
  EXPECT_EQ(k.ft_err, 0u);
  EXPECT_EQ(k.ovr, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    SizesAndPolarities, CamPpi,
    testing::Values(Case{0x00, 0x00, 0x11, 0x00, 640, 480, 0},
                    Case{0x10, 0x00, 0x11, 0x00, 320, 240, 0},
                    Case{0x00, 0x04, 0x22, 0x00, 160, 120, 0},
                    Case{0x00, 0x00, 0x11, 0x0A, 640, 480, 0x8000},
                    Case{0x10, 0x00, 0x11, 0x0A, 320, 240, 0x8000},
                    Case{0x00, 0x04, 0x22, 0x0A, 160, 120, 0x8000},
                    // PCLK reversed: the PPI samples at
                    // the master clock's rising edge.
                    Case{0x10, 0x00, 0x11, 0x10, 320, 240, 0},
                    Case{0x00, 0x04, 0x22, 0x10, 160, 120, 0, 0x80, 0x00, 1, 0x4000},
                    // Divided PCLK, both sample edges.
                    Case{0x00, 0x04, 0x22, 0x00, 160, 120, 0, 0x01, 0x00, 2},
                    Case{0x00, 0x04, 0x22, 0x00, 160, 120, 0, 0x80, 0x19, 1, 0x4000},
                    Case{0x00, 0x04, 0x22, 0x0A, 160, 120, 0x8000, 0x02, 0x00, 3, 0x4000}));

// An odd PPI_COUNT with PACK_EN: each line's last byte goes alone, in the low
// byte of a half word.
TEST(CamPpiOdd, LastByteOfAnOddCountGoesAlone) {
  const Case c{0x00, 0x04, 0x22, 0x00, 160, 120, 0};
  Connector k(c);
  k.top->ppi_control = uint16_t(0x0001 | 0x000C | 0x0020 | 0x0080);
  k.top->ppi_count = uint16_t(2 * c.width - 2);  // 319 samples a line
  k.top->ppi_delay = 0;
  k.top->ppi_frame = uint16_t(c.height);
  for (uint64_t n = 0; n < 2ull * 510 * 1568; ++n) k.clock();
  ASSERT_EQ(k.words.size(), 2ull * c.width * c.height);
  for (unsigned f = 0; f < 2; ++f) {
    for (unsigned l = 0; l < c.height; ++l) {
      for (unsigned x = 0; x < c.width; ++x) {
        const size_t i = (size_t(f) * c.height + l) * c.width + x;
        if (x + 1 < c.width) {
          ASSERT_FALSE(k.halves[i]);
          ASSERT_EQ(k.words[i], uint16_t(pattern(l, 2 * x + 1) << 8 | pattern(l, 2 * x)));
        } else {
          ASSERT_TRUE(k.halves[i]) << "line " << l;
          ASSERT_EQ(k.words[i], uint16_t(pattern(l, 2 * x))) << "line " << l;
        }
      }
    }
  }
  EXPECT_EQ(k.ovr, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  orgsim::rtl_test::write_coverage();
  return rc;
}
