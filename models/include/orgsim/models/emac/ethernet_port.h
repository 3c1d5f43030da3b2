// Timestamped Ethernet frames between MACs and the wire. A MAC hands a frame
// to its port when serialization starts (the first preamble bit leaves);
// the wire, a link model or a switch (the organism, testbench/) delivers it
// to the far port with its start time as seen there. Receivers may get a
// frame before its start time (they schedule by the time, not by the call),
// so a wire can deliver at once.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/common/properties.h"

namespace orgsim::models {

struct EthFrame {
  std::vector<uint8_t> bytes;  // destination MAC .. payload (padded) + FCS
  sc_core::sc_time start;      // first preamble bit on the wire (at this end)
  // Preamble (7) + SFD (1) + bytes at the sender's line rate: the last FCS
  // bit passes start + serialization.
  sc_core::sc_time serialization;
  bool fcs_error = false;  // corrupted on the way (the receiver's FCS check fails)
  // The sending port's name: frames that reach one port at the same time
  // are taken in (end time, origin, order sent) order, never host order.
  std::string origin;
  // The frame's number among those its origin port sent (0, 1, ...):
  // (origin, seq) names one frame end to end, through links and switches.
  uint64_t seq = 0;
  sc_core::sc_time end() const { return start + serialization; }
};

namespace ethernet {
constexpr unsigned kPreambleSfdBytes = 8;  // IEEE 802.3 clause 4: 7 preamble + 1 SFD
constexpr unsigned kIfgBytes = 12;         // minimum inter-frame gap, 96 bit times
constexpr unsigned kMinFrameBytes = 64;    // with FCS
constexpr unsigned kFcsBytes = 4;
// Time of one byte at a line rate in Mbit/s (10 or 100: 800 or 80 ns).
sc_core::sc_time byte_time(unsigned mbps);
// Preamble + SFD + frame.
sc_core::sc_time serialization(size_t frame_bytes, unsigned mbps);
// CRC-32 of IEEE 802.3 (reflected polynomial 0xEDB88320, initial and final
// inversion): the FCS of a frame, sent least significant byte first.
uint32_t crc32(const uint8_t* data, size_t len);
// Appends the FCS of `frame` to it.
void append_fcs(std::vector<uint8_t>& frame);
// The last four bytes are the FCS of the rest.
bool fcs_ok(const std::vector<uint8_t>& frame);
}  // namespace ethernet

// One end of a cable: the MAC side calls send() and is told of arriving
// frames through the receive handler; the wire side binds the send handler
// and calls receive().
class EthernetPort {
 public:
  using Handler = std::function<void(const EthFrame&)>;
  explicit EthernetPort(std::string name) : name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  // MAC side: frames from the wire.
  void set_receiver(Handler h) { receiver_ = std::move(h); }
  // Wire side: frames the MAC sends.
  void connect(Handler to_wire) { to_wire_ = std::move(to_wire); }
  bool connected() const { return bool(to_wire_); }

  // Towards the wire (a frame sent on an unconnected port is lost, as on an
  // unplugged socket). Stamps the origin and the next sequence number.
  void send(const EthFrame& frame);
  // Towards the wire, keeping the frame's origin and seq: for relays (a
  // switch), so that a frame keeps its identity end to end.
  void forward(const EthFrame& frame);
  // From the wire.
  void receive(const EthFrame& frame);

  uint64_t frames_sent() const { return sent_; }
  uint64_t frames_received() const { return received_; }

  // The line rate of the cable plugged in (Mbit/s; 0: none), set by the
  // wire side (EthernetLink) for relays that serialize at it (a switch).
  void set_line_rate(unsigned mbps) { line_rate_mbps_ = mbps; }
  unsigned line_rate() const { return line_rate_mbps_; }

 private:
  std::string name_;
  Handler receiver_, to_wire_;
  uint64_t sent_ = 0, received_ = 0;
  uint64_t next_seq_ = 0;
  unsigned line_rate_mbps_ = 0;
};

// A point-to-point full-duplex cable between two ports: each frame reaches
// the far end `propagation` after it left (start and end shifted alike).
class EthernetWire : public sc_core::sc_module {
 public:
  EthernetWire(sc_core::sc_module_name name, EthernetPort& a, EthernetPort& b);
  const sc_core::sc_time& propagation() const { return propagation_.get(); }

 private:
  Property<sc_core::sc_time> propagation_;
};

}  // namespace orgsim::models
