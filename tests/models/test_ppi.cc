// PPI receive with the OV7670 on its pins and a fake DMA channel 0: one
// QVGA YUYV frame in the SRV-1's mode (2/3 external frame syncs, PACK_EN,
// 8 bits, PPI_COUNT = 2 x 320 - 1, PPI_FRAME = 240) captured with bytes
// identical to the sensor's conversion and its last byte at the PCLK edge
// the frame timing gives; then OVR when DMA has no room, FT_ERR on a
// PPI_FRAME mismatch, the error interrupt, PPI_DELAY with one frame sync,
// SKIP_EN and ITU-656 active video.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cmath>
#include <systemc>
#include <tlm>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/models/camera/ov_sensor.h"
#include "orgsim/models/ppi/ppi.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

struct Mmr : sc_module {
  tlm_utils::simple_initiator_socket<Mmr> socket{"socket"};
  explicit Mmr(sc_module_name n) : sc_module(n) {}
  uint32_t access(bool write, uint32_t addr, uint32_t value) {
    tlm::tlm_generic_payload tx;
    tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    tx.set_address(addr);
    tx.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    tx.set_data_length(2);
    tx.set_streaming_width(2);
    sc_time delay = SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    EXPECT_EQ(tx.get_response_status(), tlm::TLM_OK_RESPONSE) << std::hex << addr;
    return value & 0xFFFF;
  }
  void w(uint32_t addr, uint32_t v) { access(true, addr, v); }
  uint32_t r(uint32_t addr) { return access(false, addr, 0); }
};

// Channel 0 stand-in: takes bytes until its buffer is full (a FLOW=stop
// work unit), notes when the last one arrived.
struct FakeDma : DmaRxPort {
  std::vector<uint8_t> mem;
  size_t capacity = 0;
  sc_time last_at;
  uint32_t dma_receive(const uint8_t* data, uint32_t len, const sc_time& at) override {
    const uint32_t n = uint32_t(std::min<size_t>(len, capacity - mem.size()));
    mem.insert(mem.end(), data, data + n);
    if (n) last_at = at;
    return n;
  }
  void arm(size_t bytes) {
    mem.clear();
    capacity = bytes;
  }
  bool full() const { return mem.size() == capacity; }
};

struct Level : IrqSink {
  bool level = false;
  void set_irq(unsigned, unsigned, bool l) override { level = l; }
};

// A picture with a different colour in every pixel, 640x480.
struct Pattern : FrameSource {
  bool next_frame(uint64_t index, const sc_time&, Image& out) override {
    out.width = 640;
    out.height = 480;
    out.rgb.resize(640 * 480 * 3);
    for (uint32_t y = 0; y < 480; ++y) {
      for (uint32_t x = 0; x < 640; ++x) {
        uint8_t* p = &out.rgb[(y * 640 + x) * 3];
        p[0] = uint8_t(x + y), p[1] = uint8_t(x * 3), p[2] = uint8_t(y * 2 + index);
      }
    }
    out.id = index;
    return true;
  }
  std::string describe() const override { return "pattern"; }
};

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  Mmr mmr{"mmr"};
  Ppi ppi;
  Ov7670 camera;
  FakeDma dma;
  Level err;
  bool done = false;

  explicit Bench(sc_module_name n)
      : sc_module(n), ppi("ppi", clocks), camera("camera", std::make_unique<Pattern>()) {
    clocks.set(25e6, 500e6, 100e6);
    mmr.socket.bind(ppi.socket);
    camera.connect(&ppi);
    ppi.set_dma(&dma);
    ppi.error_irq.connect(&err, IRQ_PERIPHERAL_ERROR);
    SC_THREAD(run);
  }

  static sc_time pclks(double n, double hz) {
    return sc_time(double(std::llround(n * 1e12 / hz)), SC_PS);
  }
  void wait_full() {
    while (!dma.full()) wait(100, SC_US);
  }
  // The next VSYNC start after now.
  sc_time next_vsync(const sc_time& t) {
    const sc_time period(33320, SC_US);
    return period * std::ceil(t / period);
  }

  void run() {
    // QVGA YUYV (Linux/implementation-guide settings).
    for (auto [a, v] : {std::pair<uint8_t, uint8_t>{0x0C, 0x04},
                        {0x3E, 0x19},
                        {0x72, 0x11},
                        {0x3A, 0x04},
                        {0x3D, 0xC0}}) {
      camera.write_register(a, v);
    }
    wait(40, SC_MS);  // the mode is in effect from the frame at 33.32 ms on
    const uint32_t ctl_srv1 = PPI_PACK_EN | (2 << PPI_PORT_CFG_SHIFT) | (3 << PPI_XFR_TYPE_SHIFT);
    mmr.w(PPI_COUNT, 2 * 320 - 1);
    mmr.w(PPI_DELAY, 0);
    mmr.w(PPI_FRAME, 240);
    dma.arm(320 * 240 * 2);
    EXPECT_EQ(mmr.r(PPI_CONTROL), 0u);
    mmr.w(PPI_CONTROL, ctl_srv1 | PPI_PORT_EN);
    EXPECT_EQ(mmr.r(PPI_CONTROL), ctl_srv1 | PPI_PORT_EN);
    // Mid-frame: the capture starts with the next frame (VSYNC).
    const sc_time frame_start = next_vsync(sc_time_stamp());
    EXPECT_EQ(frame_start, sc_time(66640, SC_US));
    wait_full();
    const uint64_t index = 2;  // frames at 0, 33.32, 66.64 ms
    EXPECT_EQ(camera.last_converted_frame(), index);
    const std::vector<uint8_t> want = camera.render(index, frame_start, camera.mode());
    ASSERT_EQ(dma.mem.size(), want.size());
    EXPECT_TRUE(dma.mem == want) << "captured bytes differ from the sensor's conversion";
    // Independent check of the conversion's first pair (YUYV, BT.601 full).
    {
      Image pic;
      Pattern().next_frame(index, frame_start, pic);
      const Image small = scale_image(pic, 320, 240);
      const uint8_t* p = small.rgb.data();
      EXPECT_EQ(dma.mem[0], uint8_t((19595 * p[0] + 38470 * p[1] + 7471 * p[2] + 32768) >> 16));
    }
    // Last byte: line 239 at sensor line 20 + 2 x 239, byte 639 at
    // PCLK 12 MHz (COM14 0x19 halves the 24 MHz pixel clock).
    const sc_time expected = frame_start + pclks(498 * 1568, 24e6) + pclks(639, 12e6);
    const sc_time pclk = pclks(1, 12e6);
    EXPECT_LE(dma.last_at, expected + pclk);
    EXPECT_GE(dma.last_at + pclk, expected);
    EXPECT_EQ(dma.last_at, expected);
    EXPECT_EQ(ppi.lines_captured(), 240u);
    EXPECT_EQ(mmr.r(PPI_STATUS), 0u);
    EXPECT_FALSE(err.level);

    // The DMA work unit is done; the next frame's data overflows: OVR and
    // the peripheral error interrupt, cleared by writing 1.
    const sc_time next = next_vsync(sc_time_stamp());
    wait(next + pclks(21 * 1568, 24e6) - sc_time_stamp());
    EXPECT_EQ(mmr.r(PPI_STATUS) & PPI_OVR, PPI_OVR);
    EXPECT_TRUE(err.level);
    mmr.w(PPI_STATUS, PPI_OVR);
    EXPECT_EQ(mmr.r(PPI_STATUS), 0u);
    EXPECT_FALSE(err.level);
    mmr.w(PPI_CONTROL, ctl_srv1);  // disable

    // PPI_FRAME 200 against 240 lines: FT_ERR at the frame start after a
    // complete frame.
    mmr.w(PPI_FRAME, 200);
    dma.arm(100 * 1024 * 1024);
    mmr.w(PPI_CONTROL, ctl_srv1 | PPI_PORT_EN);
    const sc_time s1 = next_vsync(sc_time_stamp());
    wait(s1 + sc_time(34, SC_MS) - sc_time_stamp());  // one full frame, into the next
    EXPECT_EQ(mmr.r(PPI_STATUS) & PPI_FT_ERR, PPI_FT_ERR);
    EXPECT_TRUE(err.level);
    EXPECT_EQ(dma.mem.size(), 200u * 640);  // lines beyond PPI_FRAME are not taken
    mmr.w(PPI_STATUS, 0xFFFF);
    mmr.w(PPI_CONTROL, ctl_srv1);

    // One external frame sync: each HREF starts PPI_COUNT + 1 samples after
    // PPI_DELAY; with SKIP_EN (SKIP_EO = 0) only the even samples (Y of
    // YUYV) are kept, one per 16-bit word without PACK_EN.
    mmr.w(PPI_DELAY, 4);
    mmr.w(PPI_COUNT, 9);
    dma.arm(5 * 2);
    const uint32_t ctl_one = PPI_SKIP_EN | (0 << PPI_PORT_CFG_SHIFT) | (3 << PPI_XFR_TYPE_SHIFT);
    mmr.w(PPI_CONTROL, ctl_one | PPI_PORT_EN);
    wait_full();
    {
      const uint64_t f = camera.last_converted_frame();
      const std::vector<uint8_t> frame = camera.render(f, SC_ZERO_TIME, camera.mode());
      // The first HREF after enabling, whichever line of the frame it was.
      bool match = false;
      for (uint32_t k = 0; k < 240 && !match; ++k) {
        const uint8_t* l = frame.data() + k * 640;
        match = dma.mem == std::vector<uint8_t>{l[4], 0, l[6], 0, l[8], 0, l[10], 0, l[12], 0};
      }
      EXPECT_TRUE(match) << "one-sync capture with delay 4 and skipping does not match a line";
    }
    mmr.w(PPI_CONTROL, ctl_one);

    // ITU-656 active video: the sensor embeds SAV/EAV (COM1[6]); PPI_FRAME
    // counts all 510 lines of the frame; the active bytes of each line are
    // captured.
    camera.write_register(0x04, 0x40);
    wait(next_vsync(sc_time_stamp()) + sc_time(1, SC_MS) - sc_time_stamp());
    mmr.w(PPI_STATUS, 0xFFFF);
    mmr.w(PPI_FRAME, 510);
    dma.arm(320 * 240 * 2);
    mmr.w(PPI_CONTROL, PPI_PACK_EN | PPI_PORT_EN);  // XFR_TYPE 00, PORT_CFG 00
    const sc_time s2 = next_vsync(sc_time_stamp());
    wait_full();
    const uint64_t f656 = camera.last_converted_frame();
    EXPECT_TRUE(dma.mem == camera.render(f656, s2, camera.mode()));
    wait(next_vsync(sc_time_stamp()) + sc_time(1, SC_MS) - sc_time_stamp());
    EXPECT_EQ(mmr.r(PPI_STATUS) & PPI_FT_ERR, 0u);  // 510 lines as programmed
    done = true;
    sc_stop();
  }
};

TEST(Ppi, CaptureOv7670FrameThroughDma) {
  Bench bench("bench");
  sc_start(sc_time(2, SC_SEC));
  EXPECT_TRUE(bench.done);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
