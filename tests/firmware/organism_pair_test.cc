// Two BF537 modules in one SystemC kernel, joined by Ethernet, both running
// firmware/apps/organism_node (the organism library on the real EMAC, DMA,
// timers and camera models): module 1 is the master with the OV7670, module
// 2 a worker. Asserts the discovery within 1 s (each table holds the other's
// MAC and role), the whole QVGA YUV 4:2:2 image arriving with the CRC-32 the
// host computes from the same picture through the camera model's own
// scaling and conversion (as tests/firmware/camera_expect), and, with
// frames lost on the way (every 7th fragment, every 4th fragment
// acknowledgement, and the worker's cable pulled for 200 ms mid-image),
// retransmission bringing the same image through.
//
// usage: organism_pair_test ORGANISM_NODE.elf [gtest options]
// One TEST per process (a SystemC kernel elaborates once): the CTests pick
// one with --gtest_filter.
#define SC_INCLUDE_DYNAMIC_PROCESSES  // sc_spawn: the cable puller
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <regex>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/isa/elf.h"
#include "orgsim/models/camera/frame_source.h"
#include "orgsim/models/camera/yuv422.h"
#include "orgsim/models/common/properties.h"
#include "orgsim/models/emac/ethernet_port.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

std::string g_elf;

// A 640x480 binary PPM (every camera frame shows it), named after the
// process: CTest runs each test of this file as its own process, side by side.
std::string write_picture() {
  const std::string path =
      testing::TempDir() + "organism_pair_picture." + std::to_string(getpid()) + ".ppm";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f, "P6\n640 480\n255\n");
  for (uint32_t y = 0; y < 480; ++y) {
    for (uint32_t x = 0; x < 640; ++x) {
      const uint8_t p[3] = {uint8_t(x * 3 ^ y), uint8_t(x + 2 * y), uint8_t(200 - (y >> 1))};
      std::fwrite(p, 1, 3, f);
    }
  }
  std::fclose(f);
  return path;
}

// The CRC-32 of IEEE 802.3 (the firmware's rt_crc32 is the same).
uint32_t crc32(const std::vector<uint8_t>& bytes) {
  return orgsim::models::ethernet::crc32(bytes.data(), bytes.size());
}

// What the camera model delivers for the picture at QVGA, YUYV, full range
// (the firmware's OV7670 set-up), as camera_expect computes it.
uint32_t host_image_crc(const std::string& picture_path) {
  auto source = open_frame_source(picture_path);
  Image picture;
  EXPECT_TRUE(source->next_frame(0, SC_ZERO_TIME, picture));
  return crc32(rgb_to_yuv422(scale_image(picture, 320, 240), YuvOrder::YUYV, YuvRange::Full));
}

unsigned frame_id(const EthFrame& f) {
  return f.bytes.size() >= 14 ? unsigned(f.bytes[12] << 8 | f.bytes[13]) : 0;
}
uint32_t fragment_seq(const EthFrame& f) {
  const auto& b = f.bytes;
  return uint32_t(b[20]) << 24 | uint32_t(b[21]) << 16 | uint32_t(b[22]) << 8 | b[23];
}

struct Pair {
  std::string picture = write_picture();
  std::unique_ptr<Bf537Module> m1, m2;
  // Every frame either port sent, with the module it came from.
  std::vector<std::pair<int, EthFrame>> wire;
  std::function<bool(int, const EthFrame&)> drop = [](int, const EthFrame&) { return false; };
  unsigned dropped = 0;
  std::unique_ptr<EthernetWire> cable;

  ~Pair() { std::remove(picture.c_str()); }
  explicit Pair(bool own_delivery) {
    PropertyStore& props = PropertyStore::global();
    props.set("m1.camera.source", picture);
    props.set("m2.camera.sensor", "none");
    props.set("m1.uart0.backend", "none");
    props.set("m2.uart0.backend", "none");
    m1 = std::make_unique<Bf537Module>("m1");
    m2 = std::make_unique<Bf537Module>("m2");
    if (own_delivery) {
      // The test's own cable: as EthernetWire (10 ns), but it may lose frames.
      auto link = [this](int from, EthernetPort& to) {
        return [this, from, &to](const EthFrame& f) {
          wire.emplace_back(from, f);
          if (drop(from, f)) {
            ++dropped;
            return;
          }
          EthFrame g = f;
          g.start += sc_time(10, SC_NS);
          to.receive(g);
        };
      };
      m1->emac.port.connect(link(1, m2->emac.port));
      m2->emac.port.connect(link(2, m1->emac.port));
    } else {
      cable = std::make_unique<EthernetWire>("cable", m1->emac.port, m2->emac.port);
      m1->emac.on_transmit = [this](const EthFrame& f) { wire.emplace_back(1, f); };
      m2->emac.on_transmit = [this](const EthFrame& f) { wire.emplace_back(2, f); };
    }
    orgsim::isa::ElfImage image;
    std::string error;
    if (!orgsim::isa::read_elf_file(g_elf, &image, &error)) {
      ADD_FAILURE() << error;
      return;
    }
    m1->load_elf(image, false,
                 {"organism_node.elf", "id=1", "role=camera", "mac=3a:15:02:56:44:41", "master=1",
                  "send_to=2", "frames=1"});
    m2->load_elf(image, false,
                 {"organism_node.elf", "id=2", "role=worker", "mac=3a:15:02:56:44:42"});
  }

  std::vector<Marker> markers(const Bf537Module& m, const std::string& name) const {
    std::vector<Marker> out;
    for (const Marker& k : m.simctl.markers())
      if (k.name == name) out.push_back(k);
    return out;
  }
  static bool has_line(const std::string& console, const std::string& re) {
    return std::regex_search(console, std::regex("(^|\n)" + re + "(\n|$)"));
  }
};

void expect_discovery(const Pair& p, unsigned min_breaths_2) {
  const std::string c1 = p.m1->uart0.transmitted(), c2 = p.m2->uart0.transmitted();
  // The tables at the first whole second: each holds the other, active,
  // with its MAC and role; module 1 is the master both agree on.
  EXPECT_TRUE(Pair::has_line(c1, "t=1\\.000 table id=1 role=camera neighbours=1 active=1 master=1"))
      << c1;
  EXPECT_TRUE(Pair::has_line(
      c1,
      "t=1\\.000 nb id=2 mac=3a:15:02:56:44:42 role=worker active=1 master=0 last=0\\.[0-9]{3}"))
      << c1;
  EXPECT_TRUE(Pair::has_line(c2, "t=1\\.000 table id=2 role=worker neighbours=1 active=1 master=1"))
      << c2;
  EXPECT_TRUE(Pair::has_line(
      c2,
      "t=1\\.000 nb id=1 mac=3a:15:02:56:44:41 role=camera active=1 master=1 last=0\\.[0-9]{3}"))
      << c2;
  EXPECT_TRUE(
      Pair::has_line(c2, "t=2\\.000 nb id=1 mac=3a:15:02:56:44:41 role=camera active=1 .*"));
  for (const auto& [m, other] : {std::pair{p.m1.get(), 2u}, std::pair{p.m2.get(), 1u}}) {
    const auto active = p.markers(*m, "nb_active");
    ASSERT_EQ(active.size(), 1u) << m->name();
    EXPECT_EQ(active[0].value, other);
    EXPECT_LT(active[0].time, sc_time(1, SC_SEC));
    EXPECT_TRUE(p.markers(*m, "nb_inactive").empty());
  }
  // The worker heard the master's acknowledgement.
  const auto acks = p.markers(*p.m2, "master_ack");
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].value, 1u);
  // On the wire: breathing frames are 100 bytes + FCS, broadcast, about 10
  // per second from each module; acknowledgements 60 + FCS.
  std::map<int, unsigned> breaths;
  for (const auto& [from, f] : p.wire) {
    if (frame_id(f) == 0x4F42) {
      EXPECT_EQ(f.bytes.size(), 104u);
      EXPECT_EQ(f.bytes[0], 0xFF);
      ++breaths[from];
    }
    if (frame_id(f) == 0x4F41 || frame_id(f) == 0x4F4B) {
      EXPECT_EQ(f.bytes.size(), 64u);
    }
  }
  // 2.2 s at 10 Hz (module 2 loses what it sends while its cable is out).
  EXPECT_GE(breaths[1], 21u);
  EXPECT_LE(breaths[1], 23u);
  EXPECT_GE(breaths[2], min_breaths_2);
  EXPECT_LE(breaths[2], 23u);
}

void expect_image(const Pair& p) {
  const uint32_t want = host_image_crc(p.picture);
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", want);
  const auto crcs = p.markers(*p.m2, "image_crc");
  ASSERT_EQ(crcs.size(), 1u);
  EXPECT_EQ(crcs[0].value, want);
  const auto received = p.markers(*p.m2, "msg_received");
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0].value, 153600u);
  const auto sent = p.markers(*p.m1, "msg_sent");
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].value, 153600u);
  const std::string c1 = p.m1->uart0.transmitted(), c2 = p.m2->uart0.transmitted();
  EXPECT_TRUE(Pair::has_line(c2,
                             "t=[0-9]+\\.[0-9]{3} worker: received n=0 from=1 type=2 "
                             "len=153600 crc32=" +
                                 std::string(hex)))
      << c2;
  EXPECT_TRUE(Pair::has_line(c1,
                             "t=[0-9]+\\.[0-9]{3} camera: sent frame=0 to=2 len=153600 "
                             "crc32=" +
                                 std::string(hex) + " ms=[0-9]+ retransmits=[0-9]+"))
      << c1;
}

TEST(OrganismPair, DiscoveryAndOneImage) {
  Pair p(false);
  sc_start(sc_time(2200, SC_MS));
  expect_discovery(p, 21);
  expect_image(p);
  // Nothing was lost: no retransmission.
  EXPECT_TRUE(p.markers(*p.m1, "retransmit").empty());
  unsigned fragments = 0;
  for (const auto& [from, f] : p.wire) fragments += from == 1 && frame_id(f) == 0x4F44;
  EXPECT_EQ(fragments, 105u);  // 153600 B in 1464-byte fragments
}

TEST(OrganismPair, LostFramesAreRetransmitted) {
  Pair p(true);
  unsigned fragments = 0, acks = 0;
  std::map<uint32_t, unsigned> sends_of_seq;
  std::vector<uint32_t> dropped_seqs;
  p.drop = [&](int from, const EthFrame& f) {
    if (from == 1 && frame_id(f) == 0x4F44) {
      const uint32_t seq = fragment_seq(f);
      if (++fragments % 7 == 0) {
        dropped_seqs.push_back(seq);
        return true;
      }
    }
    return from == 2 && frame_id(f) == 0x4F4B && ++acks % 4 == 0;
  };
  // The worker's cable is out for 200 ms once the first 30 fragments went.
  bool pulled = false;
  sc_spawn([&] {
    while (fragments < 30) wait(sc_time(100, SC_US));
    pulled = true;
    p.m2->emac.phy.set_cable(false);
    wait(sc_time(200, SC_MS));
    p.m2->emac.phy.set_cable(true);
  });
  sc_start(sc_time(2200, SC_MS));
  EXPECT_TRUE(pulled);
  expect_discovery(p, 19);
  expect_image(p);
  ASSERT_FALSE(dropped_seqs.empty());
  const auto retransmits = p.markers(*p.m1, "retransmit");
  EXPECT_GT(retransmits.size(), dropped_seqs.size());
  for (uint32_t seq : dropped_seqs) {
    bool again = false;
    for (const Marker& m : retransmits) again = again || m.value == seq;
    EXPECT_TRUE(again) << "fragment " << seq << " was lost and never sent again";
  }
  for (const auto& [from, f] : p.wire)
    if (from == 1 && frame_id(f) == 0x4F44) ++sends_of_seq[fragment_seq(f)];
  EXPECT_EQ(sends_of_seq.size(), 105u);  // every fragment, under its own sequence number
  // Lost acknowledgements: the worker saw fragments twice and kept one.
  EXPECT_FALSE(p.markers(*p.m2, "duplicate").empty());
  EXPECT_EQ(p.markers(*p.m2, "msg_received").size(), 1u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc != 2) {
    std::fprintf(stderr, "usage: organism_pair_test ORGANISM_NODE.elf [gtest options]\n");
    return 2;
  }
  g_elf = argv[1];
  return RUN_ALL_TESTS();
}
