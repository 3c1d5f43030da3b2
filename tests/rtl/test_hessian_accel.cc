// Unit testbench of rtl/accel/hessian_accel.sv: reset, both modes (det and
// trace) over the filter sizes and steps of the SURF octaves, the
// configuration checks, back-pressure on both FIFOs (ARDY held), the ARDY
// time-out, abort, the interrupt, and a whole 320 x 240 frame. Every
// sample is compared with vision's osv_surf_fixed_hessian (the C the
// firmware runs). The bus is driven as the EBIU does: address and data
// first, then the strobe, held until ARDY, released, and the next access
// only after ARDY has fallen; the accelerator's clock is the only clock
// here (the strobe is asynchronous to it).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "Vhessian_accel.h"
#include "rtl_bench.h"

#define ORGSIM_ACCEL_HOST 1
#include "orgsim/rt/accel.h"
#include "orgsim/vision/surf.h"

namespace {

using orgsim::rtl_test::context;

constexpr unsigned kTimeout = 1024;  // the block's ARDY_TIMEOUT

struct Accel {
  std::unique_ptr<Vhessian_accel> top{new Vhessian_accel(&context())};
  uint64_t cycle = 0;
  unsigned last_wait = 0, max_wait = 0;

  Accel() {
    top->clk = 0;
    top->bus_cs = 0;
    top->eval();
    top->rst = 1;
    clock();
    clock();
    top->rst = 0;
    clock();
  }
  ~Accel() { top->final(); }
  void clock() {
    top->clk = 1;
    top->eval();
    top->clk = 0;
    top->eval();
    ++cycle;
  }
  // One bus access; returns the read data. last_wait: clocks until ARDY.
  uint16_t access(bool write, uint32_t offset, uint16_t data = 0) {
    top->bus_we = write;
    top->bus_addr = (offset >> 1) & 15;
    top->bus_wdata = data;
    top->eval();
    top->bus_cs = 1;
    unsigned n = 0;
    while (!top->bus_ardy) {
      clock();
      if (++n > kTimeout + 16) {
        ADD_FAILURE() << "no ARDY at offset " << offset;
        break;
      }
    }
    const uint16_t r = top->bus_rdata;
    last_wait = n;
    if (n > max_wait) max_wait = n;
    top->bus_cs = 0;
    top->eval();
    for (unsigned k = 0; top->bus_ardy && k < 16; ++k) clock();
    EXPECT_FALSE(top->bus_ardy);
    return r;
  }
  void write(uint32_t offset, uint16_t v) { access(true, offset, v); }
  uint16_t read(uint32_t offset) { return access(false, offset); }
  uint32_t read_sample() {
    const uint32_t lo = read(ACCEL_DATA_OUT);
    return lo | uint32_t(read(ACCEL_DATA_OUT)) << 16;
  }
  bool odd = false;  // rows fed from the byte below (CTRL.ODD)
  void configure(int w, int h, int L, int step_log2, bool trace, bool irq = false) {
    const accel_norm_t n = accel_norm(L);
    write(ACCEL_WIDTH, uint16_t(w));
    write(ACCEL_HEIGHT, uint16_t(h));
    write(ACCEL_LOBE, uint16_t(L / 3));
    write(ACCEL_STEP_LOG2, uint16_t(step_log2));
    write(ACCEL_M_LO, uint16_t(n.m));
    write(ACCEL_M_HI, uint16_t(n.m >> 16));
    write(ACCEL_MXY_LO, uint16_t(n.mxy));
    write(ACCEL_MXY_HI, uint16_t(n.mxy >> 16));
    write(ACCEL_SHIFTS, uint16_t(n.sh | n.shxy << 8));
    write(ACCEL_CTRL, ctrl(trace, irq));
  }
  uint16_t ctrl(bool trace, bool irq) const {
    return uint16_t((trace ? ACCEL_CTRL_TRACE : 0) | (irq ? ACCEL_CTRL_IRQ_EN : 0) |
                    (odd ? ACCEL_CTRL_ODD : 0));
  }
  void start(bool trace, bool irq = false) {
    write(ACCEL_CTRL, uint16_t(ACCEL_CTRL_START | ctrl(trace, irq)));
  }
  // A row as 16-bit words; with `odd` a junk byte before its first pixel.
  void feed_row(const std::vector<uint8_t>& img, int w, int y) {
    const int o = odd ? 1 : 0;
    auto at = [&](int x) -> uint16_t {
      return x < 0 ? 0xA5 : x < w ? img[size_t(y) * w + x] : 0x5A;
    };
    for (int x = -o; x < w; x += 2) write(ACCEL_DATA_IN, uint16_t(at(x) | at(x + 1) << 8));
  }
};

// A test picture with blobs and edges of every contrast (deterministic).
std::vector<uint8_t> picture(int w, int h, uint32_t seed) {
  std::vector<uint8_t> p(size_t(w) * h);
  uint32_t s = seed;
  auto rnd = [&s] {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) p[size_t(y) * w + x] = uint8_t((x * 3 + y * 5) & 0x3F);
  for (int k = 0; k < 40; ++k) {
    const int cx = int(rnd() % unsigned(w)), cy = int(rnd() % unsigned(h));
    const int rad = 2 + int(rnd() % 12);
    const uint8_t v = uint8_t(rnd());
    for (int y = cy - rad; y <= cy + rad; ++y)
      for (int x = cx - rad; x <= cx + rad; ++x)
        if (x >= 0 && y >= 0 && x < w && y < h &&
            (x - cx) * (x - cx) + (y - cy) * (y - cy) <= rad * rad)
          p[size_t(y) * w + x] = v;
  }
  for (int k = 0; k < w * h / 50; ++k) p[rnd() % p.size()] = uint8_t(rnd());
  return p;
}

struct Expected {
  int i0, i1, j0, j1;
  std::vector<int32_t> values;  // row-major over the samples
};

void range(int n, int step, int L, int* lo, int* hi) {
  const int r = (L - 1) / 2;
  *lo = (r + step - 1) / step;
  *hi = n - 1 - r >= 0 ? (n - 1 - r) / step : -1;
}

Expected reference(const std::vector<uint8_t>& img, int w, int h, int L, int step, bool trace) {
  std::vector<uint32_t> iid(size_t(w + 1) * (h + 1));
  osv_u8 src = osv_u8_view(const_cast<uint8_t*>(img.data()), w, h, w);
  osv_u32 ii = osv_u32_view(iid.data(), w + 1, h + 1, w + 1);
  EXPECT_EQ(osv_surf_integral(&src, &ii), OSV_OK);
  Expected e;
  range(h, step, L, &e.i0, &e.i1);
  range(w, step, L, &e.j0, &e.j1);
  for (int i = e.i0; i <= e.i1; ++i)
    for (int j = e.j0; j <= e.j1; ++j) {
      int32_t det = 0, tr = 0;
      EXPECT_EQ(osv_surf_fixed_hessian(&ii, j * step, i * step, L, &det, &tr), OSV_OK);
      e.values.push_back(trace ? tr : det);
    }
  return e;
}

// A layer job as the firmware driver runs it: the image rows up to the
// first sample row's last filter row, then per sample row its outputs
// (read_gap idle clocks before each read: a slow drain), then the next
// sample row's input rows.
std::vector<int32_t> run_layer(Accel& a, const std::vector<uint8_t>& img, int w, int h, int L,
                               int step_log2, bool trace, unsigned read_gap = 0) {
  const int step = 1 << step_log2, r = (L - 1) / 2;
  a.configure(w, h, L, step_log2, trace);
  a.start(trace);
  const int nx = a.read(ACCEL_SAMPLES_X), ny = a.read(ACCEL_SAMPLES_Y);
  int i0 = 0, i1 = 0;
  range(h, step, L, &i0, &i1);
  std::vector<int32_t> out;
  int fed = 0;
  for (int i = 0; i < ny; ++i) {
    const int need = (i0 + i) * step + r + 1;  // pixel rows
    while (fed < need) a.feed_row(img, w, fed++);
    for (int j = 0; j < nx; ++j) {
      for (unsigned k = 0; k < read_gap; ++k) a.clock();
      out.push_back(int32_t(a.read_sample()));
    }
  }
  for (int k = 0; k < 8; ++k) a.clock();
  return out;
}

TEST(HessianAccel, Reset) {
  Accel a;
  EXPECT_EQ(a.read(ACCEL_ID), ACCEL_ID_VALUE);
  EXPECT_EQ(a.read(ACCEL_STATUS), 0);
  EXPECT_EQ(a.read(ACCEL_CTRL), 0);
  EXPECT_EQ(a.read(ACCEL_WIDTH), 0);
  EXPECT_EQ(a.read(ACCEL_SHIFTS), 0);
  EXPECT_EQ(a.top->irq, 0);
  EXPECT_EQ(a.top->quiet, 1);
  // Decoded modulo 32 bytes.
  EXPECT_EQ(a.read(0x20 + ACCEL_ID), ACCEL_ID_VALUE);
  // Registers read back.
  a.configure(33, 17, 15, 1, true, true);
  EXPECT_EQ(a.read(ACCEL_WIDTH), 33);
  EXPECT_EQ(a.read(ACCEL_HEIGHT), 17);
  EXPECT_EQ(a.read(ACCEL_LOBE), 5);
  EXPECT_EQ(a.read(ACCEL_STEP_LOG2), 1);
  const accel_norm_t n = accel_norm(15);
  EXPECT_EQ(a.read(ACCEL_M_LO) | uint32_t(a.read(ACCEL_M_HI)) << 16, n.m);
  EXPECT_EQ(a.read(ACCEL_MXY_LO) | uint32_t(a.read(ACCEL_MXY_HI)) << 16, n.mxy);
  EXPECT_EQ(a.read(ACCEL_SHIFTS), n.sh | n.shxy << 8);
  EXPECT_EQ(a.read(ACCEL_CTRL), ACCEL_CTRL_TRACE | ACCEL_CTRL_IRQ_EN);
  // 33 - 1 - 7 = 25 -> samples x 4..12 (step 2), y: 16 - 7 = 9 -> 4..4.
  EXPECT_EQ(a.read(ACCEL_SAMPLES_X), 9);
  EXPECT_EQ(a.read(ACCEL_SAMPLES_Y), 1);
}

struct LayerCase {
  int w, h, L, step_log2;
};

class HessianLayer : public ::testing::TestWithParam<LayerCase> {};

TEST_P(HessianLayer, BitExactDetAndTrace) {
  const LayerCase c = GetParam();
  const std::vector<uint8_t> img = picture(c.w, c.h, uint32_t(c.L * 131 + c.w));
  Accel a;
  for (bool trace : {false, true}) {
    const Expected e = reference(img, c.w, c.h, c.L, 1 << c.step_log2, trace);
    const std::vector<int32_t> got = run_layer(a, img, c.w, c.h, c.L, c.step_log2, trace);
    ASSERT_EQ(got.size(), e.values.size());
    size_t bad = 0;
    for (size_t k = 0; k < got.size(); ++k) bad += got[k] != e.values[k];
    EXPECT_EQ(bad, 0u) << "L " << c.L << " step " << (1 << c.step_log2) << " trace " << trace;
    uint16_t st = a.read(ACCEL_STATUS);
    EXPECT_EQ(st, ACCEL_STATUS_DONE);
    a.write(ACCEL_STATUS, ACCEL_STATUS_DONE);
    EXPECT_EQ(a.read(ACCEL_STATUS), 0);
  }
}

// The SURF octaves' filter sizes the block takes (L <= 51) with their
// steps, odd widths, the smallest image a filter fits, one that it does not.
INSTANTIATE_TEST_SUITE_P(Octaves, HessianLayer,
                         ::testing::Values(LayerCase{48, 40, 9, 0}, LayerCase{47, 33, 15, 0},
                                           LayerCase{64, 48, 21, 0}, LayerCase{61, 50, 27, 0},
                                           LayerCase{64, 48, 15, 1}, LayerCase{70, 60, 27, 1},
                                           LayerCase{90, 64, 39, 1}, LayerCase{100, 70, 51, 1},
                                           LayerCase{100, 66, 27, 2}, LayerCase{120, 80, 51, 2},
                                           LayerCase{130, 60, 51, 3}, LayerCase{9, 9, 9, 0},
                                           LayerCase{20, 8, 9, 0}));

TEST(HessianAccel, OddStartRows) {
  // CTRL.ODD: each row's first pixel in the high byte of its first word
  // (an odd-aligned window fed from the byte below), odd and even widths.
  for (int w : {41, 48}) {
    const int h = 33, L = 15;
    const std::vector<uint8_t> img = picture(w, h, 21);
    Accel a;
    a.odd = true;
    for (bool trace : {false, true}) {
      const Expected e = reference(img, w, h, L, 1, trace);
      EXPECT_EQ(run_layer(a, img, w, h, L, 0, trace), e.values) << w << " " << trace;
      EXPECT_EQ(a.read(ACCEL_CTRL) & ACCEL_CTRL_ODD, ACCEL_CTRL_ODD);
      a.write(ACCEL_STATUS, ACCEL_STATUS_DONE);
    }
  }
}

TEST(HessianAccel, BackPressureSlowDrain) {
  // The output is read slowly: the pipeline stalls on the full output FIFO
  // (reads then find data at once), results unchanged.
  const int w = 40, h = 30, L = 9;
  const std::vector<uint8_t> img = picture(w, h, 7);
  const Expected e = reference(img, w, h, L, 1, false);
  Accel a;
  const std::vector<int32_t> got = run_layer(a, img, w, h, L, 0, false, 40);
  EXPECT_EQ(got, e.values);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_DONE);
}

TEST(HessianAccel, BackPressureFullInputHoldsArdy) {
  // All of a sample row's input and the next rows' before any output is
  // read: once the line buffer may not take a row, the input FIFO fills
  // and a write is held (ARDY low) until a read makes room... which here
  // never comes: the write completes after the time-out with ERR_WRITE.
  const int w = 64, h = 80, L = 51;
  const std::vector<uint8_t> img = picture(w, h, 9);
  Accel a;
  a.configure(w, h, L, 0, false, true);
  a.start(false, true);
  unsigned held = 0;
  bool dropped = false;
  for (int y = 0; y < h && !dropped; ++y) {
    for (int x = 0; x < w && !dropped; x += 2) {
      a.write(ACCEL_DATA_IN, uint16_t(img[size_t(y) * w + x] | img[size_t(y) * w + x + 1] << 8));
      if (a.last_wait > 8) ++held;
      dropped = a.last_wait >= kTimeout;
    }
  }
  EXPECT_TRUE(dropped);
  EXPECT_GT(held, 0u);
  EXPECT_EQ(a.read(ACCEL_STATUS) & ACCEL_STATUS_ERR_WRITE, ACCEL_STATUS_ERR_WRITE);
  EXPECT_EQ(a.top->irq, 1);
  a.write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
  a.write(ACCEL_STATUS, ACCEL_STATUS_ERRORS | ACCEL_STATUS_DONE);
  EXPECT_EQ(a.read(ACCEL_STATUS), 0);
  EXPECT_EQ(a.top->irq, 0);
  // Works again after the abort.
  const Expected e = reference(img, w, h, 15, 1, false);
  EXPECT_EQ(run_layer(a, img, w, h, 15, 0, false), e.values);
}

TEST(HessianAccel, ReadWaitsForTheDatapath) {
  // A read right after a sample row's last input row waits (ARDY) for the
  // pipeline, far less than the time-out; reading beyond the samples while
  // busy times out with ERR_READ and 0.
  const int w = 40, h = 20, L = 9;
  const std::vector<uint8_t> img = picture(w, h, 3);
  const Expected e = reference(img, w, h, L, 1, false);
  Accel a;
  a.configure(w, h, L, 0, false, true);
  a.start(false, true);
  for (int y = 0; y < 9; ++y) a.feed_row(img, w, y);
  EXPECT_EQ(int32_t(a.read_sample()), e.values[0]);
  EXPECT_GT(a.max_wait, 10u);
  EXPECT_LT(a.max_wait, 200u);
  for (int j = 1; j < 32; ++j) EXPECT_EQ(int32_t(a.read_sample()), e.values[size_t(j)]);
  EXPECT_EQ(a.read(ACCEL_DATA_OUT), 0);
  EXPECT_GE(a.last_wait, kTimeout);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_BUSY | ACCEL_STATUS_ERR_READ);
  EXPECT_EQ(a.top->irq, 1);
  a.write(ACCEL_CTRL, ACCEL_CTRL_ABORT);
  EXPECT_EQ(a.read(ACCEL_STATUS) & ACCEL_STATUS_BUSY, 0);
}

TEST(HessianAccel, ConfigurationErrorsAndIdleAccesses) {
  Accel a;
  struct Bad {
    int w, h, L;
  };
  for (Bad b : {Bad{321, 20, 9}, Bad{1, 20, 9}, Bad{40, 1, 9}, Bad{40, 40, 57}, Bad{40, 40, 6},
                Bad{40, 40, 12}}) {
    a.configure(b.w, b.h, b.L >= 9 ? b.L : 9, 0, false, true);
    a.write(ACCEL_LOBE, uint16_t(b.L / 3));
    a.start(false, true);
    EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_ERR_CFG) << b.w << "x" << b.h << " L " << b.L;
    EXPECT_EQ(a.top->irq, 1);
    a.write(ACCEL_STATUS, ACCEL_STATUS_ERR_CFG);
    EXPECT_EQ(a.top->irq, 0);
  }
  // A zero shift is refused too.
  a.configure(40, 40, 9, 0, false, false);
  a.write(ACCEL_SHIFTS, 0);
  a.start(false);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_ERR_CFG);
  EXPECT_EQ(a.top->irq, 0);  // IRQ_EN off
  a.write(ACCEL_STATUS, ACCEL_STATUS_ERRORS);
  // Data accesses while idle: dropped / 0, without waiting.
  a.write(ACCEL_DATA_IN, 0x1234);
  EXPECT_LT(a.last_wait, 8u);
  EXPECT_EQ(a.read(ACCEL_DATA_OUT), 0);
  EXPECT_LT(a.last_wait, 8u);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_ERR_WRITE | ACCEL_STATUS_ERR_READ);
  // No samples (the filter does not fit): done at once.
  a.write(ACCEL_STATUS, ACCEL_STATUS_ERRORS);
  a.configure(20, 8, 15, 0, false, true);
  a.start(false, true);
  a.clock();
  a.clock();
  EXPECT_EQ(a.read(ACCEL_SAMPLES_Y), 0);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_DONE);
  EXPECT_EQ(a.top->irq, 1);
}

TEST(HessianAccel, InterruptAtTheLastSample) {
  const int w = 24, h = 16, L = 9;
  const std::vector<uint8_t> img = picture(w, h, 5);
  Accel a;
  a.configure(w, h, L, 0, false, true);
  a.start(false, true);
  const int nx = a.read(ACCEL_SAMPLES_X), ny = a.read(ACCEL_SAMPLES_Y);
  for (int y = 0; y < h; ++y) a.feed_row(img, w, y);
  for (int k = 0; k < nx * ny - 1; ++k) a.read_sample();
  EXPECT_EQ(a.top->irq, 0);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_BUSY);
  a.read(ACCEL_DATA_OUT);
  EXPECT_EQ(a.top->irq, 0);
  a.read(ACCEL_DATA_OUT);
  for (int k = 0; k < 4; ++k) a.clock();
  EXPECT_EQ(a.top->irq, 1);
  EXPECT_EQ(a.top->quiet, 1);
  EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_DONE);
}

TEST(HessianAccel, FullFrame) {
  // 320 x 240, the widest frame the block takes, L = 9 and L = 51.
  const int w = 320, h = 240;
  const std::vector<uint8_t> img = picture(w, h, 11);
  Accel a;
  for (int L : {9, 51}) {
    const Expected e = reference(img, w, h, L, L == 9 ? 1 : 2, false);
    const std::vector<int32_t> got = run_layer(a, img, w, h, L, L == 9 ? 0 : 1, false);
    ASSERT_EQ(got.size(), e.values.size());
    EXPECT_TRUE(got == e.values) << "L " << L;
    EXPECT_EQ(a.read(ACCEL_STATUS), ACCEL_STATUS_DONE);
    a.write(ACCEL_STATUS, ACCEL_STATUS_DONE);
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  orgsim::rtl_test::write_coverage();
  return rc;
}
