#include "orgsim/models/ethernet/pcapng.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
// Block types and option codes of the pcapng specification.
constexpr uint32_t kSectionHeader = 0x0A0D0D0A, kInterfaceDescription = 1, kEnhancedPacket = 6;
constexpr uint32_t kByteOrderMagic = 0x1A2B3C4D;
constexpr uint16_t kOptEnd = 0, kShbUserAppl = 4, kIfName = 2, kIfDescription = 3, kIfTsresol = 9,
                   kIfFcslen = 13, kEpbFlags = 2;
constexpr uint16_t kLinktypeEthernet = 1;
// epb_flags: direction (bits 0-1), reception type (bits 2-4), CRC error (bit 24).
constexpr uint32_t kInbound = 1, kOutbound = 2, kUnicast = 1 << 2, kMulticast = 2 << 2,
                   kBroadcast = 3 << 2, kCrcError = 1u << 24;

void put16(std::vector<uint8_t>& b, uint16_t v) {
  b.push_back(uint8_t(v));
  b.push_back(uint8_t(v >> 8));
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(uint8_t(v >> (8 * k)));
}
void pad4(std::vector<uint8_t>& b) {
  while (b.size() % 4) b.push_back(0);
}
void option(std::vector<uint8_t>& b, uint16_t code, const void* data, size_t len) {
  put16(b, code);
  put16(b, uint16_t(len));
  const auto* p = static_cast<const uint8_t*>(data);
  b.insert(b.end(), p, p + len);
  pad4(b);
}
void option(std::vector<uint8_t>& b, uint16_t code, const std::string& s) {
  option(b, code, s.data(), s.size());
}
// A block: type, total length, body, total length.
void block(std::vector<uint8_t>& out, uint32_t type, const std::vector<uint8_t>& body) {
  const uint32_t total = uint32_t(body.size() + 12);
  put32(out, type);
  put32(out, total);
  out.insert(out.end(), body.begin(), body.end());
  put32(out, total);
}

uint64_t nanoseconds(const sc_core::sc_time& t) {
  const uint64_t units_per_ns = sc_core::sc_time(1, sc_core::SC_NS).value();
  return units_per_ns ? t.value() / units_per_ns : uint64_t(t.to_seconds() * 1e9);
}
}  // namespace

PcapngWriter::PcapngWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_)
    throw std::runtime_error("cannot create the capture file " + path + ": " +
                             std::strerror(errno));
  std::vector<uint8_t> body;
  put32(body, kByteOrderMagic);
  put16(body, 1);  // version 1.0
  put16(body, 0);
  put32(body, 0xFFFFFFFF);  // section length not given
  put32(body, 0xFFFFFFFF);
  option(body, kShbUserAppl, std::string("orgsim"));
  option(body, kOptEnd, nullptr, 0);
  block(out_, kSectionHeader, body);
  write_out();
}

PcapngWriter::~PcapngWriter() {
  try {
    flush();
  } catch (const std::exception& e) {
    log(LogLevel::Error, nullptr, e.what());
  }
  if (file_) std::fclose(file_);
}

uint32_t PcapngWriter::attach(EthernetLink& link) {
  const uint32_t id = uint32_t(interfaces_.size());
  interfaces_.push_back({link.name()});
  std::vector<uint8_t> body;
  put16(body, kLinktypeEthernet);
  put16(body, 0);
  put32(body, 0);  // snap length: none
  option(body, kIfName, std::string(link.name()));
  option(body, kIfDescription,
         link.port_a().name() + " <-> " + link.port_b().name() + ", " +
             std::to_string(link.rate_mbps()) + " Mbit/s " +
             (link.full_duplex() ? "full" : "half") + " duplex; outbound: " + link.port_a().name() +
             " -> " + link.port_b().name());
  const uint8_t tsresol = 9, fcslen = 4;
  option(body, kIfTsresol, &tsresol, 1);
  option(body, kIfFcslen, &fcslen, 1);
  option(body, kOptEnd, nullptr, 0);
  block(out_, kInterfaceDescription, body);
  link.add_tap([this, id](const LinkTap& tap) { record(id, tap); });
  return id;
}

void PcapngWriter::record(uint32_t interface, const LinkTap& tap) {
  if (!tap.arrived()) {
    ++not_captured_;
    return;
  }
  pending_.push_back(Packet{tap.frame.end(), interface, tap.direction, tap.frame.origin,
                            tap.frame.seq, tap.fate == FrameFate::Corrupted, tap.frame.bytes});
}

void PcapngWriter::record_arrived(uint32_t interface, const sc_core::sc_time& time,
                                  LinkDirection direction, const std::string& origin, uint64_t seq,
                                  bool crc_error, const std::vector<uint8_t>& bytes) {
  pending_.push_back(Packet{time, interface, direction, origin, seq, crc_error, bytes});
}

void PcapngWriter::write_packet(const Packet& p) {
  std::vector<uint8_t> body;
  const uint64_t ts = nanoseconds(p.time);
  put32(body, p.interface);
  put32(body, uint32_t(ts >> 32));
  put32(body, uint32_t(ts));
  put32(body, uint32_t(p.bytes.size()));  // captured
  put32(body, uint32_t(p.bytes.size()));  // original
  body.insert(body.end(), p.bytes.begin(), p.bytes.end());
  pad4(body);
  uint32_t flags = p.direction == LinkDirection::AtoB ? kOutbound : kInbound;
  if (p.bytes.size() >= 6) {
    const bool bcast =
        std::all_of(p.bytes.begin(), p.bytes.begin() + 6, [](uint8_t b) { return b == 0xFF; });
    flags |= bcast ? kBroadcast : (p.bytes[0] & 1) ? kMulticast : kUnicast;
  }
  if (p.crc_error) flags |= kCrcError;
  uint8_t f[4] = {uint8_t(flags), uint8_t(flags >> 8), uint8_t(flags >> 16), uint8_t(flags >> 24)};
  option(body, kEpbFlags, f, 4);
  option(body, kOptEnd, nullptr, 0);
  block(out_, kEnhancedPacket, body);
  ++written_;
}

void PcapngWriter::flush(const sc_core::sc_time& complete_before) {
  auto key = [this](const Packet& p) {
    return std::tie(p.time, interfaces_[p.interface].link, p.direction, p.origin, p.seq);
  };
  std::stable_sort(pending_.begin(), pending_.end(),
                   [&](const Packet& x, const Packet& y) { return key(x) < key(y); });
  size_t n = 0;
  while (n < pending_.size() && pending_[n].time < complete_before) write_packet(pending_[n++]);
  pending_.erase(pending_.begin(), pending_.begin() + long(n));
  write_out();
}

void PcapngWriter::flush() {
  flush(sc_core::sc_max_time());
  if (!pending_.empty()) {  // frames stamped at the maximum time itself
    for (const Packet& p : pending_) write_packet(p);
    pending_.clear();
    write_out();
  }
}

void PcapngWriter::write_out() {
  if (!file_) return;
  if (!out_.empty() && std::fwrite(out_.data(), 1, out_.size(), file_) != out_.size()) {
    throw std::runtime_error("cannot write the capture file " + path_ + ": " +
                             std::strerror(errno));
  }
  out_.clear();
  if (std::fflush(file_) != 0)
    throw std::runtime_error("cannot write the capture file " + path_ + ": " +
                             std::strerror(errno));
}

}  // namespace orgsim::models
