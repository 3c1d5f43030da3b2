// The BF537 Ethernet MAC (EMAC, 0xFFC03000-0xFFC031FF) with its PHY on the
// MII management port and a timestamped Ethernet port towards the wire.
// Register map: U-Boot BF536_def.h and bits/emac.h, the GNU simulator's
// dv-bfin_emac.c (reset values); behaviour as Linux's bfin_mac.c and
// U-Boot's bfin_mac.c expect it (docs/platform.md, "EMAC and PHY").
//
// DMA: frames move over DMA channel 1 (RX, DMA_PMAP_EMAC_RX) and 2 (TX,
// DMA_PMAP_EMAC_TX), two work units per frame, both 32-bit with X_COUNT 0:
// the EMAC, not the count, ends each work unit.
//   TX: unit A (memory -> EMAC) holds a 16-bit length, then that many frame
//       bytes (destination .. payload); the EMAC pads to 60 bytes (unless
//       DTXPAD) and appends the FCS (unless DTXCRC). Unit B (EMAC ->
//       memory) receives the 32-bit TX status word after the frame is sent.
//   RX: unit A receives the frame with its FCS (after a zero halfword when
//       SYSCTL.RXDWA), unit B the IP header and payload checksums (16 bits
//       each, when SYSCTL.RXCKS) and the 32-bit RX status word.
// The DMA_DONE interrupts of those channels are IRQ_MAC_RX / IRQ_MAC_TX; the
// EMAC's own status (SYSTAT) goes to IRQ_PERIPHERAL_ERROR.
//
// Timing: MDIO transfers take 64 MDC periods (32 with STADISPRE), MDC =
// SCLK / (2 (MDCDIV + 1)); a TX frame starts on the wire once its DMA has
// completed and the previous frame's inter-frame gap has passed, and takes
// preamble + SFD + frame at the PHY's speed; an RX frame is taken in when
// its last bit has arrived.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <systemc>
#include <tuple>
#include <vector>

#include "orgsim/models/common/irq.h"
#include "orgsim/models/common/peripheral.h"
#include "orgsim/models/emac/ethernet_port.h"
#include "orgsim/models/emac/phy.h"

namespace orgsim::models {

// The peripheral side of the EMAC's two DMA channels, by PMAP number; the
// module top implements it on models/dma's DmaController (same semantics as
// its peripheral_* calls), tests may fake it.
class EmacDma {
 public:
  virtual ~EmacDma() = default;
  // The channel runs a work unit in that direction.
  virtual bool ready(unsigned pmap, bool to_memory) const = 0;
  // Moves bytes along the current work unit from time `at`; returns how
  // many moved, *done = when the last did.
  virtual unsigned write(unsigned pmap, const uint8_t* data, unsigned bytes,
                         const sc_core::sc_time& at, sc_core::sc_time* done) = 0;
  virtual unsigned read(unsigned pmap, uint8_t* data, unsigned bytes, const sc_core::sc_time& at,
                        sc_core::sc_time* done) = 0;
  // The EMAC ends the current work unit at `at`: DMA_DONE/interrupt per
  // DI_EN, the next descriptor per FLOW (loaded when this returns).
  virtual void end_work_unit(unsigned pmap, const sc_core::sc_time& at) = 0;
  // fn(at) when firmware enables the channel.
  virtual void on_enable(unsigned pmap, std::function<void(const sc_core::sc_time&)> fn) = 0;
};

class Emac : public Peripheral {
 public:
  SC_HAS_PROCESS(Emac);
  // The EMAC's source bit on the shared IRQ_PERIPHERAL_ERROR input.
  static constexpr unsigned kStatusIrqSource = 4;
  static constexpr unsigned kMaxFrame = 1518;  // untagged, with FCS

  Emac(sc_core::sc_module_name name, Clocks& clocks);

  Phy phy;
  EthernetPort port;
  IrqLine status_irq;  // SIC IRQ_PERIPHERAL_ERROR, source kStatusIrqSource

  void connect_dma(EmacDma* dma);
  void reset() override;

  // Observers (the organism's trace and pcap writers, tests): a frame
  // starts its serialization (to the wire, into loopback, or lost without
  // a link); a frame for this station has been taken in at `at`, with the
  // RX status word it got (dropped frames too: OK clear).
  std::function<void(const EthFrame&)> on_transmit;
  std::function<void(const EthFrame&, uint32_t rx_status, const sc_core::sc_time& at)> on_receive;

  // Counts for summaries and tests (not registers).
  struct Stats {
    uint64_t tx_frames = 0;    // serialized (wire, loopback or lost)
    uint64_t tx_lost = 0;      // sent while the link was down
    uint64_t rx_frames = 0;    // written to memory
    uint64_t rx_filtered = 0;  // failed the address filter (discarded)
    uint64_t rx_errors = 0;    // FCS, runt, too long: dropped
    uint64_t rx_overruns = 0;  // no RX DMA work unit ready
    uint64_t rx_no_link = 0;   // arrived while the PHY had no link
    uint64_t rx_disabled = 0;  // arrived with OPMODE.RE clear
  };
  const Stats& stats() const { return stats_; }
  // The station address (ADDRLO/ADDRHI) as 6 bytes.
  std::vector<uint8_t> station_address() const;
  // The RXCKS checksums of a frame (IP header bytes 14-33, payload 34..end
  // with the FCS), as the RX status area holds them; public for tests.
  static void rx_checksums(const std::vector<uint8_t>& frame, uint16_t* header, uint16_t* payload);
  // The multicast hash bin (0-63) of a destination address.
  static unsigned hash_bin(const uint8_t* dest);

 private:
  struct RxKey {
    sc_core::sc_time end;
    std::string origin;
    uint64_t seq;
    bool operator<(const RxKey& o) const {
      return std::tie(end, origin, seq) < std::tie(o.end, o.origin, o.seq);
    }
  };

  void add_registers();
  void tx_thread();
  void rx_thread();
  void mdio_method();
  void frame_from_wire(const EthFrame& f);
  void queue_rx(const EthFrame& f);
  void receive_frame(const EthFrame& f, sc_core::sc_time t);
  bool address_ok(const std::vector<uint8_t>& frame) const;
  void start_mdio(uint32_t staadd);
  void complete_mdio(const sc_core::sc_time& t);
  bool mdio_busy(const sc_core::sc_time& t) const { return mdio_pending_ && t < mdio_done_; }
  uint32_t systat_value() const;
  void update_irq();
  void count(uint32_t offset, uint64_t by = 1);
  void count_size(uint32_t base, size_t n);
  void kick_tx(const sc_core::sc_time& at);
  bool tx_enabled() const;
  sc_core::sc_time delay_to(const sc_core::sc_time& t) const {
    return t > sc_core::sc_time_stamp() ? t - sc_core::sc_time_stamp() : sc_core::SC_ZERO_TIME;
  }

  EmacDma* dma_ = nullptr;
  Register *opmode_, *addrlo_, *addrhi_, *hashlo_, *hashhi_, *staadd_, *stadat_, *flc_;
  Register *vlan1_, *vlan2_, *sysctl_, *systat_, *rx_stat_, *rx_stky_, *rx_irqe_;
  Register *tx_stat_, *tx_stky_, *tx_irqe_, *mmc_ctl_, *mmc_rirqs_, *mmc_rirqe_;
  Register *mmc_tirqs_, *mmc_tirqe_;

  // MDIO transfer in flight.
  bool mdio_pending_ = false;
  sc_core::sc_time mdio_done_;
  uint32_t mdio_op_ = 0;    // STAADD of the transfer
  uint16_t mdio_data_ = 0;  // STADAT latched at the start (writes)
  sc_core::sc_event mdio_event_;

  sc_core::sc_event tx_kick_, rx_event_;
  sc_core::sc_time tx_free_;  // end of the last frame's inter-frame gap
  std::map<RxKey, EthFrame> rx_queue_;
  uint64_t rx_seq_ = 0;
  Stats stats_;
  std::string loopback_origin_;
};

}  // namespace orgsim::models
