// EthernetLink: serialization and arrival times at 10 and 100 Mbit/s,
// back-to-back frames spaced by the inter-frame gap, half-duplex deferral,
// link down/up with on_carrier, seeded drop and corruption patterns, and
// EMACs at the ends (padding, a corrupted frame rejected, a frame in flight
// lost when the link goes down). Independent scenarios run side by side in
// one simulation (SystemC elaborates once per process).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <systemc>
#include <vector>

#include "emac_bench.h"
#include "orgsim/bf537.h"
#include "orgsim/models/ethernet/ethernet_link.h"

using namespace sc_core;
using namespace orgsim::models;
using namespace orgsim::test::emac;

namespace {

const sc_time kNs(1, SC_NS);

// A frame of `total` bytes on the wire (destination .. FCS).
std::vector<uint8_t> wire_frame(size_t total, uint8_t seed,
                                const std::vector<uint8_t>& dest = kMacB,
                                const std::vector<uint8_t>& src = kMacA) {
  std::vector<uint8_t> f = make_frame(dest, src, 0x0800, total - 18, seed);
  ethernet::append_fcs(f);
  return f;
}

// A bare port that logs what reaches it and sends frames starting now.
struct Host {
  EthernetPort port;
  std::vector<EthFrame> got;
  explicit Host(const std::string& name) : port(name) {
    port.set_receiver([this](const EthFrame& f) { got.push_back(f); });
  }
  void send(const std::vector<uint8_t>& bytes) {
    EthFrame f;
    f.bytes = bytes;
    f.start = sc_time_stamp();
    f.serialization = ethernet::serialization(bytes.size(), 100);
    port.send(f);
  }
};

struct TapLog {
  struct Rec {
    LinkDirection dir;
    sc_time start, end, reported_at;
    FrameFate fate;
    std::string origin;
    uint64_t seq;
    std::vector<uint8_t> bytes;
    bool fcs_error;
  };
  std::vector<Rec> recs;
  void attach(EthernetLink& link) {
    link.add_tap([this](const LinkTap& t) {
      recs.push_back({t.direction, t.frame.start, t.frame.end(), sc_time_stamp(), t.fate,
                      t.frame.origin, t.frame.seq, t.frame.bytes, t.frame.fcs_error});
    });
  }
};

void set_property(const std::string& key, const std::string& value) {
  PropertyStore::global().set(key, value);
}

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Clocks clocks;
  // Timing: a 100 and a 10 Mbit/s link, full duplex, default propagation.
  Host f1{"f1"}, f2{"f2"}, s1{"s1"}, s2{"s2"};
  EthernetLink fast, slow;
  TapLog fast_tap, slow_tap;
  // Half duplex against full duplex, same traffic.
  Host h1{"h1"}, h2{"h2"}, d1{"d1"}, d2{"d2"};
  EthernetLink half, full;
  // Down/up.
  Host u1{"u1"}, u2{"u2"};
  EthernetLink updown;
  TapLog updown_tap;
  std::vector<std::pair<sc_time, bool>> carrier_calls;
  // Faults: two links with seed 7, one with seed 8.
  Host p1{"p1"}, p2{"p2"}, q1{"q1"}, q2{"q2"}, r1{"r1"}, r2{"r2"};
  EthernetLink lossy_p, lossy_q, lossy_r;
  TapLog p_tap, q_tap, r_tap;
  // EMACs at the far ends: a clean link and a corrupting one.
  Host e1{"e1"}, c1{"c1"};
  Side emac_e, emac_c;
  EthernetLink to_emac, corrupting;
  TapLog to_emac_tap;

  int finished = 0;

  explicit Bench(sc_module_name n)
      : sc_module(n),
        fast("fast", f1.port, f2.port),
        slow((set_property("bench.slow.rate", "10 Mbit/s"), "slow"), s1.port, s2.port),
        half((set_property("bench.half.duplex", "half"), "half"), h1.port, h2.port),
        full("full", d1.port, d2.port),
        updown("updown", u1.port, u2.port),
        lossy_p((set_property("bench.lossy_p.drop_probability", "0.1"),
                 set_property("bench.lossy_p.corrupt_probability", "0.05"),
                 set_property("bench.lossy_p.seed", "7"), "lossy_p"),
                p1.port, p2.port),
        lossy_q((set_property("bench.lossy_q.drop_probability", "0.1"),
                 set_property("bench.lossy_q.corrupt_probability", "0.05"),
                 set_property("bench.lossy_q.seed", "7"), "lossy_q"),
                q1.port, q2.port),
        lossy_r((set_property("bench.lossy_r.drop_probability", "0.1"),
                 set_property("bench.lossy_r.corrupt_probability", "0.05"),
                 set_property("bench.lossy_r.seed", "8"), "lossy_r"),
                r1.port, r2.port),
        emac_e("emac_e", clocks),
        emac_c("emac_c", clocks),
        to_emac("to_emac", e1.port, emac_e.emac.port),
        corrupting((set_property("bench.corrupting.corrupt_probability", "1"), "corrupting"),
                   c1.port, emac_c.emac.port) {
    clocks.set(25e6, 500e6, 100e6);
    fast_tap.attach(fast);
    slow_tap.attach(slow);
    updown_tap.attach(updown);
    p_tap.attach(lossy_p);
    q_tap.attach(lossy_q);
    r_tap.attach(lossy_r);
    to_emac_tap.attach(to_emac);
    updown.on_carrier = [this](bool up) { carrier_calls.push_back({sc_time_stamp(), up}); };
    to_emac.on_carrier = [this](bool up) { emac_e.emac.phy.set_cable(up); };
    SC_THREAD(timing);
    SC_THREAD(duplex);
    SC_THREAD(down_up);
    SC_THREAD(faults);
    SC_THREAD(emacs);
  }

  // --- serialization and arrival of 64- and 1518-byte frames --------------
  void timing() {
    EXPECT_EQ(fast.rate_mbps(), 100u);
    EXPECT_EQ(slow.rate_mbps(), 10u);
    EXPECT_EQ(fast.propagation(), 10 * kNs);
    // 64 + 8 bytes at 80 / 800 ns, + 10 ns.
    EXPECT_EQ(fast.min_latency(), 5770 * kNs);
    EXPECT_EQ(slow.min_latency(), 57610 * kNs);
    EXPECT_EQ(f1.port.line_rate(), 100u);
    EXPECT_EQ(s2.port.line_rate(), 10u);

    wait(1, SC_US);
    f1.send(wire_frame(64, 1));
    s1.send(wire_frame(64, 2));
    wait(2, SC_MS);
    f1.send(wire_frame(1518, 3));
    s1.send(wire_frame(1518, 4));
    wait(2, SC_MS);
    ASSERT_EQ(f2.got.size(), 2u);
    ASSERT_EQ(s2.got.size(), 2u);
    EXPECT_EQ(f2.got[0].start, 1010 * kNs);
    EXPECT_EQ(f2.got[0].serialization, 5760 * kNs);
    EXPECT_EQ(f2.got[0].end(), 6770 * kNs);
    EXPECT_EQ(s2.got[0].serialization, 57600 * kNs);
    EXPECT_EQ(s2.got[0].end(), 58610 * kNs);
    // 1518 + 8 bytes: 122.08 us at 100, 1.2208 ms at 10 Mbit/s.
    EXPECT_EQ(f2.got[1].start, sc_time(2001010, SC_NS));
    EXPECT_EQ(f2.got[1].end(), sc_time(2001010 + 122080, SC_NS));
    EXPECT_EQ(s2.got[1].end(), sc_time(2001010 + 1220800, SC_NS));
    EXPECT_EQ(f2.got[1].origin, "f1");
    EXPECT_EQ(f2.got[0].seq, 0u);
    EXPECT_EQ(f2.got[1].seq, 1u);
    // The taps report each frame when its last bit has arrived.
    ASSERT_EQ(fast_tap.recs.size(), 2u);
    EXPECT_EQ(fast_tap.recs[0].reported_at, 6770 * kNs);
    EXPECT_EQ(fast_tap.recs[0].fate, FrameFate::Delivered);
    EXPECT_EQ(fast_tap.recs[0].dir, LinkDirection::AtoB);
    EXPECT_EQ(fast_tap.recs[1].bytes.size(), 1518u);

    // Back to back: three 64-byte frames handed over at once leave 5760 ns
    // + 960 ns (12-byte gap) apart; at 10 Mbit/s 57600 + 9600 ns.
    const sc_time t0 = sc_time_stamp();
    for (uint8_t k = 0; k < 3; ++k) {
      f2.send(wire_frame(64, uint8_t(10 + k)));
      s2.send(wire_frame(64, uint8_t(10 + k)));
    }
    wait(1, SC_MS);
    ASSERT_EQ(f1.got.size(), 3u);
    ASSERT_EQ(s1.got.size(), 3u);
    for (unsigned k = 0; k < 3; ++k) {
      EXPECT_EQ(f1.got[k].start, t0 + 10 * kNs + 6720 * kNs * double(k)) << k;
      EXPECT_EQ(s1.got[k].start, t0 + 10 * kNs + 67200 * kNs * double(k)) << k;
    }
    EXPECT_EQ(fast.stats(LinkDirection::BtoA).frames, 3u);
    EXPECT_EQ(fast.stats(LinkDirection::BtoA).bytes, 192u);
    EXPECT_EQ(fast.stats(LinkDirection::AtoB).bytes, 64u + 1518u);
    // A frame handed over after the gap has passed does not wait.
    wait(sc_time(1, SC_US));
    const sc_time t1 = sc_time_stamp();
    f2.send(wire_frame(64, 20));
    wait(100, SC_US);
    EXPECT_EQ(f1.got.back().start, t1 + 10 * kNs);
    ++finished;
  }

  // --- half duplex: one medium, the later sender defers -------------------
  void duplex() {
    EXPECT_FALSE(half.full_duplex());
    EXPECT_TRUE(full.full_duplex());
    wait(1, SC_US);
    h1.send(wire_frame(1518, 1));
    d1.send(wire_frame(1518, 1));
    wait(1, SC_US);
    h2.send(wire_frame(64, 2));
    d2.send(wire_frame(64, 2));
    wait(1, SC_MS);
    ASSERT_EQ(h1.got.size(), 1u);
    ASSERT_EQ(d1.got.size(), 1u);
    // Half: waits for 1 us + 122080 ns + 960 ns gap, then 10 ns.
    EXPECT_EQ(h1.got[0].start, sc_time(1000 + 122080 + 960 + 10, SC_NS));
    // Full: the other direction's channel is free.
    EXPECT_EQ(d1.got[0].start, sc_time(2010, SC_NS));
    EXPECT_EQ(h2.got[0].start, sc_time(1010, SC_NS)) << "the first sender does not wait";
    ++finished;
  }

  // --- down/up: frames in flight and sent while down are lost -------------
  void down_up() {
    wait(1, SC_US);
    u1.send(wire_frame(1518, 1));  // in flight until 1 us + 122090 ns
    wait(50, SC_US);
    updown.set_up(false);
    EXPECT_FALSE(updown.up());
    u1.send(wire_frame(64, 2));  // sent while down
    u2.send(wire_frame(64, 3));
    wait(200, SC_US);
    updown.set_up(true);
    updown.set_up(true);  // no change: no call
    u1.send(wire_frame(64, 4));
    wait(100, SC_US);
    ASSERT_EQ(carrier_calls.size(), 2u);
    EXPECT_EQ(carrier_calls[0], std::make_pair(sc_time(51, SC_US), false));
    EXPECT_EQ(carrier_calls[1], std::make_pair(sc_time(251, SC_US), true));
    const auto& ab = updown.stats(LinkDirection::AtoB);
    EXPECT_EQ(ab.frames, 3u);
    EXPECT_EQ(ab.lost_while_down, 2u);
    EXPECT_EQ(ab.delivered, 1u);
    EXPECT_EQ(updown.stats(LinkDirection::BtoA).lost_while_down, 1u);
    // The in-flight frame had reached u2's port (receivers schedule by time;
    // the EMAC case below shows its PHY dropping it); the frames sent while
    // down never did.
    ASSERT_EQ(u2.got.size(), 2u);
    EXPECT_EQ(u2.got[1].start, sc_time(251010, SC_NS));
    EXPECT_EQ(u2.got[1].seq, 2u) << "frames sent while down still count in the origin's seq";
    EXPECT_TRUE(u1.got.empty());
    ASSERT_EQ(updown_tap.recs.size(), 4u);
    // Order of report: the frames sent while down at once, the in-flight one
    // at its end, then the last.
    EXPECT_EQ(updown_tap.recs[0].fate, FrameFate::LostWhileDown);
    EXPECT_EQ(updown_tap.recs[0].reported_at, sc_time(51, SC_US));
    EXPECT_EQ(updown_tap.recs[2].fate, FrameFate::LostWhileDown);
    EXPECT_EQ(updown_tap.recs[2].seq, 0u);
    EXPECT_EQ(updown_tap.recs[2].reported_at, sc_time(1000 + 122090, SC_NS));
    EXPECT_EQ(updown_tap.recs[3].fate, FrameFate::Delivered);
    ++finished;
  }

  // --- seeded drop/corruption: a function of (seed, link, direction, index)
  struct Observed {
    std::vector<FrameFate> fate;
    std::vector<std::vector<uint8_t>> bytes;
  };
  static Observed observed(const TapLog& log, LinkDirection d, size_t n) {
    Observed o;
    o.fate.resize(n, FrameFate::LostWhileDown);
    o.bytes.resize(n);
    for (const auto& r : log.recs) {
      if (r.dir != d) continue;
      o.fate.at(r.seq) = r.fate;
      o.bytes.at(r.seq) = r.bytes;
    }
    return o;
  }

  void faults() {
    constexpr unsigned kFrames = 10000;
    const std::vector<uint8_t> frame = wire_frame(64, 9);
    // Link p: a->b then b->a. Link q (same seed): both directions
    // interleaved with p's traffic in another order. Link r: seed 8.
    for (unsigned k = 0; k < kFrames; ++k) {
      p1.send(frame);
      r1.send(frame);
      q2.send(frame);
      wait(sc_time(6720, SC_NS));
    }
    for (unsigned k = 0; k < kFrames; ++k) {
      q1.send(frame);
      p2.send(frame);
      wait(sc_time(6720, SC_NS));
    }
    wait(100, SC_US);
    const Observed p = observed(p_tap, LinkDirection::AtoB, kFrames);
    const Observed pb = observed(p_tap, LinkDirection::BtoA, kFrames);
    const Observed q = observed(q_tap, LinkDirection::AtoB, kFrames);
    const Observed r = observed(r_tap, LinkDirection::AtoB, kFrames);
    // Each fate is the link's pure decision for that index, evaluated here
    // from the last index back: independent of traffic order on any link.
    for (unsigned k = kFrames; k-- > 0;) {
      for (auto [link, obs, d] : {std::tuple{&lossy_p, &p, LinkDirection::AtoB},
                                  std::tuple{&lossy_p, &pb, LinkDirection::BtoA},
                                  std::tuple{&lossy_q, &q, LinkDirection::AtoB},
                                  std::tuple{&lossy_r, &r, LinkDirection::AtoB}}) {
        const auto fd = link->fault_decision(d, k, frame.size());
        const FrameFate want = fd.drop      ? FrameFate::Dropped
                               : fd.corrupt ? FrameFate::Corrupted
                                            : FrameFate::Delivered;
        ASSERT_EQ(obs->fate[k], want) << link->name() << " " << to_string(d) << " frame " << k;
        if (want == FrameFate::Corrupted) {
          std::vector<uint8_t> flipped = frame;
          flipped[fd.bit / 8] ^= uint8_t(1u << (fd.bit % 8));
          ASSERT_EQ(obs->bytes[k], flipped) << "one bit flipped, at the decided position";
          ASSERT_FALSE(ethernet::fcs_ok(obs->bytes[k])) << "the receiver's FCS check fails";
        }
      }
    }
    auto count = [](const Observed& o, FrameFate f) {
      return size_t(std::count(o.fate.begin(), o.fate.end(), f));
    };
    // ~ probability: within 4 standard deviations of n p.
    for (const Observed* o : {&p, &pb, &q, &r}) {
      EXPECT_NEAR(double(count(*o, FrameFate::Dropped)), 1000.0, 4 * std::sqrt(10000 * 0.1 * 0.9));
      // Corruption is decided among the frames not dropped: 0.9 * 0.05.
      EXPECT_NEAR(double(count(*o, FrameFate::Corrupted)), 450.0,
                  4 * std::sqrt(10000 * 0.045 * 0.955));
    }
    // Neighbouring frames decide independently: both of a pair dropped ~ n p^2.
    size_t pairs = 0;
    for (unsigned k = 0; k + 1 < kFrames; ++k)
      pairs += p.fate[k] == FrameFate::Dropped && p.fate[k + 1] == FrameFate::Dropped;
    EXPECT_NEAR(double(pairs), 100.0, 4 * std::sqrt(100.0));
    EXPECT_EQ(lossy_p.stats(LinkDirection::AtoB).dropped, count(p, FrameFate::Dropped));
    EXPECT_EQ(lossy_p.stats(LinkDirection::AtoB).corrupted, count(p, FrameFate::Corrupted));
    // Other seed, other link, other direction: other patterns.
    EXPECT_NE(p.fate, r.fate);
    EXPECT_NE(p.fate, q.fate);
    EXPECT_NE(p.fate, pb.fate);
    // Same seed and link: the same decisions again.
    for (unsigned k = 0; k < 100; ++k) {
      const auto x = lossy_p.fault_decision(LinkDirection::AtoB, k, 64);
      const auto y = lossy_p.fault_decision(LinkDirection::AtoB, k, 64);
      ASSERT_EQ(std::tie(x.drop, x.corrupt, x.bit), std::tie(y.drop, y.corrupt, y.bit));
    }
    // The delivered frames reached the port, corrupted ones flagged.
    size_t flagged = 0;
    for (const EthFrame& f : p2.got) flagged += f.fcs_error;
    EXPECT_EQ(p2.got.size(), kFrames - count(p, FrameFate::Dropped));
    EXPECT_EQ(flagged, count(p, FrameFate::Corrupted));
    ++finished;
  }

  // --- EMACs: padding, FCS errors, a frame in flight at link down ---------
  void emacs() {
    for (Side* s : {&emac_e, &emac_c}) {
      s->set_mac(kMacB);
      s->bus.w(EMAC_SYSCTL, EMAC_SYSCTL_RXDWA | 19 << 8);
      s->setup_rx();
      s->bus.w(EMAC_OPMODE, EMAC_OPMODE_FDMODE | EMAC_OPMODE_PSF | EMAC_OPMODE_RE | EMAC_OPMODE_TE);
    }
    wait(1, SC_US);
    // A minimum frame from the host is taken in.
    const std::vector<uint8_t> good = wire_frame(64, 5);
    e1.send(good);
    wait(100, SC_US);
    EXPECT_EQ(emac_e.emac.stats().rx_frames, 1u);
    EXPECT_EQ(emac_e.rx_bytes(0, 64), good);
    // A 34-byte frame from the EMAC reaches the wire padded to 60 + FCS.
    auto shortf = make_frame(kMacA, kMacB, 0x0800, 20, 6);
    emac_e.queue_tx({shortf});
    wait(100, SC_US);
    ASSERT_EQ(e1.got.size(), 1u);
    EXPECT_EQ(e1.got[0].bytes.size(), 64u);
    EXPECT_TRUE(ethernet::fcs_ok(e1.got[0].bytes));
    EXPECT_EQ(std::vector<uint8_t>(e1.got[0].bytes.begin(), e1.got[0].bytes.begin() + 34), shortf);
    EXPECT_EQ(e1.got[0].serialization, 5760 * kNs);
    EXPECT_EQ(e1.got[0].start, emac_e.dma.ch[DMA_PMAP_EMAC_TX].unit_ends[0] + 10 * kNs)
        << "the frame leaves when its DMA is done, arrives 10 ns later";
    // Every frame on the corrupting link reaches the EMAC with an FCS error.
    c1.send(good);
    wait(100, SC_US);
    EXPECT_EQ(corrupting.stats(LinkDirection::AtoB).corrupted, 1u);
    EXPECT_EQ(emac_c.emac.stats().rx_errors, 1u);
    EXPECT_EQ(emac_c.emac.stats().rx_frames, 0u);
    EXPECT_EQ(emac_c.bus.r(EMAC_RXC_FCS), 1u);
    EXPECT_EQ(emac_c.bus.r(EMAC_RX_STAT) & EMAC_RX_CRC, EMAC_RX_CRC);
    // A frame in flight when the link goes down: the EMAC's PHY loses its
    // link (on_carrier -> set_cable) and drops it.
    e1.send(wire_frame(1518, 7));
    wait(50, SC_US);
    to_emac.set_up(false);
    EXPECT_FALSE(emac_e.emac.phy.link_up());
    wait(200, SC_US);
    EXPECT_EQ(emac_e.emac.stats().rx_no_link, 1u);
    EXPECT_EQ(emac_e.emac.stats().rx_frames, 1u);
    EXPECT_EQ(to_emac.stats(LinkDirection::AtoB).lost_while_down, 1u);
    to_emac.set_up(true);
    wait(2, SC_MS);  // autonegotiation
    EXPECT_TRUE(emac_e.emac.phy.link_up());
    e1.send(good);
    wait(100, SC_US);
    EXPECT_EQ(emac_e.emac.stats().rx_frames, 2u);
    ++finished;
  }
};

TEST(EthernetLink, RejectsBadProperties) {
  EXPECT_EQ(ethernet::parse_link_rate("100Mbit/s"), 100u);
  EXPECT_EQ(ethernet::parse_link_rate(" 10 Mbps"), 10u);
  EXPECT_EQ(ethernet::parse_link_rate("100"), 100u);
  for (const char* bad : {"1000", "1G", "100 kbit/s", "", "fast"}) {
    try {
      ethernet::parse_link_rate(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("10 or 100"), std::string::npos) << e.what();
    }
  }
  struct Case {
    const char* key;
    const char* value;
    const char* message;
  };
  int n = 0;
  for (const Case& c :
       {Case{"rate", "1000", "property bad0.rate: '1000' is not a supported link"},
        Case{"duplex", "quarter", "property bad1.duplex: 'quarter' is not a duplex"},
        Case{"drop_probability", "1.5", "property bad2.drop_probability: 1.5"},
        Case{"seed", "-3", "property bad3.seed: '-3' is not an unsigned"}}) {
    const std::string name = "bad" + std::to_string(n++);
    PropertyStore::global().set(name + "." + c.key, c.value);
    EthernetPort a(name + "_a"), b(name + "_b");
    try {
      EthernetLink link(name.c_str(), a, b);
      ADD_FAILURE() << c.key << "=" << c.value << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.message, 0), 0u) << e.what();
    }
    EXPECT_FALSE(a.connected()) << "nothing connected on a rejected link";
  }
}

TEST(EthernetLink, TimingDuplexDownUpFaultsEmacs) {
  Bench bench("bench");
  EXPECT_TRUE(PropertyStore::global().unused_errors().empty());
  sc_start(300, SC_MS);
  EXPECT_EQ(bench.finished, 5);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
