// The organism protocol engine (firmware/organism, pure C) on the host:
// checksum, frame layouts at their byte offsets, the command-line keys, and
// several engines on a simulated network with a deterministic loss pattern
// (discovery, the master's acknowledgement, the 2 s silence, whole-image
// messages with the sliding window, retransmission, duplicates, a restart).
#include <gtest/gtest.h>

#include <cstring>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orgsim/organism.h"
#include "orgsim/organism/proto.h"

namespace {

using Frame = std::vector<uint8_t>;

const uint8_t kBroadcast[6] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

TEST(OrganismCrc, MatchesTheIeeeCheckValue) {
  // The CRC-32 check value of "123456789" (zlib, IEEE 802.3).
  EXPECT_EQ(org_crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(org_crc32_update(org_crc32("1234", 4), "56789", 5), 0xCBF43926u);
  EXPECT_EQ(org_crc32("", 0), 0u);
}

struct Mac {
  uint8_t b[6];
};
Mac mac_of(uint8_t id) { return Mac{{0x3A, 0x15, 0x02, 0x56, 0x44, uint8_t(0x40 + id)}}; }

TEST(OrganismFrames, BreathingFrameLayout) {
  org_breath b{};
  const Mac m = mac_of(3);
  std::memcpy(b.mac, m.b, 6);
  b.id = 3;
  b.master = 1;
  b.seq = 0x01020304;
  b.uptime_ms = 0x0A0B0C0D;
  std::strcpy(b.role, "worker");
  uint8_t f[ORG_MAX_FRAME];
  ASSERT_EQ(org_encode_breath(f, kBroadcast, &b), 100u);
  EXPECT_EQ(0, std::memcmp(f, kBroadcast, 6));
  EXPECT_EQ(0, std::memcmp(f + 6, m.b, 6));
  EXPECT_EQ(f[12], 0x4F);  // frame ID "OB", big-endian
  EXPECT_EQ(f[13], 0x42);
  EXPECT_EQ(0, std::memcmp(f + 14, m.b, 6));  // the sender's MAC again
  EXPECT_EQ(f[20], 3);
  EXPECT_EQ(f[21], 1);
  EXPECT_EQ(f[24], 0x01);
  EXPECT_EQ(f[27], 0x04);
  EXPECT_EQ(f[28], 0x0A);
  EXPECT_EQ(0, std::memcmp(f + 32, "worker\0\0", 8));
  for (int k = 48; k < 96; ++k) EXPECT_EQ(f[k], 0) << k;
  // The checksum: CRC-32 of bytes 12..95, big-endian at 96.
  const uint32_t crc = org_crc32(f + 12, 84);
  EXPECT_EQ(f[96], uint8_t(crc >> 24));
  EXPECT_EQ(f[99], uint8_t(crc));
  EXPECT_EQ(org_frame_check(f, 100), 0);
  org_breath back{};
  ASSERT_EQ(org_decode_breath(f, 100, &back), 0);
  EXPECT_EQ(back.id, 3);
  EXPECT_EQ(back.master, 1);
  EXPECT_EQ(back.seq, 0x01020304u);
  EXPECT_STREQ(back.role, "worker");
  // Any flipped bit fails the checksum; a wrong length fails the check.
  for (unsigned k = 12; k < 100; ++k) {
    f[k] ^= 0x10;
    EXPECT_EQ(org_frame_check(f, 100), -1) << k;
    f[k] ^= 0x10;
  }
  EXPECT_EQ(org_frame_check(f, 59), -1);
}

TEST(OrganismFrames, AcksAreMinimumFramesAndFragmentsCarryTheirMessage) {
  const Mac a = mac_of(1), b = mac_of(2);
  uint8_t f[ORG_MAX_FRAME];
  org_breath_ack ba{};
  std::memcpy(ba.master_mac, a.b, 6);
  ba.master_id = 1;
  ba.acked_id = 2;
  ba.acked_seq = 77;
  ASSERT_EQ(org_encode_breath_ack(f, b.b, a.b, &ba), 60u);
  EXPECT_EQ(f[12] << 8 | f[13], 0x4F41);
  EXPECT_EQ(0, std::memcmp(f + 14, a.b, 6));
  EXPECT_EQ(f[20], 1);
  EXPECT_EQ(f[21], 2);
  EXPECT_EQ(f[25], 77);
  org_breath_ack ba2{};
  ASSERT_EQ(org_decode_breath_ack(f, 60, &ba2), 0);
  EXPECT_EQ(ba2.acked_seq, 77u);

  org_data_ack da{2, 1, 9, 0x11223344, 0x11223345};
  ASSERT_EQ(org_encode_data_ack(f, a.b, b.b, &da), 60u);
  EXPECT_EQ(f[12] << 8 | f[13], 0x4F4B);
  EXPECT_EQ(f[14], 2);
  EXPECT_EQ(f[15], 1);
  EXPECT_EQ(f[17], 9);
  EXPECT_EQ(f[18], 0x11);
  EXPECT_EQ(f[25], 0x45);

  std::vector<uint8_t> data(ORG_FRAG_DATA_MAX + 10);
  for (size_t k = 0; k < data.size(); ++k) data[k] = uint8_t(k * 7);
  org_fragment fr{1,
                  2,
                  5,
                  ORG_MSG_TEXT,
                  1000,
                  1,
                  2,
                  uint32_t(data.size()),
                  ORG_FRAG_DATA_MAX,
                  10,
                  data.data() + ORG_FRAG_DATA_MAX};
  // A short last fragment is padded to the 60-byte minimum.
  ASSERT_EQ(org_encode_fragment(f, b.b, a.b, &fr), 60u);
  EXPECT_EQ(f[12] << 8 | f[13], 0x4F44);
  EXPECT_EQ(f[20] << 24 | f[21] << 16 | f[22] << 8 | f[23], 1000);
  EXPECT_EQ(f[36] << 8 | f[37], 10);
  EXPECT_EQ(0, std::memcmp(f + 40, data.data() + ORG_FRAG_DATA_MAX, 10));
  org_fragment back{};
  ASSERT_EQ(org_decode_fragment(f, 60, &back), 0);
  EXPECT_EQ(back.index, 1);
  EXPECT_EQ(back.offset, ORG_FRAG_DATA_MAX);
  // A full fragment: 40 + 1464 + 4 bytes.
  fr.index = 0;
  fr.offset = 0;
  fr.data_len = ORG_FRAG_DATA_MAX;
  fr.data = data.data();
  ASSERT_EQ(org_encode_fragment(f, b.b, a.b, &fr), 1508u);
  EXPECT_EQ(org_decode_fragment(f, 1508, &back), 0);
  // Fields that contradict each other are refused (the checksum is right).
  f[33] ^= 1;  // offset no longer index x 1464
  org_frame_seal(f, 1508);
  EXPECT_EQ(org_decode_fragment(f, 1508, &back), -1);
  f[33] ^= 1;
  f[27] = 3;  // 3 fragments for a message of 1474 bytes
  org_frame_seal(f, 1508);
  EXPECT_EQ(org_decode_fragment(f, 1508, &back), -1);
}

std::vector<char*> words(std::vector<std::string>& w) {
  std::vector<char*> v;
  for (std::string& s : w) v.push_back(s.data());
  return v;
}

TEST(OrganismArgs, KeysDefaultsAndErrors) {
  std::vector<std::string> w{"firmware", "id=4", "role=worker", "master=1", "send_to=2", "rto=25"};
  auto v = words(w);
  org_config c{};
  char err[96] = "";
  ASSERT_EQ(org_parse_args(int(v.size()), v.data(), &c, err, sizeof err), 0) << err;
  EXPECT_EQ(c.id, 4);
  EXPECT_STREQ(c.role, "worker");
  EXPECT_EQ(c.master, 1);
  EXPECT_EQ(c.rto_ms, 25u);
  const Mac m = mac_of(4);  // 3a:15:02:56:44:44 without mac=
  EXPECT_EQ(0, std::memcmp(c.mac, m.b, 6));
  EXPECT_EQ(org_arg_uint(int(v.size()), v.data(), "send_to", 9, nullptr), 2u);
  EXPECT_EQ(org_arg_uint(int(v.size()), v.data(), "frames", 9, nullptr), 9u);

  std::vector<std::string> w2{"firmware", "id=1", "mac=3A:15:02:56:44:4f"};
  v = words(w2);
  ASSERT_EQ(org_parse_args(int(v.size()), v.data(), &c, err, sizeof err), 0) << err;
  EXPECT_EQ(c.mac[5], 0x4F);
  EXPECT_STREQ(c.role, "idle");

  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"firmware", "role=worker"}, "missing id=N"},
      {{"firmware", "id=0"}, "id=0: expected a module id 1-255"},
      {{"firmware", "id=1", "mac=3a:15:02:56:44"}, "mac=3a:15:02:56:44: expected"},
      {{"firmware", "id=1", "mac=3b:15:02:56:44:41"}, "expected a unicast MAC"},
      {{"firmware", "id=1", "verbose"}, "argument 'verbose' is not KEY=VALUE"},
      {{"firmware", "id=1", "master=2"}, "master=2: expected 0 or 1"},
  };
  for (auto [ws, want] : bad) {
    auto vv = words(ws);
    EXPECT_EQ(org_parse_args(int(vv.size()), vv.data(), &c, err, sizeof err), -1) << want;
    EXPECT_NE(std::string(err).find(want), std::string::npos) << err;
  }
}

// ---- engines on a simulated network ------------------------------------------

struct Event {
  uint32_t t;
  std::string name;
  uint32_t value;
};

struct Node {
  org_engine e{};
  std::vector<org_tx_peer> tx = std::vector<org_tx_peer>(ORG_MAX_NEIGHBOURS);
  std::vector<org_rx_peer> rx = std::vector<org_rx_peer>(ORG_MAX_NEIGHBOURS);
  std::vector<std::vector<uint8_t>> rx_buf;
  // Transmit slots: frames wait here until the network takes them.
  static constexpr unsigned kSlots = 16;
  uint8_t slot_buf[ORG_MAX_FRAME];
  std::deque<Frame> out;
  std::vector<Event> events;
  uint32_t* clock = nullptr;
  bool powered = true;
  unsigned max_outstanding = 0;

  static uint8_t* begin(void* ctx) {
    Node* n = static_cast<Node*>(ctx);
    return n->out.size() < kSlots ? n->slot_buf : nullptr;
  }
  static void end(void* ctx, unsigned len) {
    Node* n = static_cast<Node*>(ctx);
    n->out.emplace_back(n->slot_buf, n->slot_buf + len);
  }
  static unsigned free_slots(void* ctx) {
    return kSlots - unsigned(static_cast<Node*>(ctx)->out.size());
  }
  static void event(void* ctx, const char* name, uint32_t value) {
    Node* n = static_cast<Node*>(ctx);
    n->events.push_back({*n->clock, name, value});
  }

  void start(uint8_t id, const char* role, bool master, uint32_t now, uint32_t capacity = 200000) {
    org_engine_config c{};
    c.id = id;
    c.master = master;
    const Mac m = mac_of(id);
    std::memcpy(c.mac, m.b, 6);
    std::strcpy(c.role, role);
    c.rx_slots = 2;
    rx_buf.assign(2, std::vector<uint8_t>(capacity));
    c.rx_buf[0] = rx_buf[0].data();
    c.rx_buf[1] = rx_buf[1].data();
    c.rx_capacity = capacity;
    org_io io{this, begin, end, free_slots, event};
    out.clear();
    org_engine_init(&e, &c, &io, tx.data(), rx.data(), now);
  }
  int count(const std::string& name) const {
    int n = 0;
    for (const Event& ev : events) n += ev.name == name;
    return n;
  }
  const Event* first(const std::string& name, uint32_t value) const {
    for (const Event& ev : events)
      if (ev.name == name && ev.value == value) return &ev;
    return nullptr;
  }
};

// A full-duplex switch without delay, one millisecond per step: each
// sender's queued frames go out, at most `per_ms` of them per step (about
// 100 Mbit/s with full fragments); `drop` decides per frame (sender index,
// frame).
struct Net {
  uint32_t now = 0;
  std::vector<std::unique_ptr<Node>> nodes;
  std::function<bool(unsigned, const Frame&)> drop = [](unsigned, const Frame&) { return false; };
  uint64_t delivered = 0;
  unsigned per_ms = 8;

  Node& add(uint8_t id, const char* role, bool master) {
    nodes.push_back(std::make_unique<Node>());
    Node& n = *nodes.back();
    n.clock = &now;
    n.start(id, role, master, now);
    return n;
  }
  void step() {
    ++now;
    for (auto& n : nodes)
      if (n->powered) org_engine_tick(&n->e, now);
    // Frames sent in reaction to deliveries go out within the same step.
    std::vector<unsigned> sent(nodes.size(), 0);
    for (int round = 0; round < 64; ++round) {
      bool any = false;
      for (unsigned s = 0; s < nodes.size(); ++s) {
        Node& from = *nodes[s];
        while (!from.out.empty() && sent[s] < per_ms) {
          ++sent[s];
          Frame f = std::move(from.out.front());
          from.out.pop_front();
          any = true;
          if (!from.powered || drop(s, f)) continue;
          for (unsigned d = 0; d < nodes.size(); ++d) {
            Node& to = *nodes[d];
            if (d == s || !to.powered) continue;
            const bool bcast = std::memcmp(f.data(), kBroadcast, 6) == 0;
            if (!bcast && std::memcmp(f.data(), to.e.cfg.mac, 6) != 0) continue;
            ++delivered;
            org_engine_receive(&to.e, f.data(), unsigned(f.size()), now);
          }
          org_engine_pump(&from.e, now);
        }
        for (unsigned p = 0; p < from.e.peers; ++p) {
          const org_tx_peer& tx = from.e.tx[p];
          if (tx.current >= 0) {
            from.max_outstanding = std::max(from.max_outstanding, unsigned(tx.sent - tx.base));
          }
        }
      }
      if (!any) break;
    }
  }
  void run_until(uint32_t t) {
    while (now < t) step();
  }
};

TEST(OrganismEngine, DiscoveryMasterAckAndSilence) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  Node& m3 = net.add(3, "idle", false);
  net.run_until(150);
  for (Node* n : {&m1, &m2, &m3}) {
    for (uint8_t id = 1; id <= 3; ++id) {
      if (id == n->e.cfg.id) continue;
      const struct org_neighbour* nb = org_engine_find(&n->e, id);
      ASSERT_NE(nb, nullptr) << int(n->e.cfg.id) << " knows " << int(id);
      EXPECT_TRUE(nb->active);
      const Mac m = mac_of(id);
      EXPECT_EQ(0, std::memcmp(nb->mac, m.b, 6));
      EXPECT_STREQ(nb->role, id == 1 ? "camera" : id == 2 ? "worker" : "idle");
      EXPECT_EQ(nb->master, id == 1 ? 1 : 0);
    }
  }
  // The first breaths go out at the first tick (t = 1 ms): everyone is in
  // every table at once.
  ASSERT_NE(m2.first("nb_active", 3), nullptr);
  EXPECT_EQ(m2.first("nb_active", 3)->t, 1u);
  // 10 Hz: breaths at 1 and 100 ms (then every 100 ms) -> two by 150 ms.
  EXPECT_EQ(m1.e.stats.breaths_tx, 2u);
  // The master acknowledges each breath of the others, unicast.
  EXPECT_EQ(m1.e.stats.breath_acks_tx, 4u);
  EXPECT_EQ(m2.e.stats.breath_acks_rx, 2u);
  EXPECT_TRUE(m2.e.master_known);
  EXPECT_EQ(m2.e.master_id, 1);
  EXPECT_EQ(m2.count("master_ack"), 1);
  EXPECT_EQ(m1.e.stats.breath_acks_rx, 0u);

  // Module 3 goes off after 3000 ms: its last breath left at 3000 ms, so
  // the others declare it inactive 100 + 2000 ms later.
  net.run_until(3000);
  m3.powered = false;
  net.run_until(6000);
  const Event* off = m2.first("nb_inactive", 3);
  ASSERT_NE(off, nullptr);
  EXPECT_EQ(org_engine_find(&m2.e, 3)->last_heard_ms, 3000u);
  EXPECT_EQ(off->t, 3000u + 2100u);
  ASSERT_NE(m1.first("nb_inactive", 3), nullptr);
  EXPECT_EQ(m1.first("nb_inactive", 3)->t, 5100u);
  EXPECT_EQ(m2.count("nb_inactive"), 1);  // 1 stays active
  // Power back on (a restart: its breath counter starts again at 0).
  m3.powered = true;
  m3.start(3, "idle", false, net.now);
  net.run_until(6010);
  EXPECT_TRUE(org_engine_find(&m2.e, 3)->active);
  EXPECT_EQ(m2.count("nb_active"), 3);  // 1 and 3, then 3 again
  EXPECT_EQ(m2.count("nb_restart"), 1);
}

std::vector<uint8_t> picture(size_t n) {
  std::vector<uint8_t> v(n);
  uint32_t x = 12345;
  for (auto& b : v) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    b = uint8_t(x);
  }
  return v;
}

// Sends one message from m1 to m2 and runs until it is done; returns the
// final send state.
int transfer(Net& net, Node& from, Node& to, const std::vector<uint8_t>& data, uint32_t limit,
             uint32_t* retransmits = nullptr) {
  const int h = org_engine_send(&from.e, to.e.cfg.id, ORG_MSG_IMAGE_YUV422, data.data(),
                                uint32_t(data.size()), net.now);
  EXPECT_GE(h, 0);
  int state = ORG_SEND_ACTIVE;
  while (net.now < limit) {
    net.step();
    state = org_engine_send_poll(&from.e, h, retransmits);
    if (state == ORG_SEND_DONE || state == ORG_SEND_FAILED) break;
  }
  return state;
}

TEST(OrganismEngine, WholeImageWithoutLoss) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  net.run_until(5);
  const std::vector<uint8_t> img = picture(320 * 240 * 2);
  EXPECT_EQ(org_engine_send(&m1.e, 9, 1, img.data(), 10, net.now), -1);  // nobody is 9
  EXPECT_EQ(org_engine_send(&m1.e, 2, 1, img.data(), 0, net.now), -3);
  uint32_t rt = 99;
  ASSERT_EQ(transfer(net, m1, m2, img, 1000, &rt), ORG_SEND_DONE);
  EXPECT_EQ(rt, 0u);
  EXPECT_EQ(m1.e.stats.fragments_tx, 105u);  // ceil(153600 / 1464)
  EXPECT_EQ(m1.e.stats.retransmits, 0u);
  EXPECT_EQ(m1.max_outstanding, ORG_WINDOW);
  const int slot = org_engine_received(&m2.e);
  ASSERT_GE(slot, 0);
  const org_rx_slot& s = m2.e.slot[slot];
  EXPECT_EQ(s.len, img.size());
  EXPECT_EQ(s.src, 1);
  EXPECT_EQ(s.type, ORG_MSG_IMAGE_YUV422);
  EXPECT_EQ(0, std::memcmp(s.buf, img.data(), img.size()));
  EXPECT_EQ(m2.count("msg_received"), 1);
  EXPECT_EQ(m2.first("msg_received", 153600)->name, "msg_received");
  EXPECT_EQ(m1.count("msg_sent"), 1);
  org_engine_release(&m2.e, slot);
  EXPECT_EQ(org_engine_received(&m2.e), -1);
}

TEST(OrganismEngine, LossIsRepairedByRetransmissionWithinTheWindow) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  net.run_until(5);
  // Every 9th fragment and every 5th fragment acknowledgement are lost
  // (the first time each is sent: a retransmission gets through).
  std::vector<uint32_t> dropped_seqs;
  unsigned data_n = 0, ack_n = 0;
  net.drop = [&](unsigned, const Frame& f) {
    const unsigned id = f[12] << 8 | f[13];
    if (id == ORG_ID_DATA && ++data_n % 9 == 0) {
      dropped_seqs.push_back(uint32_t(f[20] << 24 | f[21] << 16 | f[22] << 8 | f[23]));
      return true;
    }
    return id == ORG_ID_DATA_ACK && ++ack_n % 5 == 0;
  };
  const std::vector<uint8_t> a = picture(320 * 240 * 2);
  std::vector<uint8_t> b = a;
  std::reverse(b.begin(), b.end());
  uint32_t rt = 0;
  ASSERT_EQ(transfer(net, m1, m2, a, 5000, &rt), ORG_SEND_DONE);
  EXPECT_GT(rt, 0u);
  EXPECT_EQ(rt, m1.e.stats.retransmits);
  EXPECT_EQ(unsigned(m1.count("retransmit")), rt);
  // Each dropped fragment was sent again under the same sequence number.
  for (uint32_t seq : dropped_seqs) EXPECT_NE(m1.first("retransmit", seq), nullptr) << seq;
  // Lost acknowledgements make the receiver see fragments twice: suppressed.
  EXPECT_GT(m2.e.stats.duplicates, 0u);
  EXPECT_LE(m1.max_outstanding, ORG_WINDOW);
  int slot = org_engine_received(&m2.e);
  ASSERT_GE(slot, 0);
  EXPECT_EQ(0, std::memcmp(m2.e.slot[slot].buf, a.data(), a.size()));
  org_engine_release(&m2.e, slot);
  // A second message follows on the same sequence space.
  ASSERT_EQ(transfer(net, m1, m2, b, 10000), ORG_SEND_DONE);
  slot = org_engine_received(&m2.e);
  ASSERT_GE(slot, 0);
  EXPECT_EQ(m2.e.slot[slot].len, b.size());
  EXPECT_EQ(0, std::memcmp(m2.e.slot[slot].buf, b.data(), b.size()));
  EXPECT_EQ(m2.e.stats.msgs_received, 2u);
}

TEST(OrganismEngine, ADuplicatedFragmentIsStoredOnce) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  net.run_until(5);
  // The network delivers every fragment twice.
  net.drop = [&](unsigned s, const Frame& f) {
    if ((f[12] << 8 | f[13]) == ORG_ID_DATA && s == 0)
      org_engine_receive(&m2.e, f.data(), unsigned(f.size()), net.now);
    return false;
  };
  const std::vector<uint8_t> msg = picture(3000);  // 3 fragments
  ASSERT_EQ(transfer(net, m1, m2, msg, 100), ORG_SEND_DONE);
  EXPECT_EQ(m2.e.stats.fragments_rx, 3u);
  EXPECT_EQ(m2.e.stats.duplicates, 3u);
  EXPECT_EQ(m2.e.stats.msgs_received, 1u);
  net.run_until(200);
  EXPECT_EQ(m2.e.stats.msgs_received, 1u);
  const int slot = org_engine_received(&m2.e);
  ASSERT_GE(slot, 0);
  EXPECT_EQ(0, std::memcmp(m2.e.slot[slot].buf, msg.data(), msg.size()));
}

TEST(OrganismEngine, SendFailsWhenTheDestinationFallsSilent) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  net.run_until(50);
  const std::vector<uint8_t> img = picture(153600);
  const int h = org_engine_send(&m1.e, 2, 2, img.data(), uint32_t(img.size()), net.now);
  ASSERT_GE(h, 0);
  net.step();
  m2.powered = false;  // gone after the first window
  net.run_until(3000);
  EXPECT_EQ(org_engine_send_poll(&m1.e, h, nullptr), ORG_SEND_FAILED);
  EXPECT_EQ(m1.count("msg_failed"), 1);
  EXPECT_EQ(m1.first("nb_inactive", 2)->t, 2101u);
  // Retransmissions every RTO until then, never more than a window.
  EXPECT_GT(m1.e.stats.retransmits, 8u * 60u);
  EXPECT_LE(m1.max_outstanding, ORG_WINDOW);
}

TEST(OrganismEngine, ReceiverRestartMidMessageStillDeliversIt) {
  Net net;
  Node& m1 = net.add(1, "camera", true);
  Node& m2 = net.add(2, "worker", false);
  net.run_until(95);
  const std::vector<uint8_t> img = picture(153600);
  const int h = org_engine_send(&m1.e, 2, 2, img.data(), uint32_t(img.size()), net.now);
  ASSERT_GE(h, 0);
  // The worker loses what it had (a reset) after part of the image; its
  // next breath tells the camera, which starts the message over.
  while (m1.e.stats.fragments_tx < 40) net.step();
  m2.start(2, "worker", false, net.now);
  int state = ORG_SEND_ACTIVE;
  while (net.now < 2000 && state == ORG_SEND_ACTIVE) {
    net.step();
    state = org_engine_send_poll(&m1.e, h, nullptr);
  }
  ASSERT_EQ(state, ORG_SEND_DONE);
  EXPECT_EQ(m1.count("nb_restart"), 1);
  const int slot = org_engine_received(&m2.e);
  ASSERT_GE(slot, 0);
  EXPECT_EQ(0, std::memcmp(m2.e.slot[slot].buf, img.data(), img.size()));
}

}  // namespace
