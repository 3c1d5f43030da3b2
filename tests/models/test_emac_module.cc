// The EMAC in the BF537 module with the real DMA controller, programmed as
// Linux's bfin_mac.c does (setup_system_regs, desc_list_init,
// bfin_mac_hard_start_xmit): internal loopback of frames through DMA
// channels 2 (TX) and 1 (RX), status words in memory, IRQ_MAC_RX through
// the RX channel's DMA_DONE; then two modules on an EthernetWire: a frame
// reaches the other module's EMAC at start + serialization + propagation.
// The cores are held: the test is the firmware.
#include <gtest/gtest.h>

#include <cstring>
#include <systemc>

#include "mmr_initiator.h"
#include "orgsim/bf537.h"
#include "orgsim/models/emac/ethernet_port.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using namespace orgsim::models;
using orgsim::test::MmrInitiator;

namespace {

constexpr uint32_t kRing = BF537_L1_DATA_B;            // RX descriptors + buffers
constexpr uint32_t kTxRing = BF537_L1_DATA_A;          // TX descriptors + buffers
constexpr unsigned kRxN = 4, kTxN = 4, kSlot = 0x640;  // PKT_BUF_SZ 1580 + descriptors
constexpr uint16_t kNd6 = 6 << NDSIZE_SHIFT;

uint32_t dma_reg(unsigned ch, uint32_t off) { return DMA0_BASE + ch * DMA_CHANNEL_STRIDE + off; }

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Bf537Module module{"module"};
  Bf537Module module2{"module2"};
  MmrInitiator cpu{"cpu"};
  MmrInitiator cpu2{"cpu2"};
  EthernetWire wire{"wire", module.emac.port, module2.emac.port};
  bool finished = false;

  explicit Bench(sc_module_name n) : sc_module(n) {
    cpu.socket.bind(module.bus.target);
    cpu2.socket.bind(module2.bus.target);
    for (Bf537Module* m : {&module, &module2}) {
      m->core.hold();
      // CCLK 500 MHz, SCLK 100 MHz, as ELF loading presets them.
      m->pll.preset(20 << PLL_CTL_MSEL_SHIFT, 0x0005);
    }
    SC_THREAD(run);
  }

  Bf537Module* mod = &module;  // the module host() and desc() work on
  uint8_t* host(uint32_t a) { return mod->host_pointer(a, 4); }
  void put32(uint32_t a, uint32_t v) { std::memcpy(host(a), &v, 4); }
  void put16(uint32_t a, uint16_t v) { std::memcpy(host(a), &v, 2); }
  uint32_t get32(uint32_t a) {
    uint32_t v;
    std::memcpy(&v, host(a), 4);
    return v;
  }
  // struct dma_descriptor { next; start; config; x_count; } (NDSIZE 6).
  void desc(uint32_t a, uint32_t next, uint32_t start, uint16_t config) {
    put32(a, next);
    put32(a + 4, start);
    put16(a + 8, config);
    put16(a + 10, 0);
  }
  static uint32_t rx_a(unsigned k) { return kRing + k * kSlot; }
  static uint32_t rx_status(unsigned k) { return rx_a(k) + 24; }
  static uint32_t rx_data(unsigned k) { return rx_a(k) + 32; }  // skb->data - 2
  static uint32_t tx_a(unsigned k) { return kTxRing + k * kSlot; }
  static uint32_t tx_status(unsigned k) { return tx_a(k) + 24; }
  static uint32_t tx_packet(unsigned k) { return tx_a(k) + 32; }

  void run() {
    // setup_system_regs: RXDWA, MMC reset with roll-over (and counting on),
    // DMA1/2 X_COUNT 0, X_MODIFY 4.
    cpu.write32(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | 19 << EMAC_SYSCTL_MDCDIV_SHIFT);
    cpu.write32(EMAC_MMC_CTL, EMAC_MMC_RSTC | EMAC_MMC_CROLL | EMAC_MMC_MMCE);
    for (unsigned ch : {1u, 2u}) {
      cpu.write16(dma_reg(ch, DMA_X_COUNT), 0);
      cpu.write16(dma_reg(ch, DMA_X_MODIFY), 4);
      cpu.write16(dma_reg(ch, DMA_Y_COUNT), 0);
      cpu.write16(dma_reg(ch, DMA_Y_MODIFY), 0);
    }
    const std::vector<uint8_t> mac = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x41};
    cpu.write32(EMAC_ADDRLO, mac[0] | mac[1] << 8 | mac[2] << 16 | uint32_t(mac[3]) << 24);
    cpu.write32(EMAC_ADDRHI, mac[4] | mac[5] << 8);

    // desc_list_init: the RX ring (a: frame, b: status with DI_EN) ...
    for (unsigned k = 0; k < kRxN; ++k) {
      desc(rx_a(k), rx_a(k) + 12, rx_data(k), DMAEN | WNR | WDSIZE_32 | kNd6 | FLOW_LARGE);
      desc(rx_a(k) + 12, rx_a((k + 1) % kRxN), rx_status(k),
           DMAEN | WNR | WDSIZE_32 | DI_EN | kNd6 | FLOW_LARGE);
      put32(rx_status(k), 0);
    }
    // ... and the TX ring (a without DMAEN until a packet is queued).
    for (unsigned k = 0; k < kTxN; ++k) {
      desc(tx_a(k), tx_a(k) + 12, tx_packet(k), WDSIZE_32 | kNd6 | FLOW_LARGE);
      desc(tx_a(k) + 12, tx_a((k + 1) % kTxN), tx_status(k),
           DMAEN | WNR | WDSIZE_32 | kNd6 | FLOW_LARGE);
    }
    // bfin_mac_enable: RX DMA, then OPMODE (here with internal loopback).
    cpu.write32(dma_reg(1, DMA_NEXT_DESC_PTR), rx_a(0));
    cpu.write16(dma_reg(1, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | kNd6 | FLOW_LARGE);
    cpu.write32(EMAC_OPMODE,
                EMAC_OPMODE_LB | EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE);

    // bfin_mac_hard_start_xmit, three packets queued before the DMA starts.
    const std::vector<size_t> lengths = {60, 100, 1514};
    std::vector<std::vector<uint8_t>> frames;
    for (unsigned k = 0; k < lengths.size(); ++k) {
      std::vector<uint8_t> f(mac);
      f.insert(f.end(), mac.begin(), mac.end());
      f.push_back(0x88);
      f.push_back(0xB5);  // local experimental EtherType
      while (f.size() < lengths[k]) f.push_back(uint8_t(k * 31 + f.size()));
      frames.push_back(f);
      put16(tx_packet(k), uint16_t(f.size()));
      std::memcpy(host(tx_packet(k) + 2), f.data(), f.size());
      put32(tx_status(k), 0);
      put16(tx_a(k) + 8, DMAEN | WDSIZE_32 | kNd6 | FLOW_LARGE);
    }
    cpu.write32(dma_reg(2, DMA_NEXT_DESC_PTR), tx_a(0));
    cpu.write16(dma_reg(2, DMA_CONFIG), DMAEN | WDSIZE_32 | kNd6 | FLOW_LARGE);
    cpu.write32(EMAC_OPMODE, cpu.read32(EMAC_OPMODE) | EMAC_OPMODE_TE);
    EXPECT_TRUE(cpu.read16(dma_reg(2, DMA_IRQ_STATUS)) & DMA_RUN);

    wait(1, SC_MS);
    for (unsigned k = 0; k < frames.size(); ++k) {
      std::vector<uint8_t> wire = frames[k];
      ethernet::append_fcs(wire);
      const uint32_t n = uint32_t(wire.size());
      EXPECT_EQ(get32(tx_status(k)), EMAC_TX_COMP | EMAC_TX_OK | n << EMAC_TX_FRLEN_SHIFT)
          << "frame " << k;
      EXPECT_EQ(get32(rx_status(k)), n | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT)
          << "frame " << k;
      // The length bfin_mac_rx hands up: FRLEN - FCS, at skb->data.
      const uint8_t* p = host(rx_data(k) + 2);
      EXPECT_EQ(std::vector<uint8_t>(p, p + n), wire) << "frame " << k;
    }
    EXPECT_EQ(get32(rx_status(3)), 0u) << "three frames only";
    // TX stopped at the fourth descriptor (DMAEN clear); RX waits at its
    // fourth pair; the RX channel's DMA_DONE is IRQ_MAC_RX.
    EXPECT_FALSE(cpu.read16(dma_reg(2, DMA_IRQ_STATUS)) & DMA_RUN);
    EXPECT_EQ(cpu.read16(dma_reg(1, DMA_IRQ_STATUS)) & (DMA_DONE | DMA_RUN), DMA_DONE | DMA_RUN);
    EXPECT_TRUE(module.sic.isr() & (1u << IRQ_MAC_RX));
    EXPECT_FALSE(module.sic.isr() & (1u << IRQ_MAC_TX)) << "Linux's TX descriptors have no DI_EN";
    // bfin_mac_interrupt acknowledges.
    cpu.write16(dma_reg(1, DMA_IRQ_STATUS), DMA_DONE | DMA_ERR);
    EXPECT_FALSE(module.sic.isr() & (1u << IRQ_MAC_RX));
    EXPECT_EQ(cpu.read32(EMAC_RXC_OK), 3u);
    EXPECT_EQ(cpu.read32(EMAC_TXC_OK), 3u);
    EXPECT_EQ(cpu.read32(EMAC_RXC_OCTET), 64u + 104u + 1518u);
    two_modules(frames);
    uboot_style();
    finished = true;
  }

  // U-Boot's bfin_mac.c layout (ADI_ETHER_BUFFER: two NDSIZE 5 descriptors,
  // FrmData, pNext, pPrev, IPHdrChksum, IPPayloadChksum, StatusWord) with
  // RXDWA | RXCKS, TX status descriptor FLOW stop, in internal loopback.
  void uboot_style() {
    mod = &module;
    // bfin_EMAC_halt, then bfin_EMAC_init.
    cpu.write32(EMAC_OPMODE, 0);
    cpu.write16(dma_reg(1, DMA_CONFIG), 0);
    cpu.write16(dma_reg(2, DMA_CONFIG), 0);
    cpu.write32(EMAC_SYSCTL,
                EMAC_SYSCTL_RXDWA | EMAC_SYSCTL_RXCKS | 19 << EMAC_SYSCTL_MDCDIV_SHIFT);
    const uint32_t rxb = BF537_L1_DATA_B + 0x3000, rxf = rxb + 44;
    const uint32_t txb = BF537_L1_DATA_A + 0x3000, txf = txb + 44;
    const uint16_t nd5 = 5 << NDSIZE_SHIFT;
    desc(rxb, rxb + 12, rxf, DMAEN | WNR | WDSIZE_32 | nd5 | FLOW_LARGE);
    desc(rxb + 12, rxb, rxb + 36, DMAEN | WNR | WDSIZE_32 | DI_EN | nd5 | FLOW_LARGE);
    put32(rxb + 24, rxf);
    put32(rxb + 36, 0);
    put32(rxb + 40, 0);
    desc(txb, txb + 12, txf, DMAEN | WDSIZE_32 | nd5 | FLOW_LARGE);
    desc(txb + 12, txb, txb + 40, DMAEN | WNR | WDSIZE_32 | DI_EN);
    put32(txb + 40, 0);
    cpu.write16(dma_reg(1, DMA_IRQ_STATUS), DMA_DONE | DMA_ERR);
    cpu.write32(dma_reg(1, DMA_NEXT_DESC_PTR), rxb);
    cpu.write16(dma_reg(1, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | nd5 | FLOW_LARGE);
    cpu.write32(EMAC_OPMODE, EMAC_OPMODE_ASTP | EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF |
                                 EMAC_OPMODE_RE | EMAC_OPMODE_LB);
    // bfin_EMAC_send: an IPv4 frame to ourselves.
    const std::vector<uint8_t> mac = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x41};
    std::vector<uint8_t> f(mac);
    f.insert(f.end(), mac.begin(), mac.end());
    f.insert(f.end(), {0x08, 0x00, 0x45, 0x00, 0x00, 0x56, 0x12, 0x34, 0x00, 0x00, 0x40,
                       0x11, 0x00, 0x00, 0xC0, 0xA8, 0x00, 0x29, 0xC0, 0xA8, 0x00, 0x2A});
    while (f.size() < 100) f.push_back(uint8_t(f.size() * 3));
    put16(txf, uint16_t(f.size()));
    std::memcpy(host(txf + 2), f.data(), f.size());
    cpu.write32(dma_reg(2, DMA_NEXT_DESC_PTR), txb);
    cpu.write16(dma_reg(2, DMA_CONFIG), DMAEN | WDSIZE_32 | nd5 | FLOW_LARGE);
    cpu.write32(EMAC_OPMODE, cpu.read32(EMAC_OPMODE) | EMAC_OPMODE_TE);
    wait(100, SC_US);

    std::vector<uint8_t> w = f;
    ethernet::append_fcs(w);
    const uint32_t n = uint32_t(w.size());
    EXPECT_EQ(get32(txb + 40) & EMAC_TX_COMP, EMAC_TX_COMP) << "bfin_EMAC_send polls TX_COMP";
    const uint32_t st = get32(rxb + 40);
    EXPECT_EQ(st, n | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE | EMAC_RX_ACCEPT);
    // bfin_EMAC_recv: length = FRLEN - 4 bytes at FrmData->Dest (FrmData + 2).
    const uint8_t* p = host(rxf + 2);
    EXPECT_EQ(std::vector<uint8_t>(p, p + (st & EMAC_RX_FRLEN_MASK) - 4), f);
    uint32_t hs = 0, ps = 0;
    for (size_t i = 14; i < 34; i += 2) hs += w[i] | w[i + 1] << 8;
    for (size_t i = 34; i < n; i += 2) ps += w[i] | (i + 1 < n ? w[i + 1] << 8 : 0);
    while (hs >> 16) hs = (hs & 0xFFFF) + (hs >> 16);
    while (ps >> 16) ps = (ps & 0xFFFF) + (ps >> 16);
    EXPECT_EQ(get32(rxb + 36), hs | ps << 16) << "IPHdrChksum, IPPayloadChksum";
    EXPECT_TRUE(cpu.read16(dma_reg(1, DMA_IRQ_STATUS)) & DMA_DONE);
    EXPECT_TRUE(cpu.read16(dma_reg(2, DMA_IRQ_STATUS)) & DMA_DONE) << "TX status DI_EN";
    EXPECT_FALSE(cpu.read16(dma_reg(2, DMA_IRQ_STATUS)) & DMA_RUN) << "FLOW stop";
  }

  // module sends two frames back to back to module2 over the wire.
  void two_modules(const std::vector<std::vector<uint8_t>>& frames) {
    struct Seen {
      EthFrame frame;
      sc_time at;
      uint32_t status;
    };
    std::vector<EthFrame> sent;
    std::vector<Seen> got;
    module.emac.on_transmit = [&](const EthFrame& f) { sent.push_back(f); };
    module2.emac.on_receive = [&](const EthFrame& f, uint32_t st, const sc_time& at) {
      got.push_back({f, at, st});
    };
    // module2: station address of the frames, RX ring, receive on.
    mod = &module2;
    const std::vector<uint8_t> mac = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x41};
    cpu2.write32(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | 19 << EMAC_SYSCTL_MDCDIV_SHIFT);
    cpu2.write16(dma_reg(1, DMA_X_COUNT), 0);
    cpu2.write16(dma_reg(1, DMA_X_MODIFY), 4);
    cpu2.write32(EMAC_ADDRLO, mac[0] | mac[1] << 8 | mac[2] << 16 | uint32_t(mac[3]) << 24);
    cpu2.write32(EMAC_ADDRHI, mac[4] | mac[5] << 8);
    for (unsigned k = 0; k < kRxN; ++k) {
      desc(rx_a(k), rx_a(k) + 12, rx_data(k), DMAEN | WNR | WDSIZE_32 | kNd6 | FLOW_LARGE);
      desc(rx_a(k) + 12, rx_a((k + 1) % kRxN), rx_status(k),
           DMAEN | WNR | WDSIZE_32 | DI_EN | kNd6 | FLOW_LARGE);
      put32(rx_status(k), 0);
    }
    cpu2.write32(dma_reg(1, DMA_NEXT_DESC_PTR), rx_a(0));
    cpu2.write16(dma_reg(1, DMA_CONFIG), DMAEN | WNR | WDSIZE_32 | kNd6 | FLOW_LARGE);
    cpu2.write32(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE);
    // module: frames 0 and 1 of the loopback set again, now to the wire.
    mod = &module;
    cpu.write32(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_TE);
    for (unsigned k = 0; k < 2; ++k) {
      put16(tx_packet(k), uint16_t(frames[k].size()));
      std::memcpy(host(tx_packet(k) + 2), frames[k].data(), frames[k].size());
      put32(tx_status(k), 0);
      put16(tx_a(k) + 8, DMAEN | WDSIZE_32 | kNd6 | FLOW_LARGE);
    }
    put16(tx_a(2) + 8, WDSIZE_32 | kNd6 | FLOW_LARGE);  // the chain ends here
    cpu.write32(dma_reg(2, DMA_NEXT_DESC_PTR), tx_a(0));
    cpu.write16(dma_reg(2, DMA_CONFIG), DMAEN | WDSIZE_32 | kNd6 | FLOW_LARGE);
    wait(1, SC_MS);

    ASSERT_EQ(sent.size(), 2u);
    ASSERT_EQ(got.size(), 2u);
    const sc_time prop = wire.propagation();
    EXPECT_EQ(prop, sc_time(10, SC_NS));
    for (unsigned k = 0; k < 2; ++k) {
      std::vector<uint8_t> on_wire = frames[k];
      ethernet::append_fcs(on_wire);
      EXPECT_EQ(sent[k].bytes, on_wire);
      EXPECT_EQ(sent[k].serialization, sc_time(80, SC_NS) * double(8 + on_wire.size()));
      // Arrival at module2's EMAC: start + serialization + propagation.
      EXPECT_EQ(got[k].at, sent[k].start + sent[k].serialization + prop) << "frame " << k;
      EXPECT_EQ(got[k].status, uint32_t(on_wire.size()) | EMAC_RX_COMP | EMAC_RX_OK | EMAC_RX_TYPE |
                                   EMAC_RX_ACCEPT);
      mod = &module2;
      EXPECT_EQ(get32(rx_status(k)), got[k].status);
      const uint8_t* p = host(rx_data(k) + 2);
      EXPECT_EQ(std::vector<uint8_t>(p, p + on_wire.size()), on_wire);
      mod = &module;
    }
    // The second frame waited for the first one's inter-frame gap.
    EXPECT_EQ(sent[1].start, sent[0].start + sent[0].serialization + sc_time(960, SC_NS));
    EXPECT_EQ(module2.emac.port.frames_received(), 2u);
    EXPECT_TRUE(module2.sic.isr() & (1u << IRQ_MAC_RX));
    module.emac.on_transmit = nullptr;  // they refer to this frame's locals
    module2.emac.on_receive = nullptr;
  }
};

TEST(EmacModule, LinuxStyleLoopbackThroughDmaAndTwoModulesOnAWire) {
  Bench bench("bench");
  sc_start(5, SC_MS);
  EXPECT_TRUE(bench.finished);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
