#include "orgsim/models/ethernet/ethernet_link.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace orgsim::models {

namespace ethernet {

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t fnv1a64(const std::string& s) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

unsigned parse_link_rate(const std::string& text) {
  std::string t;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c)))
      t += char(std::tolower(static_cast<unsigned char>(c)));
  }
  size_t digits = 0;
  while (digits < t.size() && std::isdigit(static_cast<unsigned char>(t[digits]))) ++digits;
  const std::string number = t.substr(0, digits), unit = t.substr(digits);
  const bool unit_ok = unit.empty() || unit == "m" || unit == "mbps" || unit == "mbit/s" ||
                       unit == "mbit" || unit == "mb/s";
  if (unit_ok && (number == "10" || number == "100")) return unsigned(std::stoul(number));
  throw std::invalid_argument("'" + text +
                              "' is not a supported link rate: 10 or 100 (Mbit/s; 10BASE-T, "
                              "100BASE-TX, as the BF537's PHY)");
}

}  // namespace ethernet

const char* to_string(LinkDirection d) { return d == LinkDirection::AtoB ? "a->b" : "b->a"; }

const char* to_string(FrameFate f) {
  switch (f) {
    case FrameFate::Delivered: return "delivered";
    case FrameFate::Dropped: return "dropped";
    case FrameFate::Corrupted: return "corrupted";
    case FrameFate::LostWhileDown: return "lost-while-down";
  }
  return "?";
}

namespace {
double checked_probability(const Property<double>& p) {
  if (!(p.get() >= 0.0 && p.get() <= 1.0))
    throw std::invalid_argument("property " + p.key() + ": " + std::to_string(p.get()) +
                                " is not a probability (0 to 1)");
  return p.get();
}

// The top 53 bits as a double in [0, 1).
double unit_interval(uint64_t x) { return double(x >> 11) * 0x1.0p-53; }
}  // namespace

EthernetLink::EthernetLink(sc_core::sc_module_name name, EthernetPort& a, EthernetPort& b)
    : sc_module(name),
      a_(&a),
      b_(&b),
      rate_(this, "rate", "100", "line rate in Mbit/s: 10 or 100"),
      duplex_(this, "duplex", "full", "full (a channel per direction) or half (one medium)"),
      propagation_(this, "propagation", sc_core::sc_time(10, sc_core::SC_NS),
                   "signal delay of the cable (2 m at 5 ns/m, assumption: docs/timing.md)"),
      drop_probability_(this, "drop_probability", 0.0,
                        "probability that a frame is lost on the wire (from the seed)"),
      corrupt_probability_(this, "corrupt_probability", 0.0,
                           "probability that a frame arrives with one bit flipped (FCS error)"),
      seed_(this, "seed", 1, "seed of the drop and corruption pattern") {
  try {
    rate_mbps_ = ethernet::parse_link_rate(rate_.get());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("property " + rate_.key() + ": " + e.what());
  }
  if (duplex_.get() == "full") {
    full_duplex_ = true;
  } else if (duplex_.get() == "half") {
    full_duplex_ = false;
  } else {
    throw std::invalid_argument("property " + duplex_.key() + ": '" + duplex_.get() +
                                "' is not a duplex mode (full or half)");
  }
  checked_probability(drop_probability_);
  checked_probability(corrupt_probability_);
  if (&a == &b) throw std::invalid_argument(std::string(this->name()) + ": both ends on one port");
  if (a.connected() || b.connected())
    throw std::invalid_argument(std::string(this->name()) + ": port " +
                                (a.connected() ? a.name() : b.name()) +
                                " already has a cable plugged in");
  name_hash_ = ethernet::fnv1a64(this->name());
  dir_[0].from = &a;
  dir_[0].to = &b;
  dir_[1].from = &b;
  dir_[1].to = &a;
  a.connect([this](const EthFrame& f) { transmit(LinkDirection::AtoB, f); });
  b.connect([this](const EthFrame& f) { transmit(LinkDirection::BtoA, f); });
  a.set_line_rate(rate_mbps_);
  b.set_line_rate(rate_mbps_);
  deliver = [](EthernetPort& to, const EthFrame& f) { to.receive(f); };
  SC_METHOD(arrivals);
  sensitive << arrival_event_;
  dont_initialize();
}

sc_core::sc_time EthernetLink::min_latency() const {
  return ethernet::serialization(ethernet::kMinFrameBytes, rate_mbps_) + propagation_.get();
}

const EthernetPort& EthernetLink::from(LinkDirection d) const { return *dir_[unsigned(d)].from; }
const EthernetPort& EthernetLink::to(LinkDirection d) const { return *dir_[unsigned(d)].to; }

EthernetLink::FaultDecision EthernetLink::fault_decision(LinkDirection d, uint64_t index,
                                                         size_t frame_bytes) const {
  // A key per (seed, link, direction, frame), then one draw per question:
  // each frame's fate is independent of every other frame and link.
  uint64_t key = ethernet::splitmix64(seed_.get());
  key = ethernet::splitmix64(key ^ name_hash_);
  key = ethernet::splitmix64(key ^ (uint64_t(d) + 1));
  key = ethernet::splitmix64(key ^ index);
  FaultDecision fd;
  fd.drop = unit_interval(ethernet::splitmix64(key ^ 1)) < drop_probability_.get();
  fd.corrupt = !fd.drop && frame_bytes > 0 &&
               unit_interval(ethernet::splitmix64(key ^ 2)) < corrupt_probability_.get();
  if (fd.corrupt) fd.bit = ethernet::splitmix64(key ^ 3) % (uint64_t(frame_bytes) * 8);
  return fd;
}

void EthernetLink::transmit(LinkDirection d, const EthFrame& frame) {
  Direction& dir = dir_[unsigned(d)];
  const uint64_t index = dir.next_index++;
  Pending p{frame, FrameFate::Delivered};
  p.frame.serialization = ethernet::serialization(frame.bytes.size(), rate_mbps_);
  sc_core::sc_time& free = full_duplex_ ? dir.free : medium_free_;
  if (!up_) {
    // No carrier: nothing goes on the wire and the channel stays free; the
    // times are those it would have had.
    p.frame.start = std::max(frame.start, free) + propagation_.get();
    p.fate = FrameFate::LostWhileDown;
    finalize(d, p);
    return;
  }
  const sc_core::sc_time tx = std::max(frame.start, free);
  free = tx + p.frame.serialization + ethernet::byte_time(rate_mbps_) * double(ethernet::kIfgBytes);
  p.frame.start = tx + propagation_.get();
  const FaultDecision fd = fault_decision(d, index, frame.bytes.size());
  if (fd.drop) {
    p.fate = FrameFate::Dropped;
  } else if (fd.corrupt) {
    p.fate = FrameFate::Corrupted;
    p.frame.bytes[fd.bit / 8] ^= uint8_t(1u << (fd.bit % 8));
    p.frame.fcs_error = true;
  }
  if (p.fate != FrameFate::Dropped) deliver(*dir.to, p.frame);
  dir.in_flight.push_back(std::move(p));
  schedule_arrivals();
}

void EthernetLink::finalize(LinkDirection d, const Pending& p) {
  DirectionStats& s = dir_[unsigned(d)].stats;
  ++s.frames;
  s.bytes += p.frame.bytes.size();
  switch (p.fate) {
    case FrameFate::Delivered: ++s.delivered; break;
    case FrameFate::Dropped: ++s.dropped; break;
    case FrameFate::Corrupted: ++s.corrupted; break;
    case FrameFate::LostWhileDown: ++s.lost_while_down; break;
  }
  const LinkTap tap{*this, d, *dir_[unsigned(d)].from, *dir_[unsigned(d)].to, p.frame, p.fate};
  for (const Tap& t : taps_) t(tap);
}

void EthernetLink::arrivals() {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  // Both directions in time order, a->b first at equal times.
  for (;;) {
    int next = -1;
    for (int k = 0; k < 2; ++k) {
      if (dir_[k].in_flight.empty() || dir_[k].in_flight.front().frame.end() > now) continue;
      if (next < 0 ||
          dir_[k].in_flight.front().frame.end() < dir_[next].in_flight.front().frame.end())
        next = k;
    }
    if (next < 0) break;
    const Pending p = std::move(dir_[next].in_flight.front());
    dir_[next].in_flight.pop_front();
    finalize(LinkDirection(next), p);
  }
  schedule_arrivals();
}

void EthernetLink::schedule_arrivals() {
  bool any = false;
  sc_core::sc_time first;
  for (const Direction& dir : dir_) {
    if (dir.in_flight.empty()) continue;
    const sc_core::sc_time end = dir.in_flight.front().frame.end();
    if (!any || end < first) first = end;
    any = true;
  }
  if (!any) return;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  arrival_event_.notify(first > now ? first - now : sc_core::SC_ZERO_TIME);
}

void EthernetLink::set_up(bool up) {
  if (up == up_) return;
  up_ = up;
  if (!up) {
    // Frames whose last bit has not arrived are lost; the receivers drop the
    // ones they already hold when their carrier goes (on_carrier below).
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    for (Direction& dir : dir_) {
      for (Pending& p : dir.in_flight) {
        if (p.frame.end() > now) p.fate = FrameFate::LostWhileDown;
      }
    }
  }
  if (on_carrier) on_carrier(up);
}

}  // namespace orgsim::models
