// SPI master with the M25P32-style serial flash on SPISSEL1: reset values,
// word timing from SCLK and SPI_BAUD (8 and 16 bits), TXS/RXS/SPIF/RBSY/TXE
// as firmware polls them, TIMOD 00 (start on an RDBR read), the IRQ level,
// TIMOD 10 (receive DMA into L1 through channel 7), READ ID, READ and FAST_READ, page program with
// its WIP time, sector and bulk erase, and commands refused without WREN or while WIP is set.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "memory/ram.h"
#include "orgsim/bf537.h"
#include "orgsim/models/bus/router.h"
#include "orgsim/models/dma/dma.h"
#include "orgsim/models/spi/spi.h"
#include "orgsim/models/spi/spi_flash.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

struct Mmr : sc_module {
  tlm_utils::simple_initiator_socket<Mmr> socket{"socket"};
  explicit Mmr(sc_module_name n) : sc_module(n) {}
  uint32_t access(bool write, uint32_t addr, uint32_t value, unsigned width = 2) {
    tlm::tlm_generic_payload tx;
    tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    tx.set_address(addr);
    tx.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    tx.set_data_length(width);
    tx.set_streaming_width(width);
    sc_time delay = SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    EXPECT_EQ(tx.get_response_status(), tlm::TLM_OK_RESPONSE) << std::hex << addr;
    return width == 2 ? value & 0xFFFF : value;
  }
  void w(uint32_t addr, uint32_t v) { access(true, addr, v); }
  void w32(uint32_t addr, uint32_t v) { access(true, addr, v, 4); }
  uint32_t r(uint32_t addr) { return access(false, addr, 0); }
};

struct Level : IrqSink {
  bool level = false;
  void set_irq(unsigned, unsigned, bool l) override { level = l; }
};

constexpr uint32_t kFlashSelected = (0xFF00 & ~SPI_FLG_FLG(1)) | SPI_FLG_FLS(1);
constexpr uint32_t kMode3Tx = SPI_SPE | SPI_MSTR | SPI_CPOL | SPI_CPHA | SPI_TIMOD_TX;

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  SpiBus bus;
  Mmr mmr{"mmr"};
  Spi spi;
  SpiFlash flash;
  Level irq, dma_irq;
  // DMA channel 7 (PMAP SPI) with L1 data bank A behind a router.
  Router router{"router"};
  Ram l1a{"l1a", BF537_L1_DATA_SIZE, SC_ZERO_TIME, SC_ZERO_TIME, BF537_L1_DATA_A};
  DmaController dma{"dma", clocks};
  bool done = false;

  explicit Bench(sc_module_name n) : sc_module(n), spi("spi", clocks, bus), flash("flash") {
    clocks.set(25e6, 500e6, 100e6);  // SCLK 100 MHz: 10 ns
    mmr.socket.bind(router.target);
    router.map(spi.socket, spi.base(), spi.size(), "spi");
    router.map(dma.socket, dma.base(), dma.size(), "dma");
    router.map(l1a.socket, BF537_L1_DATA_A, BF537_L1_DATA_SIZE, "l1a");
    dma.mem.bind(router.target);
    dma.connect_irqs(&dma_irq);
    spi.connect_dma(&dma);
    bus.attach(1, &flash);
    spi.irq.connect(&irq, IRQ_SPI);
    SC_THREAD(run);
  }

  // One byte as firmware/runtime's spi_xfer does it (TIMOD 01, poll RXS).
  uint8_t xfer(uint8_t out) {
    mmr.w(SPI_TDBR, out);
    while (!(mmr.r(SPI_STAT) & SPI_STAT_RXS)) wait(10, SC_NS);
    return uint8_t(mmr.r(SPI_RDBR));
  }
  void select() { mmr.w(SPI_FLG, kFlashSelected); }
  void deselect() { mmr.w(SPI_FLG, 0xFF00 | SPI_FLG_FLS(1)); }
  void command(uint8_t c) {
    select();
    xfer(c);
    deselect();
  }
  uint8_t rdsr() {
    select();
    xfer(0x05);
    const uint8_t s = xfer(0);
    deselect();
    return s;
  }
  std::vector<uint8_t> read(uint8_t cmd, uint32_t addr, unsigned n) {
    select();
    for (uint8_t b : {cmd, uint8_t(addr >> 16), uint8_t(addr >> 8), uint8_t(addr)}) xfer(b);
    if (cmd == 0x0B) xfer(0);  // dummy byte
    std::vector<uint8_t> v;
    for (unsigned k = 0; k < n; ++k) v.push_back(xfer(0));
    deselect();
    return v;
  }

  void run() {
    // Reset values (Hardware Reference SPI register descriptions).
    EXPECT_EQ(mmr.r(SPI_CTL), 0x0400u);
    EXPECT_EQ(mmr.r(SPI_FLG), 0xFF00u);
    EXPECT_EQ(mmr.r(SPI_STAT), 0x0001u);
    EXPECT_EQ(mmr.r(SPI_BAUD), 0x0000u);

    // SPI_BAUD 4: SCK = 100 MHz / 8 = 12.5 MHz, 80 ns; 8 bits = 640 ns.
    mmr.w(SPI_BAUD, 4);
    mmr.w(SPI_FLG, kFlashSelected);
    mmr.w(SPI_CTL, kMode3Tx);
    EXPECT_EQ(spi.sck_period(), sc_time(80, SC_NS));
    EXPECT_EQ(spi.selected(), 1u << 1);
    EXPECT_TRUE(irq.level);  // TIMOD 01 with SPE: TDBR empty
    wait(1, SC_US);
    const sc_time t0 = sc_time_stamp();
    mmr.w(SPI_TDBR, 0x9F);  // READ ID
    // The word moved into the shift register at once: TXS clear, SPIF clear.
    EXPECT_EQ(mmr.r(SPI_STAT), 0x0000u);
    mmr.w(SPI_TDBR, 0x00);  // the next word waits in TDBR: TXS
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_TXS));
    EXPECT_FALSE(irq.level);  // TDBR full
    wait(t0 + sc_time(639, SC_NS) - sc_time_stamp());
    EXPECT_EQ(mmr.r(SPI_STAT) & (SPI_STAT_RXS | SPI_STAT_TXS), uint32_t(SPI_STAT_TXS));
    wait(1, SC_NS);  // t0 + 640 ns: first word in, second word loaded back to back
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_RXS));
    EXPECT_EQ(mmr.r(SPI_SHADOW), 0xFFu);  // nothing driven during the command byte
    EXPECT_EQ(mmr.r(SPI_STAT) & SPI_STAT_RXS, uint32_t(SPI_STAT_RXS));  // SHADOW keeps RXS
    EXPECT_EQ(mmr.r(SPI_RDBR), 0xFFu);
    EXPECT_EQ(mmr.r(SPI_STAT), 0x0000u);  // RDBR read; second word on the wire
    wait(t0 + sc_time(1280, SC_NS) - sc_time_stamp());
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_SPIF | SPI_STAT_RXS));
    EXPECT_EQ(mmr.r(SPI_RDBR), 0x20u);  // manufacturer
    // RDBR not read before the next word ends: RBSY, the new word is lost (GM 0).
    EXPECT_EQ(xfer(0), 0x20u);  // memory type
    mmr.w(SPI_TDBR, 0);
    wait(640, SC_NS);
    mmr.w(SPI_TDBR, 0);
    wait(640, SC_NS);
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_SPIF | SPI_STAT_RXS | SPI_STAT_RBSY));
    EXPECT_EQ(mmr.r(SPI_RDBR), 0x16u);  // capacity; the byte after it was dropped
    mmr.w(SPI_STAT, SPI_STAT_RBSY);     // W1C
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_SPIF));
    EXPECT_TRUE(irq.level);  // TIMOD 01 with SPE: TDBR empty
    deselect();
    EXPECT_EQ(spi.selected(), 0u);

    // 16-bit words: 16 SCK periods; the flash sees the high byte first.
    select();
    mmr.w(SPI_CTL, kMode3Tx | SPI_SIZE16);
    const sc_time t1 = sc_time_stamp();
    mmr.w(SPI_TDBR, 0x9F00);
    wait(t1 + sc_time(1279, SC_NS) - sc_time_stamp());
    EXPECT_EQ(mmr.r(SPI_STAT) & SPI_STAT_RXS, 0u);
    wait(1, SC_NS);
    EXPECT_EQ(mmr.r(SPI_RDBR), 0xFF20u);  // command byte, then the manufacturer
    deselect();
    mmr.w(SPI_CTL, kMode3Tx);

    // TIMOD 00: an RDBR read starts the next word (sending TDBR, or zeros
    // with SZ and TXE since TDBR is empty).
    select();
    mmr.w(SPI_CTL, SPI_SPE | SPI_MSTR | SPI_CPOL | SPI_CPHA | SPI_TIMOD_RX | SPI_SZ);
    mmr.w(SPI_TDBR, 0x9F);
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_SPIF | SPI_STAT_TXS));  // no start on a write
    mmr.r(SPI_RDBR);  // dummy read: 0x9F goes out
    wait(640, SC_NS);
    EXPECT_TRUE(irq.level);  // TIMOD 00: RDBR full
    mmr.r(SPI_RDBR);         // 0xFF; starts the next word with zeros (SZ): TXE
    EXPECT_EQ(mmr.r(SPI_STAT), uint32_t(SPI_STAT_TXE));
    wait(640, SC_NS);
    EXPECT_EQ(mmr.r(SPI_SHADOW), 0x20u);
    mmr.w(SPI_STAT, SPI_STAT_TXE);
    mmr.w(SPI_CTL, kMode3Tx);
    deselect();
    mmr.r(SPI_RDBR);

    // The flash: READ ID through the runtime's sequence.
    select();
    xfer(0x9F);
    EXPECT_EQ(xfer(0), 0x20u);
    EXPECT_EQ(xfer(0), 0x20u);
    EXPECT_EQ(xfer(0), 0x16u);
    deselect();

    // Contents written from C++ read back by READ and FAST_READ.
    const uint8_t pattern[4] = {0xDE, 0xAD, 0xBE, 0xEF};
    EXPECT_TRUE(flash.write(0x123456, pattern, 4));
    EXPECT_EQ(read(0x03, 0x123456, 4), std::vector<uint8_t>({0xDE, 0xAD, 0xBE, 0xEF}));
    EXPECT_EQ(read(0x0B, 0x123457, 3), std::vector<uint8_t>({0xAD, 0xBE, 0xEF}));
    EXPECT_FALSE(flash.write(SpiFlash::kSize - 2, pattern, 4));

    // Page program without WREN: refused. With WREN: WEL, then WIP for tPP
    // (0.64 ms typical) from the select's rising edge; WEL clears at the end.
    EXPECT_EQ(rdsr(), 0x00u);
    select();
    for (uint8_t b : {0x02, 0x00, 0x01, 0x00, 0x12, 0x34}) xfer(b);
    deselect();
    EXPECT_EQ(read(0x03, 0x100, 2), std::vector<uint8_t>({0xFF, 0xFF}));
    command(0x06);
    EXPECT_EQ(rdsr(), SpiFlash::kWel);
    command(0x04);  // WRDI
    EXPECT_EQ(rdsr(), 0x00u);
    command(0x06);
    select();
    // Page 0x1FF00: the data wraps at the page end (0x1FFFF -> 0x1FF00).
    for (uint8_t b : {0x02, 0x01, 0xFF, 0xFF, 0x12, 0x34}) xfer(b);
    deselect();
    const sc_time programmed = sc_time_stamp();  // the select's rising edge
    EXPECT_EQ(flash.busy_until(), programmed + sc_time(640, SC_US));
    EXPECT_EQ(rdsr(), SpiFlash::kWip | SpiFlash::kWel);
    // READ is ignored while WIP is set.
    EXPECT_EQ(read(0x03, 0x1FFFF, 1), std::vector<uint8_t>({0xFF}));
    EXPECT_EQ(flash.data()[0x1FFFF], 0x12u);
    EXPECT_EQ(flash.data()[0x1FF00], 0x34u);
    wait(programmed + sc_time(640, SC_US) - sc_time_stamp() - sc_time(10, SC_US));
    EXPECT_EQ(rdsr() & SpiFlash::kWip, SpiFlash::kWip);
    wait(programmed + sc_time(640, SC_US) - sc_time_stamp());
    EXPECT_EQ(rdsr(), 0x00u);
    EXPECT_EQ(read(0x03, 0x1FFFF, 1), std::vector<uint8_t>({0x12}));
    // Programming only clears bits: 0x12 & 0xF0 -> 0x10.
    command(0x06);
    select();
    for (uint8_t b : {0x02, 0x01, 0xFF, 0xFF, 0xF0}) xfer(b);
    deselect();
    wait(640, SC_US);
    EXPECT_EQ(flash.data()[0x1FFFF], 0x10u);

    // Sector erase (64 KB, tSE 0.6 s): the sector of 0x1FFFF, not its neighbours.
    flash.data()[0x20000] = 0x00;
    flash.data()[0x0FFFF] = 0x00;
    command(0x06);
    select();
    for (uint8_t b : {0xD8, 0x01, 0x80, 0x00}) xfer(b);
    deselect();
    const sc_time erased = sc_time_stamp();
    EXPECT_EQ(flash.busy_until(), erased + sc_time(600, SC_MS));
    EXPECT_EQ(flash.data()[0x1FFFF], 0xFFu);
    EXPECT_EQ(flash.data()[0x1FF00], 0xFFu);
    EXPECT_EQ(flash.data()[0x20000], 0x00u);
    EXPECT_EQ(flash.data()[0x0FFFF], 0x00u);
    command(0x06);  // WREN while WIP: ignored
    wait(erased + sc_time(600, SC_MS) - sc_time_stamp());
    EXPECT_EQ(rdsr(), 0x00u);

    // Bulk erase (tBE 23 s).
    command(0x06);
    command(0xC7);
    const sc_time bulk = sc_time_stamp();
    EXPECT_EQ(flash.busy_until(), bulk + sc_time(23, SC_SEC));
    EXPECT_EQ(flash.data()[0x20000], 0xFFu);
    EXPECT_EQ(flash.data()[0x123456], 0xFFu);
    wait(23, SC_SEC);
    EXPECT_EQ(rdsr(), 0x00u);

    // TIMOD 10 (receive DMA): READ ID's three answer bytes into L1 through
    // channel 7, zeros out (SZ), one word per 640 ns from the SPI_CTL write.
    mmr.w(SPI_BAUD, 4);
    select();
    xfer(0x9F);
    const uint32_t ch7 = DmaController::channel_base(7);
    mmr.w32(ch7 + DMA_START_ADDR, BF537_L1_DATA_A + 0x100);
    mmr.w(ch7 + DMA_X_COUNT, 3);
    mmr.w(ch7 + DMA_X_MODIFY, 1);
    mmr.w(ch7 + DMA_CONFIG, DMAEN | WNR | WDSIZE_8 | DI_EN);
    const sc_time t2 = sc_time_stamp();
    mmr.w(SPI_CTL, SPI_SPE | SPI_MSTR | SPI_CPOL | SPI_CPHA | SPI_TIMOD_DMA_RX | SPI_SZ);
    const uint64_t words_before = spi.words();
    // The last word lands at t2 + 3 x 640 ns; its write into L1 takes the
    // DMA's word_sclk (1 SCLK = 10 ns), then DMA_DONE (DI_EN).
    wait(t2 + sc_time(1929, SC_NS) - sc_time_stamp());
    EXPECT_EQ(mmr.r(ch7 + DMA_IRQ_STATUS) & DMA_DONE, 0u);
    wait(1, SC_NS);
    EXPECT_EQ(mmr.r(ch7 + DMA_IRQ_STATUS) & DMA_DONE, uint32_t(DMA_DONE));
    EXPECT_EQ(l1a.data()[0x100], 0x20u);
    EXPECT_EQ(l1a.data()[0x101], 0x20u);
    EXPECT_EQ(l1a.data()[0x102], 0x16u);
    wait(10, SC_US);  // the channel stopped (FLOW stop): so did the SPI
    EXPECT_EQ(spi.words() - words_before, 3u);
    mmr.w(SPI_CTL, kMode3Tx);
    deselect();

    // SPI_BAUD 133 (the boot ROM's) at SCLK 50 MHz: SCK period 5.32 us.
    clocks.set(25e6, 250e6, 50e6);
    mmr.w(SPI_BAUD, 133);
    EXPECT_EQ(spi.sck_period(), sc_time(5320, SC_NS));
    EXPECT_EQ(spi.word_time(), sc_time(42560, SC_NS));
    done = true;
  }
};

}  // namespace

TEST(Spi, TransfersTimingAndSerialFlash) {
  Bench bench("bench");
  sc_start();
  EXPECT_TRUE(bench.done);
}

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
