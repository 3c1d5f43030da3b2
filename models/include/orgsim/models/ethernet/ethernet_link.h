// A timed Ethernet cable between the wire sides of two EthernetPorts (an
// EMAC's port or a switch port): serialization at the link rate (10 or
// 100 Mbit/s), the 12-byte inter-frame gap, propagation delay, full or half
// duplex, link down/up, and seeded frame loss and corruption
// (docs/ethernet.md; every number in docs/timing.md).
//
// Timing: a frame handed over by a port at its start time s leaves when the
// channel is free, tx = max(s, free), and arrives at the far end from
// tx + propagation for preamble + SFD + frame at the link rate; the channel
// is then free at tx + serialization + IFG. Full duplex: a channel per
// direction; half duplex: one medium for both (deferral, no collisions).
// The far port gets the frame at once (before its time: receivers schedule
// by the frame's time), through `deliver`.
//
// Faults: loss and corruption are decided per frame by a counter-based hash
// of (seed, link name, direction, that direction's frame index), so a
// pattern depends on nothing but the configuration, not on the order in
// which links are used. Frames sent while the link is down, or in flight
// when it goes down, are lost (the receivers drop frames in flight through
// their carrier: on_carrier drives the PHYs and switch ports at both ends).
//
// Taps: each frame's final fate is reported to the taps when its last bit
// would have arrived (at once for frames sent while down), with its times
// and bytes as seen at the receiving end.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/common/properties.h"
#include "orgsim/models/emac/ethernet_port.h"

namespace orgsim::models {

// a->b: from the link's first port to its second.
enum class LinkDirection : uint8_t { AtoB = 0, BtoA = 1 };
const char* to_string(LinkDirection d);  // "a->b", "b->a"

enum class FrameFate : uint8_t {
  Delivered,      // arrived intact
  Dropped,        // lost on the wire (drop_probability)
  Corrupted,      // arrived with one bit flipped and fcs_error set
  LostWhileDown,  // sent while the link was down, or in flight when it went down
};
const char* to_string(FrameFate f);  // "delivered", "dropped", "corrupted", "lost-while-down"

class EthernetLink;

// One frame on one link direction, valid during the tap call only.
struct LinkTap {
  const EthernetLink& link;
  LinkDirection direction;
  const EthernetPort& from;
  const EthernetPort& to;
  // As at the receiving end: start/end of its arrival, its bytes (with the
  // flipped bit when corrupted), origin and seq as sent. For lost frames the
  // times are those at which it would have arrived.
  const EthFrame& frame;
  FrameFate fate;
  bool arrived() const { return fate == FrameFate::Delivered || fate == FrameFate::Corrupted; }
};

class EthernetLink : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(EthernetLink);
  // Connects the wire sides of a and b (each may carry one cable). Throws
  // std::invalid_argument on a bad property (rate, duplex, probabilities).
  EthernetLink(sc_core::sc_module_name name, EthernetPort& a, EthernetPort& b);

  unsigned rate_mbps() const { return rate_mbps_; }
  bool full_duplex() const { return full_duplex_; }
  const sc_core::sc_time& propagation() const { return propagation_.get(); }
  double drop_probability() const { return drop_probability_.get(); }
  double corrupt_probability() const { return corrupt_probability_.get(); }
  uint64_t seed() const { return seed_.get(); }
  // The shortest time from a frame's start at the sender to its last bit at
  // the far end: a minimum frame (64 bytes + preamble and SFD) + propagation.
  // The organism's lookahead is the smallest over its links.
  sc_core::sc_time min_latency() const;

  EthernetPort& port_a() { return *a_; }
  EthernetPort& port_b() { return *b_; }
  const EthernetPort& from(LinkDirection d) const;
  const EthernetPort& to(LinkDirection d) const;

  // Link down/up at the current simulated time. Down: frames in flight and
  // frames sent until it is up again are lost. Calls on_carrier on a change.
  void set_up(bool up);
  bool up() const { return up_; }
  // The carrier at both ends (the organism connects Phy::set_cable and
  // EthernetSwitch::set_carrier of the two ends).
  std::function<void(bool carrier)> on_carrier;

  // Hands an arriving frame to the far port; default: to.receive(frame) at
  // once. The organism may hand frames over later (at a synchronisation
  // window boundary), before the frame's last bit is due (frame.end()).
  std::function<void(EthernetPort& to, const EthFrame& frame)> deliver;

  // Observers of every frame's fate (pcap writer, trace, summaries).
  using Tap = std::function<void(const LinkTap&)>;
  void add_tap(Tap tap) { taps_.push_back(std::move(tap)); }

  // Per direction, counted when a frame's fate is final (see Taps above):
  // frames = delivered + dropped + corrupted + lost_while_down.
  struct DirectionStats {
    uint64_t frames = 0;
    uint64_t bytes = 0;  // frame bytes (destination .. FCS) of all frames
    uint64_t delivered = 0;
    uint64_t dropped = 0;
    uint64_t corrupted = 0;
    uint64_t lost_while_down = 0;
  };
  const DirectionStats& stats(LinkDirection d) const { return dir_[unsigned(d)].stats; }
  // Frames sent whose last bit has not arrived yet.
  size_t in_flight(LinkDirection d) const { return dir_[unsigned(d)].in_flight.size(); }

  // The fault decision of frame `index` of direction d (exposed for tests and
  // for tools that explain a pattern): a pure function of the properties.
  struct FaultDecision {
    bool drop = false;
    bool corrupt = false;
    uint64_t bit = 0;  // the flipped bit: byte bit/8, bit bit%8 (LSB first)
  };
  FaultDecision fault_decision(LinkDirection d, uint64_t index, size_t frame_bytes) const;

 private:
  struct Pending {
    EthFrame frame;  // as at the receiving end
    FrameFate fate;
  };
  struct Direction {
    EthernetPort* from = nullptr;
    EthernetPort* to = nullptr;
    uint64_t next_index = 0;
    sc_core::sc_time free;          // channel free (full duplex)
    std::deque<Pending> in_flight;  // ascending end time
    DirectionStats stats;
  };

  void transmit(LinkDirection d, const EthFrame& frame);
  void finalize(LinkDirection d, const Pending& p);
  void arrivals();  // SC_METHOD: finalizes frames whose last bit has arrived
  void schedule_arrivals();

  EthernetPort* a_;
  EthernetPort* b_;
  Property<std::string> rate_;
  Property<std::string> duplex_;
  Property<sc_core::sc_time> propagation_;
  Property<double> drop_probability_;
  Property<double> corrupt_probability_;
  Property<uint64_t> seed_;
  unsigned rate_mbps_ = 100;
  bool full_duplex_ = true;
  uint64_t name_hash_ = 0;
  bool up_ = true;
  Direction dir_[2];
  sc_core::sc_time medium_free_;  // half duplex: one medium
  std::vector<Tap> taps_;
  sc_core::sc_event arrival_event_;
};

namespace ethernet {
// splitmix64's output function (Steele, Lea, Flood 2014): a bijective 64-bit
// mix, the counter-based generator of the fault decisions.
uint64_t splitmix64(uint64_t x);
// FNV-1a, 64 bits: the link name's contribution to the fault hash.
uint64_t fnv1a64(const std::string& s);
// "100", "100Mbit/s", "100 Mbps", "100M", "10" -> 100 or 10; throws
// std::invalid_argument naming the accepted rates otherwise.
unsigned parse_link_rate(const std::string& text);
}  // namespace ethernet

}  // namespace orgsim::models
