// A store-and-forward Ethernet switch with N ports (docs/ethernet.md;
// numbers in docs/timing.md). Each port is an EthernetPort whose wire side an
// EthernetLink connects to.
//
// A frame is looked at when its last bit has arrived at its ingress port
// (frames handed over early wait in a queue ordered by (end time, ingress
// port name, origin, seq), never by host order). Frames with a bad FCS and
// runts (under 64 bytes) are dropped there: a store-and-forward switch has
// the whole frame and checks it. The source address is learned (ageing
// time, IEEE 802.1D); a known unicast destination goes to its port (or is
// filtered when that is the ingress port), unknown unicast, broadcast and
// multicast are flooded to every other port. After the forwarding latency
// the frame joins the egress port's output queue (bounded, in frames: a
// frame occupies it until its last bit has left; a full queue drops and
// counts) and is sent at the egress link's rate, frames separated by the
// inter-frame gap. Frames keep their origin and seq.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <systemc>
#include <tuple>
#include <vector>

#include "orgsim/models/common/properties.h"
#include "orgsim/models/emac/ethernet_port.h"

namespace orgsim::models {

class EthernetSwitch : public sc_core::sc_module {
 public:
  SC_HAS_PROCESS(EthernetSwitch);
  // Ports are named "<switch>.port0" .. "<switch>.port<N-1>". Throws
  // std::invalid_argument for fewer than 2 ports or a bad property.
  EthernetSwitch(sc_core::sc_module_name name, unsigned ports);

  unsigned port_count() const { return unsigned(ports_.size()); }
  EthernetPort& port(unsigned i);

  // The carrier of a port (the link's on_carrier). Down: frames arriving or
  // in flight to it are dropped, its queued frames are dropped when due, and
  // the addresses learned on it are forgotten.
  void set_carrier(unsigned port, bool up);
  bool carrier(unsigned port) const { return ports_.at(port)->carrier; }

  const sc_core::sc_time& forwarding_latency() const { return latency_.get(); }
  const sc_core::sc_time& ageing_time() const { return ageing_.get(); }
  uint64_t queue_frames() const { return queue_frames_.get(); }

  struct PortStats {
    uint64_t rx_frames = 0;  // taken in (last bit arrived)
    uint64_t rx_bytes = 0;
    uint64_t rx_fcs_errors = 0;  // dropped: bad FCS
    uint64_t rx_runts = 0;       // dropped: under 64 bytes
    uint64_t rx_no_link = 0;     // dropped: carrier lost while it arrived
    uint64_t filtered = 0;       // destination learned on the ingress port
    uint64_t tx_frames = 0;      // sent on this port
    uint64_t tx_bytes = 0;
    uint64_t queue_drops = 0;  // output queue full
    uint64_t tx_no_link = 0;   // no cable or no carrier at this port
    uint64_t max_queue = 0;    // highest output queue occupancy seen
  };
  const PortStats& stats(unsigned port) const { return ports_.at(port)->stats; }
  struct Stats {
    uint64_t learned = 0;          // new table entries
    uint64_t aged_out = 0;         // entries expired by the ageing time
    uint64_t unknown_unicast = 0;  // frames flooded for an unknown destination
    uint64_t broadcast = 0;        // broadcast and multicast frames flooded
  };
  const Stats& stats() const { return stats_; }

  // The port a unicast address was learned on and is still valid at the
  // current time, or -1.
  int lookup(const uint8_t* mac) const;
  size_t table_size() const { return table_.size(); }

 private:
  struct Port {
    explicit Port(std::string name) : eth(std::move(name)) {}
    EthernetPort eth;
    bool carrier = true;
    sc_core::sc_time carrier_lost_at;  // last loss (for frames in flight then)
    bool ever_lost = false;
    sc_core::sc_time free;                  // egress: end of the last frame's gap
    std::deque<sc_core::sc_time> occupied;  // egress: last-bit times of queued frames
    std::deque<EthFrame> waiting;           // egress: frames not yet started
    PortStats stats;
  };
  struct IngressKey {
    sc_core::sc_time end;
    std::string port_name;
    std::string origin;
    uint64_t seq;
    uint64_t order;  // the same frame twice (never by construction): arrival order
    bool operator<(const IngressKey& o) const {
      return std::tie(end, port_name, origin, seq, order) <
             std::tie(o.end, o.port_name, o.origin, o.seq, o.order);
    }
  };
  struct Ingress {
    unsigned port;
    EthFrame frame;
  };
  struct Entry {
    unsigned port;
    sc_core::sc_time last_seen;
  };

  void from_wire(unsigned port, const EthFrame& frame);
  void service();  // SC_METHOD: ingress at frames' ends, egress at their starts
  void schedule();
  void take_in(unsigned port, const EthFrame& frame);
  void enqueue(unsigned port, const EthFrame& frame, const sc_core::sc_time& ready);
  bool expired(const Entry& e, const sc_core::sc_time& now) const;

  Property<sc_core::sc_time> latency_;
  Property<sc_core::sc_time> ageing_;
  Property<uint64_t> queue_frames_;
  std::vector<std::unique_ptr<Port>> ports_;
  std::map<IngressKey, Ingress> ingress_;
  uint64_t ingress_order_ = 0;
  std::map<uint64_t, Entry> table_;  // MAC (48 bits) -> port
  Stats stats_;
  sc_core::sc_event wake_;
};

}  // namespace orgsim::models
