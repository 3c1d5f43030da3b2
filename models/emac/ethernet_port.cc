#include "orgsim/models/emac/ethernet_port.h"

namespace orgsim::models {

namespace ethernet {

sc_core::sc_time byte_time(unsigned mbps) {
  // 8 bits at mbps Mbit/s, in whole picoseconds (800000 ps at 10, 80000 at 100).
  return sc_core::sc_time(double(8'000'000 / (mbps ? mbps : 100)), sc_core::SC_PS);
}

sc_core::sc_time serialization(size_t frame_bytes, unsigned mbps) {
  return byte_time(mbps) * double(kPreambleSfdBytes + frame_bytes);
}

uint32_t crc32(const uint8_t* data, size_t len) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < len; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void append_fcs(std::vector<uint8_t>& frame) {
  const uint32_t fcs = crc32(frame.data(), frame.size());
  for (int k = 0; k < 4; ++k) frame.push_back(uint8_t(fcs >> (8 * k)));
}

bool fcs_ok(const std::vector<uint8_t>& frame) {
  if (frame.size() < kFcsBytes) return false;
  const size_t n = frame.size() - kFcsBytes;
  const uint32_t fcs = crc32(frame.data(), n);
  for (unsigned k = 0; k < 4; ++k) {
    if (frame[n + k] != uint8_t(fcs >> (8 * k))) return false;
  }
  return true;
}

}  // namespace ethernet

void EthernetPort::send(const EthFrame& frame) {
  ++sent_;
  const uint64_t seq = next_seq_++;
  if (!to_wire_) return;
  EthFrame f = frame;
  f.origin = name_;
  f.seq = seq;
  to_wire_(f);
}

void EthernetPort::forward(const EthFrame& frame) {
  ++sent_;
  if (to_wire_) to_wire_(frame);
}

void EthernetPort::receive(const EthFrame& frame) {
  ++received_;
  if (receiver_) receiver_(frame);
}

EthernetWire::EthernetWire(sc_core::sc_module_name name, EthernetPort& a, EthernetPort& b)
    : sc_module(name),
      propagation_(this, "propagation", sc_core::sc_time(10, sc_core::SC_NS),
                   "signal delay of the cable (2 m at 5 ns/m, docs/timing.md)") {
  a.connect([this, &b](const EthFrame& f) {
    EthFrame g = f;
    g.start += propagation_.get();
    b.receive(g);
  });
  b.connect([this, &a](const EthFrame& f) {
    EthFrame g = f;
    g.start += propagation_.get();
    a.receive(g);
  });
}

}  // namespace orgsim::models
