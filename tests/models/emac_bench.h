// Test bench parts for EMAC tests (test_emac, test_ethernet_link): a fake of
// the EMAC's two DMA channels (descriptor lists of large descriptors over a
// byte array, 10 ns per 32-bit word), an MMR bus initiator, and one "side"
// (EMAC + bus + DMA) with the RX ring and TX chain the Linux and U-Boot
// bfin_mac drivers build. Tests of the EMAC's side of the DMA protocol; the
// module test exercises models/dma.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <cstring>
#include <functional>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "orgsim/bf537.h"
#include "orgsim/models/emac/emac.h"

namespace orgsim::test::emac {

using namespace sc_core;
using namespace orgsim::models;

constexpr uint32_t kMemBase = 0xFF800000;
constexpr uint32_t kMemSize = 0x10000;
const sc_time kWordTime(10, SC_NS);

// Large descriptors (NDSIZE 6: NDPL NDPH SAL SAH CONFIG XCNT) in memory of its own.
class FakeDma : public EmacDma {
 public:
  FakeDma() : mem_(kMemSize, 0) {}

  struct Channel {
    bool active = false;
    uint16_t config = 0;
    uint32_t next = 0, addr = 0;
    unsigned done_units = 0;  // work units ended with DI_EN
    std::vector<sc_time> unit_ends;
    std::vector<sc_time> first_access;  // per work unit, the time of its first access
    bool touched = false;
    std::function<void(const sc_time&)> enable;
  };
  Channel ch[3];

  uint8_t* at(uint32_t addr) { return mem_.data() + (addr - kMemBase); }  // test addresses only
  uint32_t word(uint32_t addr) {
    uint32_t v;
    std::memcpy(&v, at(addr), 4);
    return v;
  }
  void put_desc(uint32_t addr, uint32_t next, uint32_t start, uint16_t config) {
    std::memcpy(at(addr), &next, 4);
    std::memcpy(at(addr + 4), &start, 4);
    std::memcpy(at(addr + 8), &config, 2);
    std::memset(at(addr + 10), 0, 2);  // X_COUNT 0
  }
  // NEXT_DESC_PTR = desc, then CONFIG with DMAEN and FLOW large.
  void start(unsigned pmap, uint32_t desc) {
    ch[pmap].next = desc;
    fetch(ch[pmap]);
    if (ch[pmap].enable) ch[pmap].enable(sc_time_stamp());
  }

  bool ready(unsigned pmap, bool to_memory) const override {
    const Channel& c = ch[pmap];
    return c.active && bool(c.config & WNR) == to_memory;
  }
  unsigned write(unsigned pmap, const uint8_t* data, unsigned bytes, const sc_time& t,
                 sc_time* done) override {
    Channel& c = ch[pmap];
    if (!ready(pmap, true)) return 0;
    note(c, t);
    bytes &= ~3u;
    std::memcpy(at(c.addr), data, bytes);
    c.addr += bytes;
    *done = t + kWordTime * double(bytes / 4);
    return bytes;
  }
  unsigned read(unsigned pmap, uint8_t* data, unsigned bytes, const sc_time& t,
                sc_time* done) override {
    Channel& c = ch[pmap];
    if (!ready(pmap, false)) return 0;
    note(c, t);
    bytes &= ~3u;
    std::memcpy(data, at(c.addr), bytes);
    c.addr += bytes;
    *done = t + kWordTime * double(bytes / 4);
    return bytes;
  }
  void end_work_unit(unsigned pmap, const sc_time& t) override {
    Channel& c = ch[pmap];
    if (!c.active) return;
    c.unit_ends.push_back(t);
    c.touched = false;
    if (c.config & DI_EN) ++c.done_units;
    if ((c.config & 0x7000) == FLOW_LARGE) {
      fetch(c);
    } else {
      c.active = false;
    }
  }
  void on_enable(unsigned pmap, std::function<void(const sc_time&)> fn) override {
    ch[pmap].enable = std::move(fn);
  }

 private:
  void note(Channel& c, const sc_time& t) {
    if (!c.touched) c.first_access.push_back(t);
    c.touched = true;
  }
  void fetch(Channel& c) {
    const uint32_t d = c.next;
    c.next = word(d);
    c.addr = word(d + 4);
    uint16_t cfg;
    std::memcpy(&cfg, at(d + 8), 2);
    c.config = cfg;
    c.active = cfg & DMAEN;
  }
  std::vector<uint8_t> mem_;
};

struct Bus : sc_module {
  tlm_utils::simple_initiator_socket<Bus> socket{"socket"};
  explicit Bus(sc_module_name n) : sc_module(n) {}
  uint32_t access(uint32_t addr, uint32_t value, bool write, unsigned width = 4,
                  tlm::tlm_response_status* st = nullptr) {
    tlm::tlm_generic_payload tx;
    tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
    tx.set_address(addr);
    tx.set_data_ptr(reinterpret_cast<unsigned char*>(&value));
    tx.set_data_length(width);
    tx.set_streaming_width(width);
    sc_time delay = SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    if (st) *st = tx.get_response_status();
    return value;
  }
  void w(uint32_t addr, uint32_t v) { access(addr, v, true); }
  uint32_t r(uint32_t addr) { return access(addr, 0, false); }
};

struct IrqProbe : IrqSink {
  bool level[32] = {};
  void set_irq(unsigned id, unsigned, bool l) override { level[id & 31] = l; }
};

inline std::vector<uint8_t> make_frame(const std::vector<uint8_t>& dest,
                                       const std::vector<uint8_t>& src, uint16_t type,
                                       size_t payload, uint8_t seed) {
  std::vector<uint8_t> f(dest);
  f.insert(f.end(), src.begin(), src.end());
  f.push_back(uint8_t(type >> 8));
  f.push_back(uint8_t(type));
  for (size_t i = 0; i < payload; ++i) f.push_back(uint8_t(seed + 7 * i));
  return f;
}

const std::vector<uint8_t> kMacA = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x41};
const std::vector<uint8_t> kMacB = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x42};
const std::vector<uint8_t> kBroadcast(6, 0xFF);

constexpr uint16_t kTxA = DMAEN | WDSIZE_32 | (6 << NDSIZE_SHIFT) | FLOW_LARGE;
constexpr uint16_t kTxB = DMAEN | WNR | WDSIZE_32 | DI_EN;  // FLOW stop (U-Boot)
constexpr uint16_t kRxA = DMAEN | WNR | WDSIZE_32 | (6 << NDSIZE_SHIFT) | FLOW_LARGE;
constexpr uint16_t kRxB = DMAEN | WNR | WDSIZE_32 | DI_EN | (6 << NDSIZE_SHIFT) | FLOW_LARGE;

// Memory layout of one side: TX descriptors from 0x0000, RX ring from 0x4000.
constexpr uint32_t kTxRegion = kMemBase, kTxSlot = 0x700;
constexpr uint32_t kRxRegion = kMemBase + 0x4000, kRxSlot = 0x700, kRxSlots = 8;
inline uint32_t rx_status_area(unsigned k) { return kRxRegion + (k % kRxSlots) * kRxSlot + 32; }
inline uint32_t rx_buffer(unsigned k) { return kRxRegion + (k % kRxSlots) * kRxSlot + 64; }

struct Side {
  Emac emac;
  Bus bus;
  FakeDma dma;
  IrqProbe irq;
  Side(const char* name, Clocks& clocks)
      : emac(name, clocks), bus((std::string(name) + "_bus").c_str()) {
    bus.socket.bind(emac.socket);
    emac.connect_dma(&dma);
    emac.status_irq.connect(&irq, IRQ_PERIPHERAL_ERROR, Emac::kStatusIrqSource);
  }
  void set_mac(const std::vector<uint8_t>& m) {
    bus.w(EMAC_ADDRLO, m[0] | m[1] << 8 | m[2] << 16 | uint32_t(m[3]) << 24);
    bus.w(EMAC_ADDRHI, m[4] | m[5] << 8);
  }
  // A ring of RX descriptor pairs as Linux's desc_list_init builds it.
  void setup_rx() {
    std::memset(dma.at(kRxRegion), 0xEE, kRxSlots * kRxSlot);
    for (unsigned k = 0; k < kRxSlots; ++k) {
      const uint32_t a = kRxRegion + k * kRxSlot, b = a + 16;
      const uint32_t next = kRxRegion + ((k + 1) % kRxSlots) * kRxSlot;
      dma.put_desc(a, b, rx_buffer(k), kRxA);
      dma.put_desc(b, next, rx_status_area(k), kRxB);
      std::memset(dma.at(rx_status_area(k)), 0, 8);
    }
    dma.start(DMA_PMAP_EMAC_RX, kRxRegion);
  }
  // Queues frames for TX (length halfword + frame), chained, last stops.
  void queue_tx(const std::vector<std::vector<uint8_t>>& frames) {
    for (size_t k = 0; k < frames.size(); ++k) {
      const uint32_t a = kTxRegion + uint32_t(k) * kTxSlot, b = a + 16;
      const uint32_t status = a + 32, buf = a + 64;
      dma.put_desc(a, b, buf, kTxA);
      const bool last = k + 1 == frames.size();
      dma.put_desc(b, a + kTxSlot, status,
                   last ? kTxB : uint16_t(kTxB | (6 << NDSIZE_SHIFT) | FLOW_LARGE));
      std::memset(dma.at(status), 0, 4);
      const uint16_t len = uint16_t(frames[k].size());
      std::memcpy(dma.at(buf), &len, 2);
      std::memcpy(dma.at(buf + 2), frames[k].data(), frames[k].size());
    }
    dma.start(DMA_PMAP_EMAC_TX, kTxRegion);
  }
  uint32_t tx_status(unsigned k) { return dma.word(kTxRegion + k * kTxSlot + 32); }
  // The status word follows the two checksums when SYSCTL.RXCKS is set.
  uint32_t rx_status(unsigned k) {
    return dma.word(rx_status_area(k) + (bus.r(EMAC_SYSCTL) & EMAC_SYSCTL_RXCKS ? 4 : 0));
  }
  std::vector<uint8_t> rx_bytes(unsigned k, size_t n, size_t skip = 2) {
    const uint8_t* p = dma.at(rx_buffer(k) + uint32_t(skip));
    return std::vector<uint8_t>(p, p + n);
  }
};

inline std::vector<uint8_t> on_wire(std::vector<uint8_t> f) {
  if (f.size() < 60) f.resize(60, 0);
  ethernet::append_fcs(f);
  return f;
}

inline uint32_t mdio_read_reg(Bus& bus, unsigned phy, unsigned reg) {
  bus.w(EMAC_STAADD,
        phy << EMAC_STAADD_PHYAD_SHIFT | reg << EMAC_STAADD_REGAD_SHIFT | EMAC_STAADD_STABUSY);
  while (bus.r(EMAC_STAADD) & EMAC_STAADD_STABUSY) wait(100, SC_NS);
  return bus.r(EMAC_STADAT);
}

}  // namespace orgsim::test::emac
