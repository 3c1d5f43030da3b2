#include "orgsim/models/ethernet/ethernet_switch.h"

#include <algorithm>
#include <stdexcept>

#include "orgsim/models/common/log.h"

namespace orgsim::models {

namespace {
uint64_t mac48(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 6; ++i) v = v << 8 | p[i];
  return v;
}
sc_core::sc_time delay_to(const sc_core::sc_time& t) {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  return t > now ? t - now : sc_core::SC_ZERO_TIME;
}
}  // namespace

EthernetSwitch::EthernetSwitch(sc_core::sc_module_name name, unsigned ports)
    : sc_module(name),
      latency_(this, "forwarding_latency", sc_core::sc_time(2, sc_core::SC_US),
               "from a frame's last bit in to its earliest first bit out (assumption, "
               "docs/timing.md)"),
      ageing_(this, "ageing_time", sc_core::sc_time(300, sc_core::SC_SEC),
              "learned address lifetime (IEEE 802.1D default)"),
      queue_frames_(this, "queue_frames", 32,
                    "output queue of each port, in frames (assumption, docs/timing.md)") {
  if (ports < 2)
    throw std::invalid_argument(std::string(this->name()) + ": a switch needs at least 2 ports, " +
                                std::to_string(ports) + " given");
  if (queue_frames_.get() == 0)
    throw std::invalid_argument("property " + queue_frames_.key() + ": must be at least 1 frame");
  for (unsigned i = 0; i < ports; ++i) {
    ports_.push_back(
        std::make_unique<Port>(std::string(this->name()) + ".port" + std::to_string(i)));
    ports_.back()->eth.set_receiver([this, i](const EthFrame& f) { from_wire(i, f); });
  }
  SC_METHOD(service);
  sensitive << wake_;
  dont_initialize();
}

EthernetPort& EthernetSwitch::port(unsigned i) {
  if (i >= ports_.size())
    throw std::out_of_range(std::string(name()) + ": no port " + std::to_string(i) + " (" +
                            std::to_string(ports_.size()) + " ports)");
  return ports_[i]->eth;
}

void EthernetSwitch::set_carrier(unsigned port, bool up) {
  Port& p = *ports_.at(port);
  if (p.carrier == up) return;
  p.carrier = up;
  if (up) return;
  p.carrier_lost_at = sc_core::sc_time_stamp();
  p.ever_lost = true;
  // Addresses behind a dead port are no longer reachable there.
  for (auto it = table_.begin(); it != table_.end();) {
    it = it->second.port == port ? table_.erase(it) : std::next(it);
  }
}

bool EthernetSwitch::expired(const Entry& e, const sc_core::sc_time& now) const {
  return now - e.last_seen >= ageing_.get();
}

int EthernetSwitch::lookup(const uint8_t* mac) const {
  auto it = table_.find(mac48(mac));
  if (it == table_.end() || expired(it->second, sc_core::sc_time_stamp())) return -1;
  return int(it->second.port);
}

void EthernetSwitch::from_wire(unsigned port, const EthFrame& frame) {
  EthFrame f = frame;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  if (f.end() < now) {
    log_warning(this, "frame from " + f.origin + " reached " + ports_[port]->eth.name() +
                          " after its end time: taken in now");
    f.start = now - f.serialization;
  }
  ingress_.emplace(IngressKey{f.end(), ports_[port]->eth.name(), f.origin, f.seq, ingress_order_++},
                   Ingress{port, std::move(f)});
  schedule();
}

void EthernetSwitch::service() {
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  for (bool progress = true; progress;) {
    progress = false;
    while (!ingress_.empty() && ingress_.begin()->first.end <= now) {
      Ingress in = std::move(ingress_.begin()->second);
      ingress_.erase(ingress_.begin());
      take_in(in.port, in.frame);
      progress = true;
    }
    // Egress in port order (a frame due now may just have been queued with
    // a zero forwarding latency).
    for (auto& pp : ports_) {
      Port& p = *pp;
      while (!p.waiting.empty() && p.waiting.front().start <= now) {
        const EthFrame f = std::move(p.waiting.front());
        p.waiting.pop_front();
        progress = true;
        if (!p.carrier || !p.eth.connected()) {
          ++p.stats.tx_no_link;
          continue;
        }
        ++p.stats.tx_frames;
        p.stats.tx_bytes += f.bytes.size();
        p.eth.forward(f);
      }
    }
  }
  schedule();
}

void EthernetSwitch::schedule() {
  bool any = false;
  sc_core::sc_time first;
  auto consider = [&](const sc_core::sc_time& t) {
    if (!any || t < first) first = t;
    any = true;
  };
  if (!ingress_.empty()) consider(ingress_.begin()->first.end);
  for (const auto& p : ports_) {
    if (!p->waiting.empty()) consider(p->waiting.front().start);
  }
  if (any) wake_.notify(delay_to(first));
}

void EthernetSwitch::take_in(unsigned in, const EthFrame& f) {
  Port& ip = *ports_[in];
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  if (!ip.carrier || (ip.ever_lost && ip.carrier_lost_at > f.start)) {
    ++ip.stats.rx_no_link;
    return;
  }
  ++ip.stats.rx_frames;
  ip.stats.rx_bytes += f.bytes.size();
  if (f.bytes.size() < ethernet::kMinFrameBytes) {
    ++ip.stats.rx_runts;
    return;
  }
  if (f.fcs_error || !ethernet::fcs_ok(f.bytes)) {
    ++ip.stats.rx_fcs_errors;
    return;
  }
  const uint8_t* dest = f.bytes.data();
  const uint8_t* src = f.bytes.data() + 6;
  if (!(src[0] & 1)) {  // group source addresses are never learned
    auto [it, inserted] = table_.try_emplace(mac48(src), Entry{in, now});
    if (inserted) {
      ++stats_.learned;
    } else {
      if (expired(it->second, now)) {
        ++stats_.aged_out;
        ++stats_.learned;
      }
      it->second = Entry{in, now};
    }
  }
  const sc_core::sc_time ready = now + latency_.get();
  if (!(dest[0] & 1)) {
    auto it = table_.find(mac48(dest));
    if (it != table_.end() && expired(it->second, now)) {
      ++stats_.aged_out;
      table_.erase(it);
      it = table_.end();
    }
    if (it != table_.end()) {
      if (it->second.port == in) {
        ++ip.stats.filtered;
      } else {
        enqueue(it->second.port, f, ready);
      }
      return;
    }
    ++stats_.unknown_unicast;
  } else {
    ++stats_.broadcast;
  }
  for (unsigned out = 0; out < ports_.size(); ++out) {
    if (out != in) enqueue(out, f, ready);
  }
}

void EthernetSwitch::enqueue(unsigned out, const EthFrame& frame, const sc_core::sc_time& ready) {
  Port& p = *ports_[out];
  if (!p.eth.connected() || !p.carrier) {
    ++p.stats.tx_no_link;
    return;
  }
  while (!p.occupied.empty() && p.occupied.front() <= ready) p.occupied.pop_front();
  if (p.occupied.size() >= queue_frames_.get()) {
    ++p.stats.queue_drops;
    return;
  }
  const unsigned mbps = p.eth.line_rate() ? p.eth.line_rate() : 100;
  EthFrame f = frame;
  f.start = std::max(ready, p.free);
  f.serialization = ethernet::serialization(f.bytes.size(), mbps);
  p.free = f.end() + ethernet::byte_time(mbps) * double(ethernet::kIfgBytes);
  p.occupied.push_back(f.end());
  p.stats.max_queue = std::max<uint64_t>(p.stats.max_queue, p.occupied.size());
  p.waiting.push_back(std::move(f));
}

}  // namespace orgsim::models
