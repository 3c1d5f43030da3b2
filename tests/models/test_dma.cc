// The DMA controller on a bench of its own: the system bus router with L1
// data A/B and instruction SRAM, the EBIU with SDRAM (CM-BF537E set-up),
// a test initiator in the core's place that programs the registers, and an
// interrupt recorder in the SIC's place. One fixture (SystemC elaborates
// once per process); every check is an exact outcome.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstring>
#include <numeric>
#include <systemc>
#include <tlm>
#include <vector>

#include "memory/ram.h"
#include "orgsim/bf537.h"
#include "orgsim/isa/ext_memory.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/common/clocks.h"
#include "orgsim/models/dma/dma.h"
#include "orgsim/models/ebiu/ebiu.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

constexpr uint32_t kL1A = BF537_L1_DATA_A, kL1B = BF537_L1_DATA_B, kL1Code = BF537_L1_CODE;
constexpr unsigned kD0 = 12, kS0 = 13, kD1 = 14, kS1 = 15;

struct IrqEvent {
  sc_time when;
  unsigned id, source;
  bool level;
};

struct Recorder : IrqSink {
  std::vector<IrqEvent> events;
  uint32_t sources[32] = {};
  void set_irq(unsigned id, unsigned source, bool level) override {
    events.push_back({sc_time_stamp(), id, source, level});
    if (level) {
      sources[id] |= 1u << source;
    } else {
      sources[id] &= ~(1u << source);
    }
  }
  bool high(unsigned id) const { return sources[id] != 0; }
  // Time of the last rising edge of (id, source), or SC_ZERO_TIME.
  sc_time last_rise(unsigned id, unsigned source) const {
    for (auto it = events.rbegin(); it != events.rend(); ++it) {
      if (it->id == id && it->source == source && it->level) return it->when;
    }
    return SC_ZERO_TIME;
  }
};

uint32_t reg(unsigned ch, uint32_t off) { return DmaController::channel_base(ch) + off; }

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  Router bus{"bus"};
  Ram l1a{"l1a", BF537_L1_DATA_SIZE, SC_ZERO_TIME, SC_ZERO_TIME, kL1A};
  Ram l1b{"l1b", BF537_L1_DATA_SIZE, SC_ZERO_TIME, SC_ZERO_TIME, kL1B};
  Ram l1code{"l1code", BF537_L1_CODE_SIZE, SC_ZERO_TIME, SC_ZERO_TIME, kL1Code};
  Ebiu ebiu{"ebiu", clocks};
  DmaController dma{"dma", clocks};
  Recorder irqs;
  tlm_utils::simple_initiator_socket<Bench> cpu{"cpu"};
  std::vector<std::pair<uint32_t, unsigned>> code_writes;
  bool finished = false;

  explicit Bench(sc_module_name n) : sc_module(n) {
    // CCLK 500 MHz (2 ns), SCLK 100 MHz (10 ns): the module's boot preset.
    clocks.set(25e6, 500e6, 100e6);
    ebiu.preset_board_setup();
    cpu.bind(bus.target);
    dma.mem.bind(bus.target);
    bus.map(l1a.socket, kL1A, BF537_L1_DATA_SIZE, "L1 A");
    bus.map(l1b.socket, kL1B, BF537_L1_DATA_SIZE, "L1 B");
    bus.map(l1code.socket, kL1Code, BF537_L1_CODE_SIZE, "L1 code");
    bus.map(ebiu.mem_socket, BF537_SDRAM_BASE, ebiu.sdram_size(), "SDRAM");
    bus.map(dma.socket, dma.base(), dma.size(), "dma");
    bus.map(ebiu.socket, ebiu.base(), ebiu.size(), "ebiu");
    dma.connect_irqs(&irqs);
    l1code.on_bus_write = [this](uint64_t a, unsigned len) {
      code_writes.push_back({uint32_t(a), len});
    };
    SC_THREAD(run);
  }

  tlm::tlm_response_status access(uint32_t addr, void* data, unsigned len, bool write) {
    tlm::tlm_generic_payload tx;
    tx.set_address(addr);
    tx.set_data_ptr(static_cast<unsigned char*>(data));
    tx.set_data_length(len);
    tx.set_streaming_width(len);
    tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    sc_time d = SC_ZERO_TIME;
    cpu->b_transport(tx, d);
    return tx.get_response_status();
  }
  void w16(uint32_t a, uint16_t v) { ASSERT_EQ(access(a, &v, 2, true), tlm::TLM_OK_RESPONSE); }
  void w32(uint32_t a, uint32_t v) { ASSERT_EQ(access(a, &v, 4, true), tlm::TLM_OK_RESPONSE); }
  uint16_t r16(uint32_t a) {
    uint16_t v = 0;
    EXPECT_EQ(access(a, &v, 2, false), tlm::TLM_OK_RESPONSE);
    return v;
  }
  uint32_t r32(uint32_t a) {
    uint32_t v = 0;
    EXPECT_EQ(access(a, &v, 4, false), tlm::TLM_OK_RESPONSE);
    return v;
  }
  uint8_t* host(uint32_t a) {
    if (a >= kL1A && a < kL1A + BF537_L1_DATA_SIZE) return l1a.data() + (a - kL1A);
    if (a >= kL1B && a < kL1B + BF537_L1_DATA_SIZE) return l1b.data() + (a - kL1B);
    if (a >= kL1Code && a < kL1Code + BF537_L1_CODE_SIZE) return l1code.data() + (a - kL1Code);
    return ebiu.sdram() + a;
  }
  void fill(uint32_t a, unsigned len, uint8_t seed) {
    for (unsigned k = 0; k < len; ++k) host(a)[k] = uint8_t(seed + k * 7);
  }
  // A stop-mode 1D (or 2D) work unit on a channel: registers only.
  void unit(unsigned ch, uint32_t start, uint16_t xc, int16_t xm, uint16_t yc = 0, int16_t ym = 0) {
    w32(reg(ch, DMA_START_ADDR), start);
    w16(reg(ch, DMA_X_COUNT), xc);
    w16(reg(ch, DMA_X_MODIFY), uint16_t(xm));
    w16(reg(ch, DMA_Y_COUNT), yc);
    w16(reg(ch, DMA_Y_MODIFY), uint16_t(ym));
  }
  void clear_status(unsigned ch) { w16(reg(ch, DMA_IRQ_STATUS), DMA_DONE | DMA_ERR); }

  void run();
  void registers();
  void mdma_1d();
  void mdma_2d_negative();
  void descriptor_array();
  void descriptor_lists();
  void autobuffer();
  void ppi_receive();
  void peripheral_ends_unit();
  void errors();
  void l1_instruction();
  void sdram_to_l1_timing();
};

void Bench::registers() {
  // PERIPHERAL_MAP resets to the channel number (PMAP) for peripheral
  // channels, CTYPE for MDMA; MDMA's map is read-only.
  EXPECT_EQ(r16(reg(3, DMA_PERIPHERAL_MAP)), 0x3000);
  EXPECT_EQ(r16(reg(11, DMA_PERIPHERAL_MAP)), 0xB000);
  EXPECT_EQ(r16(reg(kS1, DMA_PERIPHERAL_MAP)), CTYPE);
  w16(reg(kS1, DMA_PERIPHERAL_MAP), 0x5000);
  EXPECT_EQ(r16(reg(kS1, DMA_PERIPHERAL_MAP)), CTYPE);
  // Wrong width and holes: bus errors.
  uint32_t v32 = 0;
  uint16_t v16 = 0;
  EXPECT_EQ(access(reg(0, DMA_CONFIG), &v32, 4, false), tlm::TLM_BURST_ERROR_RESPONSE);
  EXPECT_EQ(access(reg(0, DMA_START_ADDR), &v16, 2, true), tlm::TLM_BURST_ERROR_RESPONSE);
  EXPECT_EQ(access(reg(0, 0x0C), &v16, 2, false), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(access(reg(0, 0x34), &v16, 2, false), tlm::TLM_ADDRESS_ERROR_RESPONSE);
  // X_MODIFY is signed 16-bit; pointers are 32-bit.
  w16(reg(1, DMA_X_MODIFY), uint16_t(-4));
  EXPECT_EQ(r16(reg(1, DMA_X_MODIFY)), 0xFFFC);
  w32(reg(1, DMA_NEXT_DESC_PTR), 0xFF801234);
  EXPECT_EQ(r32(reg(1, DMA_NEXT_DESC_PTR)), 0xFF801234u);
  // Traffic control: DMA_TC_PER read/write, DMA_TC_CNT read-only.
  w16(DMA_TC_PER, 0x1234);
  EXPECT_EQ(r16(DMA_TC_PER), 0x1234);
  w16(DMA_TC_CNT, 0x5555);
  EXPECT_EQ(r16(DMA_TC_CNT), 0x0000);
  // IRQ_STATUS: DMA_RUN and DFETCH cannot be written.
  w16(reg(2, DMA_IRQ_STATUS), 0x000F);
  EXPECT_EQ(r16(reg(2, DMA_IRQ_STATUS)), 0x0000);
}

void Bench::mdma_1d() {
  struct Case {
    uint16_t wdsize;
    int16_t mod;
  };
  for (const Case& c : {Case{WDSIZE_8, 1}, Case{WDSIZE_16, 2}, Case{WDSIZE_32, 4},
                        Case{WDSIZE_8, -1}, Case{WDSIZE_32, -4}}) {
    const unsigned es = unsigned(std::abs(c.mod));
    const uint32_t src = kL1A + 0x100, dst = kL1B + 0x100, len = 64;
    fill(src, len, uint8_t(es * 3 + (c.mod < 0)));
    std::memset(host(dst - 4), 0xEE, len + 8);
    const uint32_t s_start = c.mod < 0 ? src + len - es : src;
    const uint32_t d_start = c.mod < 0 ? dst + len - es : dst;
    clear_status(kD0);
    unit(kS0, s_start, uint16_t(len / es), c.mod);
    unit(kD0, d_start, uint16_t(len / es), c.mod);
    w16(reg(kS0, DMA_CONFIG), DMAEN | c.wdsize);
    w16(reg(kD0, DMA_CONFIG), DMAEN | WNR | DI_EN | c.wdsize);
    EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_RUN);
    wait(5, SC_US);
    EXPECT_EQ(std::memcmp(host(src), host(dst), len), 0) << "word size " << es << " mod " << c.mod;
    EXPECT_EQ(host(dst - 1)[0], 0xEE);
    EXPECT_EQ(host(dst + len)[0], 0xEE);
    // Destination: done, interrupt; source: no DI_EN, just stopped.
    EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_DONE);
    EXPECT_EQ(r16(reg(kS0, DMA_IRQ_STATUS)), 0);
    EXPECT_EQ(r16(reg(kD0, DMA_CURR_X_COUNT)), 0);
    EXPECT_EQ(r32(reg(kD0, DMA_CURR_ADDR)), d_start + uint32_t(int32_t(len / es) * c.mod));
    EXPECT_TRUE(irqs.high(IRQ_MDMA0));
    clear_status(kD0);
    EXPECT_FALSE(irqs.high(IRQ_MDMA0));
  }
}

void Bench::mdma_2d_negative() {
  // A 4x4 matrix of 32-bit words: the source reads it column by column (a
  // transposition: X_MODIFY one row on, Y_MODIFY back three rows and one
  // word right, negative), the destination writes each row right to left
  // (X_MODIFY -4, Y_MODIFY to the right end of the next row).
  const uint32_t src = kL1A + 0x400, dst = kL1B + 0x400;
  uint32_t m[16];
  for (unsigned k = 0; k < 16; ++k) m[k] = 0x1000u * k + k;
  std::memcpy(host(src), m, sizeof m);
  std::memset(host(dst), 0, sizeof m);
  clear_status(kD1);
  unit(kS1, src, 4, 16, 4, -44);
  unit(kD1, dst + 12, 4, -4, 4, 28);
  w16(reg(kS1, DMA_CONFIG), DMAEN | WDSIZE_32 | DMA2D);
  w16(reg(kD1, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | DMA2D | DI_EN);
  wait(5, SC_US);
  uint32_t out[16];
  std::memcpy(out, host(dst), sizeof out);
  for (unsigned r = 0; r < 4; ++r) {
    for (unsigned c = 0; c < 4; ++c) {
      EXPECT_EQ(out[r * 4 + c], m[(3 - c) * 4 + r]) << "row " << r << " column " << c;
    }
  }
  EXPECT_EQ(r16(reg(kD1, DMA_IRQ_STATUS)), DMA_DONE);
  EXPECT_TRUE(irqs.high(IRQ_MDMA1));
  // The last element steps by X_MODIFY: one word left of the last row's start.
  EXPECT_EQ(r32(reg(kD1, DMA_CURR_ADDR)), dst + 48 - 4);
  EXPECT_EQ(r16(reg(kD1, DMA_CURR_Y_COUNT)), 0);
  clear_status(kD1);
}

void Bench::descriptor_array() {
  // MDMA1 destination from a descriptor array (NDSIZE 7: SAL..YMOD) of
  // three work units; the last has FLOW stop and DI_EN. Source: one 1D unit.
  const uint32_t arr = kL1A + 0x800, src = kL1A + 0x900;
  const uint32_t targets[3] = {kL1B + 0x800, kL1B + 0x900, 0x3000};
  const uint16_t cont = DMAEN | WNR | WDSIZE_32 | FLOW_ARRAY | (7 << NDSIZE_SHIFT);
  for (unsigned k = 0; k < 3; ++k) {
    const uint16_t cfg = k < 2 ? cont : uint16_t(DMAEN | WNR | WDSIZE_32 | DI_EN);
    const uint16_t d[7] = {uint16_t(targets[k]), uint16_t(targets[k] >> 16), cfg, 4, 4, 0, 0};
    std::memcpy(host(arr + 14 * k), d, sizeof d);
    std::memset(host(targets[k]), 0, 16);
  }
  fill(src, 48, 0x40);
  clear_status(kD1);
  unit(kS1, src, 12, 4);
  w16(reg(kS1, DMA_CONFIG), DMAEN | WDSIZE_32);
  w32(reg(kD1, DMA_CURR_DESC_PTR), arr);
  w16(reg(kD1, DMA_CONFIG), cont);
  wait(5, SC_US);
  for (unsigned k = 0; k < 3; ++k) {
    EXPECT_EQ(std::memcmp(host(targets[k]), host(src + 16 * k), 16), 0) << "element " << k;
  }
  EXPECT_EQ(r32(reg(kD1, DMA_CURR_DESC_PTR)), arr + 3 * 14);
  EXPECT_EQ(r16(reg(kD1, DMA_CONFIG)), DMAEN | WNR | WDSIZE_32 | DI_EN);
  EXPECT_EQ(r16(reg(kD1, DMA_IRQ_STATUS)), DMA_DONE);
  EXPECT_EQ(r16(reg(kS1, DMA_IRQ_STATUS)), 0);
  clear_status(kD1);
}

void Bench::descriptor_lists() {
  // MDMA0: the source follows a large-descriptor list (NDSIZE 9) in SDRAM,
  // the destination a small-descriptor list (NDSIZE 8, NDPL only: the upper
  // half of NEXT_DESC_PTR stays) in L1 data A. Two work units each; the last
  // descriptors stop.
  const uint32_t large0 = 0x5000, large1 = 0x5100, small0 = kL1A + 0xA00, small1 = kL1A + 0xA20;
  const uint32_t s_buf[2] = {kL1A + 0xB00, 0x6000};
  const uint32_t d_buf[2] = {kL1B + 0xA00, kL1B + 0xB00};
  fill(s_buf[0], 16, 0x11);
  fill(s_buf[1], 16, 0x77);
  std::memset(host(d_buf[0]), 0, 16);
  std::memset(host(d_buf[1]), 0, 16);
  const uint16_t s_cont = DMAEN | WDSIZE_16 | FLOW_LARGE | (9 << NDSIZE_SHIFT);
  const uint16_t d_cont = DMAEN | WNR | WDSIZE_16 | FLOW_SMALL | (8 << NDSIZE_SHIFT);
  const uint16_t l0[9] = {uint16_t(large1),
                          uint16_t(large1 >> 16),
                          uint16_t(s_buf[0]),
                          uint16_t(s_buf[0] >> 16),
                          s_cont,
                          8,
                          2,
                          0,
                          0};
  const uint16_t l1[9] = {
      0xDEAD, 0xBEEF, uint16_t(s_buf[1]), uint16_t(s_buf[1] >> 16), DMAEN | WDSIZE_16, 8, 2, 0, 0};
  const uint16_t m0[8] = {
      uint16_t(small1), uint16_t(d_buf[0]), uint16_t(d_buf[0] >> 16), d_cont, 8, 2, 0, 0};
  const uint16_t m1[8] = {0x0BAD,
                          uint16_t(d_buf[1]),
                          uint16_t(d_buf[1] >> 16),
                          DMAEN | WNR | WDSIZE_16 | DI_EN,
                          8,
                          2,
                          0,
                          0};
  std::memcpy(host(large0), l0, sizeof l0);
  std::memcpy(host(large1), l1, sizeof l1);
  std::memcpy(host(small0), m0, sizeof m0);
  std::memcpy(host(small1), m1, sizeof m1);
  clear_status(kD0);
  w32(reg(kS0, DMA_NEXT_DESC_PTR), large0);
  w32(reg(kD0, DMA_NEXT_DESC_PTR), small0);
  w16(reg(kS0, DMA_CONFIG), s_cont);
  w16(reg(kD0, DMA_CONFIG), d_cont);
  wait(10, SC_US);
  EXPECT_EQ(std::memcmp(host(d_buf[0]), host(s_buf[0]), 16), 0);
  EXPECT_EQ(std::memcmp(host(d_buf[1]), host(s_buf[1]), 16), 0);
  // Chained and stopped at the end of the list.
  EXPECT_EQ(r32(reg(kS0, DMA_CURR_DESC_PTR)), large1 + 18);
  EXPECT_EQ(r32(reg(kS0, DMA_NEXT_DESC_PTR)), 0xBEEFDEADu);
  EXPECT_EQ(r32(reg(kD0, DMA_CURR_DESC_PTR)), small1 + 16);
  EXPECT_EQ(r32(reg(kD0, DMA_NEXT_DESC_PTR)), (kL1A & 0xFFFF0000u) | 0x0BAD);
  EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_DONE);
  EXPECT_EQ(r16(reg(kS0, DMA_IRQ_STATUS)), 0);
  clear_status(kD0);
}

void Bench::autobuffer() {
  // UART0 RX's channel (DMA8) in autobuffer mode, 4 bytes: a fake receiver
  // pushes 10 bytes; the buffer wraps twice and the channel keeps running.
  const uint32_t buf = kL1B + 0xC00;
  unsigned done_count = 0;
  dma.on_work_unit_done(DMA_PMAP_UART0_RX, [&](const sc_time&) { ++done_count; });
  unit(8, buf, 4, 1);
  w16(reg(8, DMA_CONFIG), DMAEN | WNR | WDSIZE_8 | FLOW_AUTO | DI_EN);
  EXPECT_TRUE(dma.peripheral_ready(DMA_PMAP_UART0_RX, true));
  EXPECT_FALSE(dma.peripheral_ready(DMA_PMAP_UART0_RX, false));
  const uint8_t data[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  sc_time done;
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_UART0_RX, data, 10, sc_time_stamp(), &done), 10u);
  wait(1, SC_US);
  const uint8_t want[4] = {9, 10, 7, 8};
  EXPECT_EQ(std::memcmp(host(buf), want, 4), 0);
  EXPECT_EQ(done_count, 2u);
  EXPECT_EQ(r16(reg(8, DMA_IRQ_STATUS)), DMA_DONE | DMA_RUN);
  EXPECT_EQ(r16(reg(8, DMA_CURR_X_COUNT)), 2);
  EXPECT_EQ(r32(reg(8, DMA_CURR_ADDR)), buf + 2);
  EXPECT_TRUE(irqs.high(IRQ_UART0_RX));
  // Disabling stops it; the receiver's next bytes find no place.
  w16(reg(8, DMA_CONFIG), 0);
  clear_status(8);
  EXPECT_EQ(r16(reg(8, DMA_IRQ_STATUS)), 0);
  EXPECT_FALSE(irqs.high(IRQ_UART0_RX));
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_UART0_RX, data, 4, sc_time_stamp()), 0u);
}

void Bench::ppi_receive() {
  // A PPI-like receiver: 4 lines of 16 16-bit pixels into SDRAM through
  // DMA0 in 2D (as the camera driver programs it), one line every 2 us.
  const uint32_t frame = 0x20000;
  std::memset(host(frame), 0, 128);
  std::vector<sc_time> enabled;
  dma.on_enable(DMA_PMAP_PPI, [&](const sc_time& t) { enabled.push_back(t); });
  clear_status(0);
  unit(0, frame, 16, 2, 4, 2);
  w16(reg(0, DMA_CONFIG), DMAEN | WNR | WDSIZE_16 | DMA2D | DI_EN);
  ASSERT_EQ(enabled.size(), 1u);
  EXPECT_EQ(enabled[0], sc_time_stamp());
  EXPECT_EQ(dma.peripheral_word_size(DMA_PMAP_PPI), 2u);
  // The expected completion time, from the EBIU's own timing model: the
  // same four 32-byte writes replayed on a copy of it.
  orgsim::isa::ExtMemoryModel replay = ebiu.timing_model();
  const sc_time cclk = clocks.cclk_period();
  sc_time expected_done, last_done;
  std::vector<uint8_t> line(32);
  for (unsigned y = 0; y < 4; ++y) {
    wait(2, SC_US);
    for (unsigned k = 0; k < 32; ++k) line[k] = uint8_t(y * 32 + k);
    const sc_time at = sc_time_stamp();
    const uint32_t cycles =
        replay.access_cycles(frame + 32 * y, 32, true, at.value() / cclk.value());
    expected_done = at + cclk * double(cycles);
    EXPECT_EQ(dma.peripheral_write(DMA_PMAP_PPI, line.data(), 32, at, &last_done), 32u);
    EXPECT_EQ(last_done, expected_done) << "line " << y;
    if (y == 0) {
      // No DI_SEL: no interrupt after a row.
      wait(1, SC_US);
      EXPECT_EQ(r16(reg(0, DMA_IRQ_STATUS)), DMA_RUN);
    }
  }
  wait(1, SC_US);
  for (unsigned k = 0; k < 128; ++k) EXPECT_EQ(host(frame)[k], uint8_t(k)) << "byte " << k;
  EXPECT_EQ(r16(reg(0, DMA_IRQ_STATUS)), DMA_DONE);
  EXPECT_EQ(irqs.last_rise(IRQ_PPI, DmaController::kIrqSourceBase + 0), expected_done);
  // Stopped: more data has no place.
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_PPI, line.data(), 32, sc_time_stamp()), 0u);
  clear_status(0);
  // DI_SEL: an interrupt after each row.
  unit(0, frame, 16, 2, 4, 2);
  w16(reg(0, DMA_CONFIG), DMAEN | WNR | WDSIZE_16 | DMA2D | DI_EN | DI_SEL);
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_PPI, line.data(), 32, sc_time_stamp()), 32u);
  wait(1, SC_US);
  EXPECT_EQ(r16(reg(0, DMA_IRQ_STATUS)), DMA_DONE | DMA_RUN);
  EXPECT_EQ(r16(reg(0, DMA_CURR_Y_COUNT)), 3);
  w16(reg(0, DMA_CONFIG), 0);
  clear_status(0);
}

void Bench::peripheral_ends_unit() {
  // As the EMAC drives DMA1: X_COUNT 0, X_MODIFY 4, two large descriptors
  // of NDSIZE 5 (NDP, SA, CONFIG) per frame; the peripheral ends each unit
  // (frame, then status word).
  const uint32_t da = kL1A + 0xE00, db = kL1A + 0xE20, frame = kL1B + 0xE00, status = kL1B + 0xF00;
  const uint16_t a[5] = {uint16_t(db), uint16_t(db >> 16), uint16_t(frame), uint16_t(frame >> 16),
                         DMAEN | WNR | WDSIZE_32 | FLOW_LARGE | (5 << NDSIZE_SHIFT)};
  const uint16_t b[5] = {0, 0, uint16_t(status), uint16_t(status >> 16),
                         DMAEN | WNR | WDSIZE_32 | DI_EN};
  std::memcpy(host(da), a, sizeof a);
  std::memcpy(host(db), b, sizeof b);
  clear_status(1);
  w16(reg(1, DMA_X_COUNT), 0);
  w16(reg(1, DMA_X_MODIFY), 4);
  w32(reg(1, DMA_NEXT_DESC_PTR), da);
  w16(reg(1, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | FLOW_LARGE | (5 << NDSIZE_SHIFT));
  const uint8_t payload[8] = {0x0A, 0, 1, 2, 3, 4, 5, 6}, word[4] = {0x11, 0x22, 0x33, 0x80};
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_EMAC_RX, payload, 8, sc_time_stamp()), 8u);
  EXPECT_TRUE(dma.peripheral_end_work_unit(DMA_PMAP_EMAC_RX, sc_time_stamp()));
  EXPECT_EQ(r32(reg(1, DMA_START_ADDR)), status);
  EXPECT_EQ(dma.peripheral_write(DMA_PMAP_EMAC_RX, word, 4, sc_time_stamp()), 4u);
  EXPECT_TRUE(dma.peripheral_end_work_unit(DMA_PMAP_EMAC_RX, sc_time_stamp()));
  wait(1, SC_US);
  EXPECT_EQ(std::memcmp(host(frame), payload, 8), 0);
  EXPECT_EQ(std::memcmp(host(status), word, 4), 0);
  EXPECT_EQ(r16(reg(1, DMA_IRQ_STATUS)), DMA_DONE);
  EXPECT_TRUE(irqs.high(IRQ_MAC_RX));
  EXPECT_FALSE(dma.peripheral_end_work_unit(DMA_PMAP_EMAC_RX, sc_time_stamp()));
  clear_status(1);
}

void Bench::errors() {
  const uint64_t before = dma.errors();
  // A descriptor that no memory serves: DMA_ERR, the error interrupt.
  clear_status(kD0);
  w32(reg(kD0, DMA_NEXT_DESC_PTR), 0x10000000);
  w16(reg(kD0, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | FLOW_LARGE | (9 << NDSIZE_SHIFT));
  wait(1, SC_US);
  EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_ERR);
  EXPECT_TRUE(irqs.high(IRQ_DMA_ERROR));
  EXPECT_FALSE(irqs.high(IRQ_MDMA0));
  clear_status(kD0);
  EXPECT_FALSE(irqs.high(IRQ_DMA_ERROR));
  // A start address not aligned to the word size.
  unit(kS0, kL1A + 1, 4, 2);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_16);
  wait(1, SC_US);
  EXPECT_EQ(r16(reg(kS0, DMA_IRQ_STATUS)), DMA_ERR);
  clear_status(kS0);
  // NDSIZE 10 is no descriptor size; a reserved FLOW.
  w32(reg(kS0, DMA_NEXT_DESC_PTR), kL1A);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_16 | FLOW_LARGE | (10 << NDSIZE_SHIFT));
  wait(1, SC_US);
  EXPECT_EQ(r16(reg(kS0, DMA_IRQ_STATUS)), DMA_ERR);
  clear_status(kS0);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_16 | 0x2000);
  wait(1, SC_US);
  EXPECT_EQ(r16(reg(kS0, DMA_IRQ_STATUS)), DMA_ERR);
  clear_status(kS0);
  // DMA reaches no MMRs: a peripheral channel's descriptor list there.
  w32(reg(5, DMA_NEXT_DESC_PTR), DMA_TC_PER);
  w16(reg(5, DMA_CONFIG), DMAEN | WDSIZE_16 | FLOW_SMALL | (8 << NDSIZE_SHIFT));
  EXPECT_EQ(r16(reg(5, DMA_IRQ_STATUS)), DMA_ERR);
  EXPECT_EQ(r16(DMA_TC_PER), 0x1234);
  clear_status(5);
  // Writing CONFIG with DMAEN while the channel runs.
  unit(6, kL1B, 8, 2);
  w16(reg(6, DMA_CONFIG), DMAEN | WDSIZE_16);
  EXPECT_EQ(r16(reg(6, DMA_IRQ_STATUS)), DMA_RUN);
  w16(reg(6, DMA_CONFIG), DMAEN | WDSIZE_32);
  EXPECT_EQ(r16(reg(6, DMA_IRQ_STATUS)), DMA_ERR);
  EXPECT_EQ(r16(reg(6, DMA_CONFIG)), DMAEN | WDSIZE_16);
  EXPECT_TRUE(irqs.high(IRQ_DMA_ERROR));
  clear_status(6);
  EXPECT_FALSE(irqs.high(IRQ_DMA_ERROR));
  EXPECT_EQ(dma.errors(), before + 6);
}

void Bench::l1_instruction() {
  // DMA into L1 instruction SRAM is how code gets there (the core's stores
  // cannot): allowed, and the RAM reports the write to the decoded-code
  // observers.
  const uint32_t src = kL1A + 0xD00, dst = kL1Code + 0x100;
  fill(src, 32, 0x5A);
  code_writes.clear();
  clear_status(kD0);
  unit(kS0, src, 8, 4);
  unit(kD0, dst, 8, 4);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_32);
  w16(reg(kD0, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | DI_EN);
  wait(2, SC_US);
  EXPECT_EQ(std::memcmp(host(dst), host(src), 32), 0);
  EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_DONE);
  ASSERT_EQ(code_writes.size(), 1u);
  EXPECT_EQ(code_writes[0].first, dst);
  EXPECT_EQ(code_writes[0].second, 32u);
  clear_status(kD0);
}

void Bench::sdram_to_l1_timing() {
  // 1 KB from SDRAM (0x1000) to L1 data A in 32-bit words. CM-BF537E
  // set-up: SDGCTL 0x009111CD (CL 3, tRAS 7, tRP 2, tRCD 2), SDRRC 0x3F8: a
  // refresh every 0x3F8 + tRAS + tRP = 1025 SCLK (SCLK 100 MHz). The copy
  // starts 10 SCLK after a refresh falls due, so it lies in one refresh
  // interval and finds every row closed.
  //
  // Per burst (burst_bytes 32 = 8 words = 16 beats on the 16-bit SDRAM
  // bus), the EBIU model charges: 2 SCLK path in + CL 3 + 16 beats + 1 SCLK
  // path out = 22 SCLK on an open row; the first burst also opens the row
  // (+ tRCD 2). The 8 words then go to L1 at one word per SCLK (8 SCLK)
  // while the next burst is read. So: 32 * 22 + 2 + 8 = 714 SCLK = 7.14 us
  // from the start to DMA_DONE.
  const uint64_t sclk_ps = clocks.sclk_period().value();
  const uint64_t refresh = 1025, epoch = sc_time_stamp().value() / sclk_ps / refresh + 1;
  wait(sc_time(double((epoch * refresh + 10) * sclk_ps), SC_PS) - sc_time_stamp());
  const uint32_t src = 0x1000, dst = kL1A + 0x4000;
  fill(src, 1024, 0x33);
  std::memset(host(dst), 0, 1024);
  const sc_time start = sc_time_stamp();
  clear_status(kD0);
  unit(kS0, src, 256, 4);
  unit(kD0, dst, 256, 4);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_32);
  w16(reg(kD0, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | DI_EN);
  wait(20, SC_US);
  EXPECT_EQ(std::memcmp(host(dst), host(src), 1024), 0);
  EXPECT_EQ(r16(reg(kD0, DMA_IRQ_STATUS)), DMA_DONE);
  const sc_time done = irqs.last_rise(IRQ_MDMA0, DmaController::kIrqSourceBase + kD0);
  EXPECT_EQ(done - start, sc_time(7140, SC_NS)) << "took " << (done - start).to_string();
  clear_status(kD0);

  // Contention, both ways: the same copy again, and 1 us into it a core
  // read of another row of the same SDRAM bank. The core waits for the
  // burst in flight (longer than on an idle bus), and the copy finds its
  // row closed by the core's access (longer than 7.14 us).
  const uint64_t epoch2 = sc_time_stamp().value() / sclk_ps / refresh + 1;
  wait(sc_time(double((epoch2 * refresh + 10) * sclk_ps), SC_PS) - sc_time_stamp());
  const sc_time start2 = sc_time_stamp();
  const uint32_t other_row = 0x100000;
  orgsim::isa::ExtMemoryModel idle = ebiu.timing_model();
  unit(kS0, src, 256, 4);
  unit(kD0, dst, 256, 4);
  w16(reg(kS0, DMA_CONFIG), DMAEN | WDSIZE_32);
  w16(reg(kD0, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | DI_EN);
  wait(1, SC_US);
  const sc_time probe = sc_time_stamp();
  const uint64_t probe_cclk = probe.value() / clocks.cclk_period().value();
  const uint32_t idle_cycles = idle.access_cycles(other_row, 4, false, probe_cclk);
  const uint32_t busy_cycles = ebiu.core_latency(other_row, 4, false, false, probe);
  EXPECT_GT(busy_cycles, idle_cycles);
  wait(20, SC_US);
  const sc_time done2 = irqs.last_rise(IRQ_MDMA0, DmaController::kIrqSourceBase + kD0);
  EXPECT_GT(done2 - start2, sc_time(7140, SC_NS));
  EXPECT_EQ(std::memcmp(host(dst), host(src), 1024), 0);
  clear_status(kD0);
}

void Bench::run() {
  registers();
  mdma_1d();
  mdma_2d_negative();
  descriptor_array();
  descriptor_lists();
  autobuffer();
  ppi_receive();
  peripheral_ends_unit();
  errors();
  l1_instruction();
  sdram_to_l1_timing();
  finished = true;
  sc_stop();
}

TEST(Dma, ControllerOnABench) {
  Bench bench("bench");
  sc_start();
  EXPECT_TRUE(bench.finished);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
