// EthernetSwitch: store-and-forward timing with the forwarding latency,
// flooding of unknown unicast, learning (the second frame goes to one port
// only), broadcast, FCS-error drops, ingress order at equal times, output
// queue overflow at a slower egress link, carrier loss and ageing expiry.
// Four hosts on EthernetLinks (ports 0-2 at 100 Mbit/s, port 3 at 10).
#include <gtest/gtest.h>

#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/ethernet/ethernet_link.h"
#include "orgsim/models/ethernet/ethernet_switch.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

const sc_time kNs(1, SC_NS);

std::vector<uint8_t> mac(unsigned k) { return {0x00, 0xE0, 0x22, 0xFE, 0x00, uint8_t(0x41 + k)}; }
const std::vector<uint8_t> kBroadcast(6, 0xFF);

std::vector<uint8_t> frame(const std::vector<uint8_t>& dest, const std::vector<uint8_t>& src,
                           size_t total, uint8_t seed) {
  std::vector<uint8_t> f(dest);
  f.insert(f.end(), src.begin(), src.end());
  f.push_back(0x08);
  f.push_back(0x00);
  while (f.size() < total - 4) f.push_back(uint8_t(seed + 3 * f.size()));
  ethernet::append_fcs(f);
  return f;
}

struct Host {
  EthernetPort port;
  std::vector<uint8_t> address;
  std::vector<EthFrame> got;
  Host(const std::string& name, std::vector<uint8_t> a) : port(name), address(std::move(a)) {
    port.set_receiver([this](const EthFrame& f) { got.push_back(f); });
  }
  void send(const std::vector<uint8_t>& dest, size_t total = 64, uint8_t seed = 0) {
    EthFrame f;
    f.bytes = frame(dest, address, total, seed);
    f.start = sc_time_stamp();
    f.serialization = ethernet::serialization(f.bytes.size(), 100);
    port.send(f);
  }
};

void set_property(const std::string& key, const std::string& value) {
  PropertyStore::global().set(key, value);
}

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  EthernetSwitch sw;
  Host h0{"h0", mac(0)}, h1{"h1", mac(1)}, h2{"h2", mac(2)}, h3{"h3", mac(3)};
  EthernetLink l0, l1, l2, l3;
  bool finished = false;

  explicit Bench(sc_module_name n)
      : sc_module(n),
        sw((set_property("bench.sw.ageing_time", "5ms"), set_property("bench.sw.queue_frames", "4"),
            "sw"),
           4),
        l0("l0", h0.port, sw.port(0)),
        l1("l1", h1.port, sw.port(1)),
        l2("l2", h2.port, sw.port(2)),
        l3((set_property("bench.l3.rate", "10"), "l3"), h3.port, sw.port(3)) {
    l2.on_carrier = [this](bool up) { sw.set_carrier(2, up); };
    SC_THREAD(run);
  }

  std::vector<size_t> counts() const {
    return {h0.got.size(), h1.got.size(), h2.got.size(), h3.got.size()};
  }
  std::vector<size_t> plus(std::vector<size_t> c, std::vector<size_t> d) const {
    for (size_t k = 0; k < c.size(); ++k) c[k] += d[k];
    return c;
  }

  void run() {
    EXPECT_EQ(sw.forwarding_latency(), sc_time(2, SC_US));
    EXPECT_EQ(sw.ageing_time(), sc_time(5, SC_MS));
    EXPECT_EQ(sw.queue_frames(), 4u);
    EXPECT_EQ(sw.port(3).name(), "bench.sw.port3");

    // Unknown unicast from h0: flooded to 1, 2, 3. Last bit in at the switch
    // 10 + 5760 ns after the start, out 2 us later, then 10 ns + 72 bytes
    // at the egress rate.
    wait(1, SC_US);
    h0.send(mac(1));
    wait(200, SC_US);
    EXPECT_EQ(counts(), (std::vector<size_t>{0, 1, 1, 1}));
    EXPECT_EQ(h1.got[0].start, sc_time(1000 + 5770 + 2000 + 10, SC_NS));
    EXPECT_EQ(h1.got[0].end(), sc_time(1000 + 5770 + 2000 + 10 + 5760, SC_NS));
    EXPECT_EQ(h2.got[0].end(), sc_time(1000 + 5770 + 2000 + 10 + 5760, SC_NS));
    EXPECT_EQ(h3.got[0].end(), sc_time(8780 + 57600, SC_NS)) << "10 Mbit/s egress";
    EXPECT_EQ(h1.got[0].origin, "h0") << "the origin survives the switch";
    EXPECT_EQ(h1.got[0].seq, 0u);
    EXPECT_EQ(sw.stats().unknown_unicast, 1u);
    EXPECT_EQ(sw.lookup(mac(0).data()), 0);
    EXPECT_EQ(sw.lookup(mac(1).data()), -1);

    // h1 answers: h0 is known, only port 0. Then h0 again: only port 1.
    auto before = counts();
    h1.send(mac(0));
    wait(200, SC_US);
    EXPECT_EQ(counts(), plus(before, {1, 0, 0, 0}));
    h0.send(mac(1));
    wait(200, SC_US);
    EXPECT_EQ(counts(), plus(before, {1, 1, 0, 0}));
    EXPECT_EQ(sw.stats().unknown_unicast, 1u);
    EXPECT_EQ(sw.stats().learned, 2u);

    // Broadcast from h3 (and h3 is learned on port 3).
    before = counts();
    h3.send(kBroadcast);
    wait(300, SC_US);
    EXPECT_EQ(counts(), plus(before, {1, 1, 1, 0}));
    EXPECT_EQ(sw.stats().broadcast, 1u);
    EXPECT_EQ(sw.lookup(mac(3).data()), 3);

    // A frame with a bad FCS is dropped at the ingress port.
    before = counts();
    {
      EthFrame f;
      f.bytes = frame(kBroadcast, mac(0), 64, 7);
      f.bytes[20] ^= 0x10;
      f.start = sc_time_stamp();
      f.serialization = ethernet::serialization(64, 100);
      h0.port.send(f);
    }
    wait(200, SC_US);
    EXPECT_EQ(counts(), before);
    EXPECT_EQ(sw.stats(0).rx_fcs_errors, 1u);

    // Two frames reach the switch at one time for port 3: the ingress
    // port's name orders them (port0 first), not the order they were sent.
    before = counts();
    const sc_time t0 = sc_time_stamp();
    h1.send(mac(3), 64, 1);
    h0.send(mac(3), 64, 2);
    wait(500, SC_US);
    ASSERT_EQ(counts(), plus(before, {0, 0, 0, 2}));
    const EthFrame& first = h3.got[before[3]];
    const EthFrame& second = h3.got[before[3] + 1];
    EXPECT_EQ(first.origin, "h0");
    EXPECT_EQ(first.start, t0 + sc_time(5770 + 2000 + 10, SC_NS));
    EXPECT_EQ(second.origin, "h1");
    EXPECT_EQ(second.start, first.start + sc_time(57600 + 9600, SC_NS)) << "egress gap at 10";

    // Ten back-to-back 1518-byte frames from h0 (100 Mbit/s) to h3 (10):
    // the queue of 4 holds frames until their last bit has left, so frames
    // 4-9 arrive while the first four are queued or in transmission.
    before = counts();
    const sc_time t1 = sc_time_stamp();
    for (uint8_t k = 0; k < 10; ++k) h0.send(mac(3), 1518, k);
    wait(8, SC_MS);
    EXPECT_EQ(counts(), plus(before, {0, 0, 0, 4}));
    EXPECT_EQ(sw.stats(3).queue_drops, 6u);
    EXPECT_EQ(sw.stats(3).max_queue, 4u);
    const sc_time ready0 = t1 + sc_time(10 + 122080 + 2000, SC_NS);
    EXPECT_EQ(h3.got[before[3]].start, ready0 + 10 * kNs);
    EXPECT_EQ(h3.got[before[3] + 1].start, ready0 + sc_time(1220800 + 9600 + 10, SC_NS));
    EXPECT_EQ(h3.got[before[3] + 3].seq, h3.got[before[3]].seq + 3) << "frames 0-3 got through";
    EXPECT_EQ(l0.stats(LinkDirection::AtoB).delivered, l0.stats(LinkDirection::AtoB).frames);

    // Port 2's link down: the switch port loses its carrier; a broadcast is
    // not sent there.
    l2.set_up(false);
    EXPECT_FALSE(sw.carrier(2));
    before = counts();
    h0.send(kBroadcast);
    wait(300, SC_US);
    EXPECT_EQ(counts(), plus(before, {0, 1, 0, 1}));
    EXPECT_EQ(sw.stats(2).tx_no_link, 1u);
    l2.set_up(true);
    EXPECT_TRUE(sw.carrier(2));

    // Ageing: h1 was last seen more than 5 ms ago: unknown again, flooded.
    EXPECT_EQ(sw.lookup(mac(1).data()), -1);
    before = counts();
    const uint64_t floods = sw.stats().unknown_unicast;
    h3.send(mac(1));
    wait(500, SC_US);
    EXPECT_EQ(counts(), plus(before, {1, 1, 1, 0}));
    EXPECT_EQ(sw.stats().unknown_unicast, floods + 1);
    // Expired: h1's entry (as this destination), h0's (as the source of the
    // broadcast above, 7 ms after its last frame) and h3's (as this source);
    // the sources are learned again.
    EXPECT_EQ(sw.stats().aged_out, 3u);
    // h3's entry is fresh again and h0's is recent: both known.
    EXPECT_EQ(sw.lookup(mac(3).data()), 3);
    EXPECT_EQ(sw.lookup(mac(0).data()), 0);
    finished = true;
  }
};

TEST(EthernetSwitch, DefaultsAndBadArguments) {
  EthernetSwitch plain("plain", 3);
  EXPECT_EQ(plain.port_count(), 3u);
  EXPECT_EQ(plain.forwarding_latency(), sc_time(2, SC_US));
  EXPECT_EQ(plain.ageing_time(), sc_time(300, SC_SEC)) << "IEEE 802.1D default";
  EXPECT_EQ(plain.queue_frames(), 32u);
  EXPECT_THROW(plain.port(3), std::out_of_range);
  EXPECT_THROW(EthernetSwitch("one_port", 1), std::invalid_argument);
}

TEST(EthernetSwitch, LearningFloodingQueuesAgeing) {
  Bench bench("bench");
  sc_start(50, SC_MS);
  EXPECT_TRUE(bench.finished);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
