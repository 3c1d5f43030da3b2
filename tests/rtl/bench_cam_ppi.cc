// Host cost of the Verilated camera connector alone (docs/rtl.md "Speed"):
// rtl/top/cam_ppi.sv streaming VGA frames into the PPI as camera_bench
// programs it, driven as models/rtl/rtl_camera.cc drives it without a
// waveform (one eval() per master clock, the falling edge told to Verilator's
// edge detection; the picture's bytes on rd_en, the PPI's outputs after the
// edges where it sampled). Prints CPU time per master clock; under
// `valgrind --tool=callgrind` its instruction count is deterministic.
//
// usage: rtl_bench_cam_ppi [FRAMES]   (default 2; 510 x 1568 clocks each)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

#include "Vcam_ppi.h"
#include "Vcam_ppi___024root.h"
#include "verilated.h"

int main(int argc, char** argv) {
  const long frames = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 2;
  if (frames <= 0) {
    std::fprintf(stderr, "rtl_bench_cam_ppi: FRAMES must be a positive number\n");
    return 2;
  }
  constexpr unsigned kWidthBytes = 1280, kHeight = 480;
  std::vector<uint8_t> picture(kWidthBytes * kHeight);
  for (unsigned i = 0; i < picture.size(); ++i) picture[i] = uint8_t(i * 7 + (i >> 9));

  VerilatedContext context;
  auto top = std::make_unique<Vcam_ppi>(&context);
  // OV7670 VGA YUV at its reset window, undivided PCLK (as camera_bench).
  top->reg_clkrc = 0x80;
  top->reg_com3 = 0x00;
  top->reg_com7 = 0x00;
  top->reg_com10 = 0x00;
  top->reg_com14 = 0x00;
  top->reg_dcw = 0x11;
  top->reg_hstart = 0x11;
  top->reg_hstop = 0x61;
  top->reg_href = 0x80;
  top->reg_vstrt = 0x03;
  top->reg_vstop = 0x7B;
  top->reg_vref = 0x00;
  top->line_tp = 784;
  top->frame_lines = 510;
  top->fifo_ready = 1;
  top->ppi_rst = 1;
  top->sensor_rst = 1;
  top->clk = 0;
  top->eval();
  top->clk = 1;
  top->eval();
  top->clk = 0;
  top->eval();
  top->ppi_rst = 0;
  top->sensor_rst = 0;
  // PORT_EN | receive with 2/3 external syncs | PACK_EN, 640 words a line.
  const uint16_t control = 0x0001 | 0x000C | 0x0020 | 0x0080;
  top->ppi_control = control;
  top->ppi_count = 2 * 640 - 1;
  top->ppi_delay = 0;
  top->ppi_frame = kHeight;

  uint64_t words = 0, lines = 0, checksum = 0;
  const uint64_t clocks = uint64_t(frames) * 510 * 1568;
  const std::clock_t t0 = std::clock();
  for (uint64_t c = 0; c < clocks; ++c) {
    top->clk = 1;
    top->eval();
    if (top->ppi_sampled) {
      if (top->word_valid) {
        ++words;
        checksum = checksum * 31 + top->word;
      }
      lines += top->line_end;
    }
    if (top->rd_en) {
      const unsigned line = top->rd_line, col = top->rd_col;
      top->rd_data = (line < kHeight && col < kWidthBytes) ? picture[line * kWidthBytes + col] : 0;
    }
    // As models/rtl/rtl_camera.cc: nothing runs on the falling edge.
    top->clk = 0;
    top->rootp->__Vtrigrprev__TOP__clk = 0;
  }
  const double cpu_s = double(std::clock() - t0) / CLOCKS_PER_SEC;
  top->final();
  std::printf("%llu master clocks, %llu words, %llu lines, checksum %016llx\n",
              static_cast<unsigned long long>(clocks), static_cast<unsigned long long>(words),
              static_cast<unsigned long long>(lines), static_cast<unsigned long long>(checksum));
  std::printf("%.1f ns CPU per master clock (%.2f s per simulated second at 24 MHz)\n",
              cpu_s * 1e9 / double(clocks), cpu_s * 24e6 / double(clocks));
  return 0;
}
