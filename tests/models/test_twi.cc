// TWI master with the OV7670 on its bus: SCCB register writes and reads
// (plain, and with a repeated start), their exact transfer times from
// SCLK / PRESCALE / CLKDIV, the FIFO and status bits, and the address NAK
// of an absent device in I2C mode (none in SCCB mode).
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <systemc>
#include <tlm>

#include "orgsim/bf537.h"
#include "orgsim/models/camera/ov_sensor.h"
#include "orgsim/models/twi/twi.h"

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

struct Level : IrqSink {
  bool level = false;
  void set_irq(unsigned, unsigned, bool l) override { level = l; }
};

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  TwiBus bus;
  Mmr mmr{"mmr"};
  Twi twi;
  Ov7670 camera;
  Level irq;
  bool done = false;

  explicit Bench(sc_module_name n)
      : sc_module(n), twi("twi", clocks, bus), camera("camera", nullptr) {
    clocks.set(25e6, 500e6, 100e6);  // SCLK 100 MHz: 10 ns
    mmr.socket.bind(twi.socket);
    bus.attach(camera.sccb_address(), &camera);
    twi.irq.connect(&irq, IRQ_TWI);
    SC_THREAD(run);
  }

  // Polls INT_STAT every 100 ns until one of `bits` is set.
  uint32_t wait_int(uint32_t bits) {
    uint32_t s = 0;
    for (int k = 0; k < 100000 && !((s = mmr.r(TWI_INT_STAT)) & bits); ++k) wait(100, SC_NS);
    return s;
  }

  void run() {
    wait(1, SC_US);
    // PRESCALE 10: 10 MHz reference; CLKLOW 67 + CLKHI 33: 100 kHz SCL, as
    // the SRV-1 firmware programs it (i2c.c).
    mmr.w(TWI_CONTROL, TWI_ENA | TWI_SCCB | 10);
    mmr.w(TWI_CLKDIV, TWI_CLKLOW(67) | TWI_CLKHI(33));
    EXPECT_EQ(twi.bit_time(), sc_time(10, SC_US));
    mmr.w(TWI_MASTER_ADDR, 0x21);  // the OV7670's 0x42/0x43

    // 3-phase write CLKRC (0x11) = 0x01: START, ID, sub-address, data,
    // STOP = 1 + 3 x 9 + 1 bit times.
    mmr.w(TWI_XMT_DATA8, 0x11);
    EXPECT_EQ(mmr.r(TWI_FIFO_STAT) & TWI_XMTSTAT_MASK, 1u);
    sc_time t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (2 << TWI_DCNT_SHIFT) | TWI_MEN);
    EXPECT_TRUE(mmr.r(TWI_MASTER_STAT) & TWI_MPROG);  // visible from the write on
    mmr.w(TWI_XMT_DATA8, 0x01);
    EXPECT_EQ(mmr.r(TWI_FIFO_STAT) & TWI_XMTSTAT_MASK, 3u);  // full
    uint32_t s = wait_int(TWI_INT_MCOMP);
    EXPECT_TRUE(s & TWI_INT_MCOMP);
    EXPECT_TRUE(s & TWI_INT_XMTSERV);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(290, SC_US));
    EXPECT_EQ(camera.reg(0x11), 0x01);
    EXPECT_EQ(mmr.r(TWI_MASTER_STAT) & (TWI_MPROG | TWI_BUSBUSY), 0u);
    EXPECT_EQ(mmr.r(TWI_MASTER_CTL) & (TWI_MEN | TWI_DCNT_MASK), 0u);  // MEN cleared, DCNT 0
    mmr.w(TWI_INT_STAT, 0xFF);
    EXPECT_EQ(mmr.r(TWI_INT_STAT), 0u);

    // 2-phase write of the sub-address PID (0x0A), then a 2-phase read:
    // 1 + 2 x 9 + 1 bit times each.
    mmr.w(TWI_XMT_DATA8, 0x0A);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN);
    wait_int(TWI_INT_MCOMP);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(200, SC_US));
    mmr.w(TWI_INT_STAT, 0xFF);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN | TWI_MDIR);
    s = wait_int(TWI_INT_MCOMP);
    EXPECT_TRUE(s & TWI_INT_RCVSERV);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(200, SC_US));
    EXPECT_EQ((mmr.r(TWI_FIFO_STAT) & TWI_RCVSTAT_MASK) >> TWI_RCVSTAT_SHIFT, 1u);
    EXPECT_EQ(mmr.r(TWI_RCV_DATA8), 0x76u);
    EXPECT_EQ(mmr.r(TWI_FIFO_STAT), 0u);
    mmr.w(TWI_INT_STAT, 0xFF);

    // Repeated start: sub-address VER (0x0B) with RSTART; MCOMP without a
    // stop after 1 + 2 x 9 bit times; the MASTER_CTL write for the read
    // part starts it with a repeated START: 1 + 2 x 9 + 1 more.
    mmr.w(TWI_XMT_DATA8, 0x0B);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN | TWI_RSTART);
    wait_int(TWI_INT_MCOMP);
    EXPECT_EQ(twi.last_status_time(), t0 + sc_time(190, SC_US));
    EXPECT_TRUE(mmr.r(TWI_MASTER_STAT) & TWI_BUSBUSY);  // no stop: the bus is held
    EXPECT_TRUE(mmr.r(TWI_MASTER_STAT) & TWI_MPROG);
    EXPECT_EQ(twi.transfers(), 3u);
    mmr.w(TWI_INT_STAT, TWI_INT_MCOMP);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN | TWI_MDIR);
    wait_int(TWI_INT_MCOMP);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(200, SC_US));
    EXPECT_EQ(mmr.r(TWI_RCV_DATA8), 0x73u);
    EXPECT_EQ(twi.transfers(), 4u);
    mmr.w(TWI_INT_STAT, 0xFF);

    // Two bytes through RCV_DATA16 (MIDH, MIDL with the pointer advancing).
    mmr.w(TWI_XMT_DATA8, 0x1C);
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN);
    wait_int(TWI_INT_MCOMP);
    mmr.w(TWI_INT_STAT, 0xFF);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (2 << TWI_DCNT_SHIFT) | TWI_MEN | TWI_MDIR);
    wait_int(TWI_INT_MCOMP);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(290, SC_US));
    EXPECT_EQ(mmr.r(TWI_RCV_DATA16), 0xA27Fu);
    mmr.w(TWI_INT_STAT, 0xFF);

    // SCCB ignores the 9th bit: a write to an absent device completes.
    mmr.w(TWI_MASTER_ADDR, 0x30);
    mmr.w(TWI_XMT_DATA8, 0x12);
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN);
    s = wait_int(TWI_INT_MCOMP | TWI_INT_MERR);
    EXPECT_EQ(s & (TWI_INT_MCOMP | TWI_INT_MERR), TWI_INT_MCOMP);
    EXPECT_EQ(mmr.r(TWI_MASTER_STAT) & TWI_ANAK, 0u);
    mmr.w(TWI_INT_STAT, 0xFF);

    // I2C mode, absent address 0x50: address NAK after START + 9 bits,
    // then STOP: ANAK, MERR (no MCOMP), MEN and MPROG cleared, interrupt.
    mmr.w(TWI_CONTROL, TWI_ENA | 10);
    mmr.w(TWI_INT_MASK, TWI_INT_MERR | TWI_INT_MCOMP);
    mmr.w(TWI_MASTER_ADDR, 0x50);
    mmr.w(TWI_XMT_DATA8, 0x00);
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (1 << TWI_DCNT_SHIFT) | TWI_MEN);
    EXPECT_FALSE(irq.level);
    s = wait_int(TWI_INT_MCOMP | TWI_INT_MERR);
    EXPECT_EQ(s & (TWI_INT_MCOMP | TWI_INT_MERR), TWI_INT_MERR);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(110, SC_US));
    EXPECT_EQ(mmr.r(TWI_MASTER_STAT), TWI_ANAK);
    EXPECT_EQ(mmr.r(TWI_MASTER_CTL) & TWI_MEN, 0u);
    EXPECT_TRUE(irq.level);
    mmr.w(TWI_MASTER_STAT, TWI_ANAK);  // W1C
    EXPECT_EQ(mmr.r(TWI_MASTER_STAT), 0u);
    mmr.w(TWI_INT_STAT, TWI_INT_MERR);
    EXPECT_FALSE(irq.level);
    // The byte the NAK left in the FIFO stays until flushed.
    EXPECT_EQ(mmr.r(TWI_FIFO_STAT) & TWI_XMTSTAT_MASK, 1u);
    mmr.w(TWI_FIFO_CTL, TWI_XMTFLUSH);
    mmr.w(TWI_FIFO_CTL, 0);
    EXPECT_EQ(mmr.r(TWI_FIFO_STAT), 0u);

    // I2C mode with the camera present: the OV7670 acknowledges.
    mmr.w(TWI_MASTER_ADDR, 0x21);
    mmr.w(TWI_XMT_DATA16, 0x0215);  // the low byte first: COM10 (0x15) = 0x02
    t0 = sc_time_stamp();
    mmr.w(TWI_MASTER_CTL, (2 << TWI_DCNT_SHIFT) | TWI_MEN);
    s = wait_int(TWI_INT_MCOMP | TWI_INT_MERR);
    EXPECT_EQ(s & (TWI_INT_MCOMP | TWI_INT_MERR), TWI_INT_MCOMP);
    EXPECT_EQ(twi.last_completion(), t0 + sc_time(290, SC_US));
    EXPECT_EQ(camera.reg(0x15), 0x02);
    done = true;
    sc_stop();
  }
};

TEST(Twi, SccbRegisterAccessTimingAndNak) {
  Bench bench("bench");
  sc_start(sc_time(1, SC_SEC));
  EXPECT_TRUE(bench.done);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
