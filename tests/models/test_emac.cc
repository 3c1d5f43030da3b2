// EMAC + PHY + Ethernet wire: MDIO timing, internal loopback through the
// DMA formats of Linux's and U-Boot's bfin_mac drivers, address filtering,
// FCS errors, and frame timing between two EMACs on an EthernetWire.
// The EMACs' DMA channels are the small fake of emac_bench.h: this tests the
// EMAC's side of the DMA protocol; the module test exercises models/dma.
#include <gtest/gtest.h>

#include <cstring>
#include <systemc>
#include <tlm>

#include "emac_bench.h"
#include "orgsim/bf537.h"
#include "orgsim/models/emac/emac.h"

using namespace sc_core;
using namespace orgsim::models;
using namespace orgsim::test::emac;

namespace {

// The reference hash: Linux's ether_crc (CRC-32 MSB first, no final
// inversion) >> 26, computed bit by bit.
unsigned linux_hash_bin(const uint8_t* addr) {
  int32_t crc = -1;
  for (int i = 0; i < 6; ++i) {
    uint8_t octet = addr[i];
    for (int bit = 0; bit < 8; ++bit, octet >>= 1) {
      crc = int32_t(uint32_t(crc) << 1) ^ (((crc < 0) ^ (octet & 1)) ? 0x04C11DB7 : 0);
    }
  }
  return uint32_t(crc) >> 26;
}

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  Side a, b;
  EthernetWire wire;
  bool finished = false;

  explicit Bench(sc_module_name n)
      : sc_module(n),
        a("emac_a", clocks),
        b("emac_b", clocks),
        wire("wire", a.emac.port, b.emac.port) {
    clocks.set(25e6, 500e6, 100e6);  // SCLK 100 MHz: 10 ns
    SC_THREAD(run);
  }

  void run() {
    bus_rules();
    mdio();
    loopback();
    filters();
    bad_fcs();
    wire_timing();
    equal_times();
    faults();
    finished = true;
  }

  // --- bus rules: 32-bit registers, holes, read-only status -----------------
  void bus_rules() {
    Bus& bus = a.bus;
    tlm::tlm_response_status st;
    bus.access(EMAC_OPMODE, 0, false, 2, &st);
    EXPECT_EQ(st, tlm::TLM_BURST_ERROR_RESPONSE) << "16-bit access to a 32-bit register";
    bus.access(EMAC_BASE + 0x28, 0, false, 4, &st);
    EXPECT_EQ(st, tlm::TLM_ADDRESS_ERROR_RESPONSE) << "hole between VLAN2 and WKUP_CTL";
    bus.access(EMAC_BASE + 0x160, 0, true, 4, &st);
    EXPECT_EQ(st, tlm::TLM_ADDRESS_ERROR_RESPONSE) << "hole after the RX counters";
    EXPECT_EQ(bus.r(EMAC_ADDRLO), 0xFFFFFFFFu);
    EXPECT_EQ(bus.r(EMAC_ADDRHI), 0xFFFFu);
    EXPECT_EQ(bus.r(EMAC_VLAN1), 0xFFFFu);
    EXPECT_EQ(bus.r(EMAC_MMC_CTL), uint32_t(EMAC_MMC_CROLL | EMAC_MMC_MMCE));
    bus.w(EMAC_RX_STAT, 0xFFFFFFFF);
    EXPECT_EQ(bus.r(EMAC_RX_STAT), 0u) << "read-only";
    bus.w(EMAC_RXC_OK, 5);
    EXPECT_EQ(bus.r(EMAC_RXC_OK), 0u) << "counters are read-only";
    bus.w(EMAC_OPMODE, 0xFFFFFFFF);
    EXPECT_EQ(bus.r(EMAC_OPMODE), 0x1FFF1FF3u) << "reserved bits read 0";
    bus.w(EMAC_OPMODE, 0);
  }

  // --- MDIO: PHY ID and link status, STABUSY for exactly 64 MDC periods ---
  void mdio() {
    Bus& bus = a.bus;
    EXPECT_EQ(bus.r(EMAC_SYSCTL), 0x3F00u);  // reset: MDCDIV 63
    // Linux mii_probe at SCLK 100 MHz: MDCDIV = 100 MHz / 2.5 MHz / 2 - 1 = 19:
    // MDC period 2 * 20 * 10 ns = 400 ns, 64 bits = 25.6 us.
    bus.w(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | 19 << EMAC_SYSCTL_MDCDIV_SHIFT);
    const sc_time t0 = sc_time_stamp();
    bus.w(EMAC_STAADD,
          1 << EMAC_STAADD_PHYAD_SHIFT | 2 << EMAC_STAADD_REGAD_SHIFT | EMAC_STAADD_STABUSY);
    EXPECT_EQ(bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY, 1u);
    wait(sc_time(25600, SC_NS) - sc_time(1, SC_PS));
    EXPECT_EQ(bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY, 1u) << "busy until the 64th MDC period";
    EXPECT_EQ(bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_STMDONE, 0u);
    wait(1, SC_PS);
    EXPECT_EQ(sc_time_stamp() - t0, sc_time(25600, SC_NS));
    EXPECT_EQ(bus.r(EMAC_STAADD), uint32_t(1 << 11 | 2 << 6)) << "STABUSY clear";
    EXPECT_EQ(bus.r(EMAC_STADAT), 0x0007u) << "PHYID1: SMSC OUI";
    EXPECT_EQ(bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_STMDONE, EMAC_SYSTAT_STMDONE);
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_STMDONE);
    EXPECT_EQ(bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_STMDONE, 0u);
    EXPECT_EQ(mdio_read_reg(bus, 1, 3), 0xC0A1u) << "PHYID2: LAN83C185 rev 1";
    EXPECT_EQ(mdio_read_reg(bus, 1, 0), 0x3100u) << "BMCR: AN, 100, full";
    EXPECT_EQ(mdio_read_reg(bus, 1, 1), 0x782Du) << "BMSR: link up, AN complete";
    EXPECT_EQ(mdio_read_reg(bus, 1, 4), 0x01E1u);
    EXPECT_EQ(mdio_read_reg(bus, 1, 5), 0x41E1u) << "ANLPAR: partner 10/100 half/full, ACK";
    EXPECT_EQ(mdio_read_reg(bus, 1, 31) & 0x101C, 0x1018u) << "100 full, autodone";
    EXPECT_EQ(mdio_read_reg(bus, 2, 1), 0xFFFFu) << "no PHY at address 2";

    // Without preamble: 32 MDC periods.
    const sc_time t1 = sc_time_stamp();
    bus.w(EMAC_STAADD, 1 << 11 | 1 << 6 | EMAC_STAADD_STADISPRE | EMAC_STAADD_STABUSY);
    wait(sc_time(12800, SC_NS) - sc_time(1, SC_PS));
    EXPECT_TRUE(bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY);
    wait(1, SC_PS);
    EXPECT_FALSE(bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY);
    EXPECT_EQ(sc_time_stamp() - t1, sc_time(12800, SC_NS));

    // The transfer-done interrupt (STAIE) on IRQ_PERIPHERAL_ERROR.
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_STMDONE);
    bus.w(EMAC_STAADD, 1 << 11 | 1 << 6 | EMAC_STAADD_STAIE | EMAC_STAADD_STABUSY);
    EXPECT_FALSE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    wait(25600, SC_NS);
    EXPECT_TRUE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_STMDONE);
    EXPECT_FALSE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    bus.w(EMAC_STAADD, 0);

    // Link down from C++ (the organism's fault), seen through MDIO: the
    // latched-low link bit, the link-down interrupt flag; then up again
    // after autonegotiation (1 ms).
    mdio_write_reg(bus, 1, 30, 0x0050);  // IM: link down, AN done
    a.emac.phy.set_cable(false);
    EXPECT_FALSE(a.emac.phy.link_up());
    EXPECT_EQ(bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_PHYINT, EMAC_SYSTAT_PHYINT);
    EXPECT_EQ(mdio_read_reg(bus, 1, 1), 0x7809u) << "no link, AN not complete";
    EXPECT_EQ(mdio_read_reg(bus, 1, 29), 0x0010u) << "ISF: link down";
    EXPECT_EQ(mdio_read_reg(bus, 1, 29), 0x0000u) << "read to clear";
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_PHYINT);
    EXPECT_EQ(bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_PHYINT, 0u);
    a.emac.phy.set_cable(true);
    wait(sc_time(1, SC_MS) - sc_time(1, SC_NS));
    EXPECT_FALSE(a.emac.phy.link_up());
    wait(1, SC_NS);
    EXPECT_TRUE(a.emac.phy.link_up());
    EXPECT_EQ(mdio_read_reg(bus, 1, 1), 0x782Du);
    EXPECT_EQ(mdio_read_reg(bus, 1, 29) & 0x0050, 0x0040u) << "ISF: AN done";
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_PHYINT);
    // A drop nobody read in time still shows once (BMSR link latches low).
    a.emac.phy.set_cable(false);
    a.emac.phy.set_cable(true);
    wait(1, SC_MS);
    EXPECT_EQ(mdio_read_reg(bus, 1, 1), 0x7829u) << "link bit latched low";
    EXPECT_EQ(mdio_read_reg(bus, 1, 1), 0x782Du);
    EXPECT_EQ(mdio_read_reg(bus, 1, 29) & 0x0050, 0x0050u) << "ISF: link down, AN done";
    bus.w(EMAC_SYSTAT, EMAC_SYSTAT_PHYINT);
    EXPECT_FALSE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    mdio_write_reg(bus, 1, 30, 0);
  }

  void mdio_write_reg(Bus& bus, unsigned phy, unsigned reg, uint16_t v) {
    bus.w(EMAC_STADAT, v);
    bus.w(EMAC_STAADD, phy << 11 | reg << 6 | EMAC_STAADD_STAOP | EMAC_STAADD_STABUSY);
    while (bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY) wait(100, SC_NS);
  }

  // --- internal loopback: frames of several sizes, TX DMA -> RX DMA ---------
  void loopback() {
    Side& s = a;
    s.set_mac(kMacA);
    s.bus.w(EMAC_MMC_CTL, EMAC_MMC_RSTC | EMAC_MMC_CROLL | EMAC_MMC_MMCE);
    s.bus.w(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | EMAC_SYSCTL_RXCKS | 19 << 8);
    s.setup_rx();
    const std::vector<size_t> payloads = {20, 46, 100, 333, 1000, 1500};
    std::vector<std::vector<uint8_t>> frames;
    for (size_t k = 0; k < payloads.size(); ++k) {
      const auto& dest = k == 2 ? kBroadcast : kMacA;
      frames.push_back(make_frame(dest, kMacA, 0x0800, payloads[k], uint8_t(k)));
    }
    s.queue_tx(frames);
    s.bus.w(EMAC_OPMODE, EMAC_OPMODE_LB | EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE |
                             EMAC_OPMODE_TE);
    wait(2, SC_MS);
    EXPECT_EQ(s.dma.ch[DMA_PMAP_EMAC_TX].done_units, payloads.size());
    EXPECT_EQ(s.dma.ch[DMA_PMAP_EMAC_RX].done_units, payloads.size());
    for (size_t k = 0; k < frames.size(); ++k) {
      const std::vector<uint8_t> wire = on_wire(frames[k]);
      const uint32_t n = uint32_t(wire.size());
      // TX status: complete, OK, frame length on the wire (with FCS).
      uint32_t tx = EMAC_TX_COMP | EMAC_TX_OK | n << EMAC_TX_FRLEN_SHIFT;
      if (k == 2) tx |= EMAC_TX_BROAD;
      EXPECT_EQ(s.tx_status(unsigned(k)), tx) << "frame " << k;
      // RX status word, bit by bit.
      uint32_t rx = n | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT;
      if (k == 2) rx |= EMAC_RX_BROAD;
      EXPECT_EQ(s.rx_status(unsigned(k)), rx) << "frame " << k;
      // RXDWA: a zero halfword, then the frame with its FCS.
      EXPECT_EQ(s.rx_bytes(unsigned(k), 2, 0), std::vector<uint8_t>({0, 0}));
      EXPECT_EQ(s.rx_bytes(unsigned(k), n), wire) << "frame " << k;
      // RXCKS: IP header (bytes 14-33) and payload (34..FCS) sums of
      // little-endian halfwords.
      uint32_t hs = 0, ps = 0;
      for (size_t i = 14; i < 34; i += 2) hs += wire[i] | wire[i + 1] << 8;
      for (size_t i = 34; i < n; i += 2) ps += wire[i] | (i + 1 < n ? wire[i + 1] << 8 : 0);
      while (hs >> 16) hs = (hs & 0xFFFF) + (hs >> 16);
      while (ps >> 16) ps = (ps & 0xFFFF) + (ps >> 16);
      EXPECT_EQ(s.dma.word(rx_status_area(unsigned(k))), hs | ps << 16) << "frame " << k;
    }
    EXPECT_EQ(s.bus.r(EMAC_RXC_OK), 6u);
    EXPECT_EQ(s.bus.r(EMAC_TXC_OK), 6u);
    EXPECT_EQ(s.bus.r(EMAC_RXC_BROAD), 1u);
    EXPECT_EQ(s.bus.r(EMAC_RXC_UNICST), 5u);
    EXPECT_EQ(s.bus.r(EMAC_RXC_EQ64), 2u) << "20 and 46 payload bytes: 64 on the wire";
    EXPECT_EQ(s.bus.r(EMAC_RXC_GE1024), 1u) << "1518 bytes";
    EXPECT_EQ(s.bus.r(EMAC_RXC_LT128), 1u) << "118 bytes";
    EXPECT_EQ(s.bus.r(EMAC_RXC_FCS), 0u);
    EXPECT_EQ(s.emac.stats().tx_frames, 6u);
    EXPECT_EQ(b.emac.port.frames_received(), 0u) << "loopback stays inside the MAC";
    // Frames are 960 ns (IFG at 100 Mbit/s) apart at least: the second
    // frame's DMA starts after the first's status write.
    const auto& ends = s.dma.ch[DMA_PMAP_EMAC_TX].unit_ends;
    ASSERT_EQ(ends.size(), 2 * payloads.size());
    s.bus.w(EMAC_OPMODE, 0);
    rx_next = unsigned(frames.size());
  }
  unsigned rx_next = 0;

  // Sends one frame from b to a and waits for it.
  void send_b_to_a(const std::vector<uint8_t>& frame) {
    b.queue_tx({frame});
    wait(300, SC_US);
  }

  // --- address filter (frames from b over the wire to a) ---------------------
  void filters() {
    b.set_mac(kMacB);
    b.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_TE);
    a.bus.w(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | 19 << 8);
    a.setup_rx();
    rx_next = 0;
    a.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE);
    auto expect_delivered = [this](const std::vector<uint8_t>& f, uint32_t extra,
                                   const char* what) {
      const std::vector<uint8_t> wire = on_wire(f);
      const uint32_t n = uint32_t(wire.size());
      EXPECT_EQ(a.rx_status(rx_next), n | EMAC_RX_COMP | extra) << what;
      EXPECT_EQ(a.rx_bytes(rx_next, n), wire) << what;
      ++rx_next;
    };
    auto expect_filtered = [this](const char* what) {
      EXPECT_EQ(a.rx_status(rx_next), 0u) << what << ": nothing written";
      EXPECT_EQ(a.dma.word(rx_buffer(rx_next)), 0xEEEEEEEEu) << what;
    };
    const uint32_t good = EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT;

    auto f1 = make_frame(kMacA, kMacB, 0x0800, 80, 1);
    send_b_to_a(f1);
    expect_delivered(f1, good, "unicast to a");

    const std::vector<uint8_t> other = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x43};
    const uint64_t filtered = a.emac.stats().rx_filtered;
    send_b_to_a(make_frame(other, kMacB, 0x0800, 80, 2));
    expect_filtered("unicast to another station");
    EXPECT_EQ(a.emac.stats().rx_filtered, filtered + 1);

    auto f3 = make_frame(kBroadcast, kMacB, 0x0806, 28, 3);
    send_b_to_a(f3);
    expect_delivered(f3, good | EMAC_RX_BROAD, "broadcast");

    // Multicast: the hash bin of 01:00:5E:00:00:01 set, another's not.
    const std::vector<uint8_t> group = {0x01, 0x00, 0x5E, 0x00, 0x00, 0x01};
    const std::vector<uint8_t> group2 = {0x01, 0x00, 0x5E, 0x00, 0x00, 0x02};
    const unsigned bin = linux_hash_bin(group.data());
    ASSERT_EQ(Emac::hash_bin(group.data()), bin);
    ASSERT_NE(linux_hash_bin(group2.data()), bin);
    a.bus.w(bin & 32 ? EMAC_HASHHI : EMAC_HASHLO, 1u << (bin & 31));
    a.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_HM | EMAC_OPMODE_RE);
    auto f4 = make_frame(group, kMacB, 0x0800, 60, 4);
    send_b_to_a(f4);
    expect_delivered(f4, good | EMAC_RX_MULTI, "multicast hash hit");
    send_b_to_a(make_frame(group2, kMacB, 0x0800, 60, 5));
    expect_filtered("multicast hash miss");

    // Promiscuous: the other station's frame and the missed group pass.
    a.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_PR | EMAC_OPMODE_RE);
    auto f6 = make_frame(other, kMacB, 0x0800, 70, 6);
    send_b_to_a(f6);
    expect_delivered(f6, good, "promiscuous");

    // Receive-all: a frame failing the filter is delivered, marked.
    a.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RAF | EMAC_OPMODE_RE);
    auto f7 = make_frame(other, kMacB, 0x0800, 70, 7);
    send_b_to_a(f7);
    expect_delivered(f7, EMAC_RX_TYPE | EMAC_RX_ADDR, "receive-all, filter failed");
    a.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE);
  }

  // --- bad FCS: counted, status, dropped (no memory write) -------------------
  void bad_fcs() {
    const uint32_t fcs_before = a.bus.r(EMAC_RXC_FCS);
    a.bus.w(EMAC_RX_STKY, 0xFFFFFFFF);
    a.bus.w(EMAC_RX_IRQE, EMAC_RX_CRC);
    // b sends with DTXCRC and a wrong FCS of its own.
    auto f = make_frame(kMacA, kMacB, 0x0800, 46, 9);
    f.insert(f.end(), {0xDE, 0xAD, 0xBE, 0xEF});
    b.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_DTXCRC | EMAC_OPMODE_TE);
    send_b_to_a(f);
    EXPECT_EQ(a.bus.r(EMAC_RXC_FCS), fcs_before + 1);
    EXPECT_EQ(a.bus.r(EMAC_RX_STAT),
              64u | EMAC_RX_COMP | EMAC_RX_CRC | EMAC_RX_TYPE | EMAC_RX_ACCEPT);
    EXPECT_EQ(a.bus.r(EMAC_RX_STKY) & (EMAC_RX_CRC | EMAC_RX_OK), EMAC_RX_CRC);
    EXPECT_TRUE(a.bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_RXFSINT);
    EXPECT_TRUE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    EXPECT_EQ(a.rx_status(rx_next), 0u) << "dropped: no status written";
    EXPECT_EQ(a.dma.word(rx_buffer(rx_next)), 0xEEEEEEEEu) << "dropped: no data written";
    a.bus.w(EMAC_RX_STKY, EMAC_RX_CRC);
    EXPECT_FALSE(a.irq.level[IRQ_PERIPHERAL_ERROR]);
    a.bus.w(EMAC_RX_IRQE, 0);
    // A frame corrupted on the link (EthFrame::fcs_error) is dropped alike.
    EthFrame bad;
    bad.bytes = on_wire(make_frame(kMacA, kMacB, 0x0800, 50, 10));
    bad.start = sc_time_stamp();
    bad.serialization = ethernet::serialization(bad.bytes.size(), 100);
    bad.fcs_error = true;
    bad.origin = "test";
    a.emac.port.receive(bad);
    wait(20, SC_US);
    EXPECT_EQ(a.bus.r(EMAC_RXC_FCS), fcs_before + 2);
    EXPECT_EQ(a.rx_status(rx_next), 0u);
    // The next good frame takes the same buffer.
    b.bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_TE);
    auto g = make_frame(kMacA, kMacB, 0x0800, 46, 11);
    send_b_to_a(g);
    EXPECT_EQ(a.rx_status(rx_next),
              64u | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT);
    ++rx_next;
  }

  // --- timing over the wire: arrival = start + serialization + propagation ---
  void wire_timing() {
    EXPECT_EQ(wire.propagation(), sc_time(10, SC_NS));
    auto& btx = b.dma.ch[DMA_PMAP_EMAC_TX];
    auto& arx = a.dma.ch[DMA_PMAP_EMAC_RX];
    // Two back-to-back frames at 100 Mbit/s.
    auto f1 = make_frame(kMacA, kMacB, 0x0800, 100, 12);  // 118 bytes on the wire
    auto f2 = make_frame(kMacA, kMacB, 0x0800, 46, 13);   // 64
    const size_t units_before = btx.unit_ends.size(), rx_before = arx.first_access.size();
    const sc_time t0 = sc_time_stamp();
    b.queue_tx({f1, f2});
    wait(200, SC_US);
    ASSERT_EQ(btx.unit_ends.size(), units_before + 4);
    ASSERT_EQ(arx.first_access.size(), rx_before + 4);
    // Frame 1 starts when its DMA is done: 2 + 114 bytes = 29 words, 290 ns.
    const sc_time start1 = btx.unit_ends[units_before];
    EXPECT_EQ(start1, t0 + sc_time(290, SC_NS));
    const sc_time ser1 = sc_time(80, SC_NS) * double(8 + 118);
    EXPECT_EQ(arx.first_access[rx_before], start1 + ser1 + sc_time(10, SC_NS));
    // Frame 2 waits for the inter-frame gap (12 bytes, 960 ns).
    const sc_time start2 = start1 + ser1 + sc_time(960, SC_NS);
    const sc_time ser2 = sc_time(80, SC_NS) * double(8 + 64);
    EXPECT_EQ(arx.first_access[rx_before + 2], start2 + ser2 + sc_time(10, SC_NS));
    EXPECT_EQ(a.rx_status(rx_next),
              118u | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT);
    rx_next += 2;

    // At 10 Mbit/s (b's PHY forced to 10 full): 800 ns per byte.
    mdio_write_reg(b.bus, 1, 0, 0x0100);
    EXPECT_EQ(b.emac.phy.speed_mbps(), 10u);
    const size_t u2 = btx.unit_ends.size(), r2 = arx.first_access.size();
    const sc_time t1 = sc_time_stamp();
    b.queue_tx({f2});
    wait(300, SC_US);
    const sc_time start3 = btx.unit_ends[u2];
    EXPECT_EQ(start3, t1 + sc_time(160, SC_NS));  // 2 + 60 bytes -> 16 words
    EXPECT_EQ(arx.first_access[r2],
              start3 + sc_time(800, SC_NS) * double(8 + 64) + sc_time(10, SC_NS));
    rx_next += 1;
    mdio_write_reg(b.bus, 1, 0, 0x3100);
  }

  // --- link down (the organism's fault), RX overrun, DMA direction error ----
  void faults() {
    auto f = make_frame(kMacA, kMacB, 0x0800, 46, 30);
    // b's cable out: its frame is lost in the PHY; TX still completes.
    const uint64_t got_before = a.emac.port.frames_received();
    b.emac.phy.set_cable(false);
    send_b_to_a(f);
    EXPECT_EQ(b.emac.stats().tx_lost, 1u);
    EXPECT_EQ(b.tx_status(0), EMAC_TX_COMP | EMAC_TX_OK | 64u << EMAC_TX_FRLEN_SHIFT);
    EXPECT_EQ(a.emac.port.frames_received(), got_before);
    b.emac.phy.set_cable(true);
    // a's link down: the frame reaches its port, the PHY drops it.
    a.emac.phy.set_cable(false);
    wait(1, SC_MS);  // b's autonegotiation
    ASSERT_TRUE(b.emac.phy.link_up());
    const uint64_t delivered = a.emac.stats().rx_frames;
    send_b_to_a(f);
    EXPECT_EQ(a.emac.stats().rx_no_link, 1u);
    EXPECT_EQ(a.emac.stats().rx_frames, delivered);
    a.emac.phy.set_cable(true);
    wait(1, SC_MS);
    // No RX work unit ready (the channel stopped): lost with DMAO.
    a.dma.ch[DMA_PMAP_EMAC_RX].active = false;
    const uint32_t ovf = a.bus.r(EMAC_RXC_DMAOVF);
    send_b_to_a(f);
    EXPECT_EQ(a.bus.r(EMAC_RX_STAT),
              64u | EMAC_RX_COMP | EMAC_RX_DMAO | EMAC_RX_TYPE | EMAC_RX_ACCEPT);
    EXPECT_EQ(a.bus.r(EMAC_RXC_DMAOVF), ovf + 1);
    EXPECT_EQ(a.emac.stats().rx_overruns, 1u);
    // TX channel running a memory-write unit where a frame belongs.
    b.bus.w(EMAC_SYSTAT, 0xFF);
    b.dma.put_desc(kTxRegion, kTxRegion, kTxRegion + 32, kRxA);
    b.dma.start(DMA_PMAP_EMAC_TX, kTxRegion);
    wait(1, SC_US);
    EXPECT_TRUE(b.bus.r(EMAC_SYSTAT) & EMAC_SYSTAT_TXDMAERR);
    EXPECT_TRUE(b.irq.level[IRQ_PERIPHERAL_ERROR]);
    b.bus.w(EMAC_SYSTAT, EMAC_SYSTAT_TXDMAERR);
    EXPECT_FALSE(b.irq.level[IRQ_PERIPHERAL_ERROR]);
  }

  // --- frames meeting at one port at the same time: (end, origin) order ------
  void equal_times() {
    auto f1 = on_wire(make_frame(kMacA, kMacB, 0x0800, 50, 20));
    auto f2 = on_wire(make_frame(kMacA, kMacB, 0x0800, 50, 21));
    const sc_time start = sc_time_stamp() + sc_time(1, SC_US);
    EthFrame z{f1, start, ethernet::serialization(f1.size(), 100), false, "z_port"};
    EthFrame y{f2, start, ethernet::serialization(f2.size(), 100), false, "y_port"};
    a.emac.port.receive(z);  // handed over first, ordered second
    a.emac.port.receive(y);
    wait(50, SC_US);
    EXPECT_EQ(a.rx_bytes(rx_next, f2.size()), f2) << "y_port first";
    EXPECT_EQ(a.rx_bytes(rx_next + 1, f1.size()), f1);
    rx_next += 2;
  }
};

TEST(Emac, MdioLoopbackFiltersFcsWireTiming) {
  Bench bench("bench");
  sc_start(20, SC_MS);
  EXPECT_TRUE(bench.finished);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
