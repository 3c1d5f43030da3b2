// PcapngWriter read back by the real tshark: frames from simulated links at
// their arrival times (ns), one interface per link, directions and the CRC
// flag of corrupted frames, lost frames counted but not captured, and a
// valid file after a flush in the middle of the run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <systemc>
#include <vector>

#include "orgsim/models/ethernet/ethernet_link.h"
#include "orgsim/models/ethernet/pcapng.h"

using namespace sc_core;
using namespace orgsim::models;

namespace {

const std::string kTshark = ORGSIM_TSHARK;

std::vector<uint8_t> wire_frame(size_t total, uint8_t seed, bool broadcast = false) {
  std::vector<uint8_t> f = {0x00, 0xE0, 0x22, 0xFE, 0x00, 0x42, 0x00, 0xE0, 0x22, 0xFE, 0x00, 0x41};
  if (broadcast) std::fill(f.begin(), f.begin() + 6, 0xFF);
  f.push_back(0x88);
  f.push_back(0xB5);  // local experimental EtherType
  while (f.size() < total - 4) f.push_back(uint8_t(seed + f.size()));
  ethernet::append_fcs(f);
  return f;
}

struct Host {
  EthernetPort port;
  explicit Host(const std::string& name) : port(name) {}
  void send(const std::vector<uint8_t>& bytes) {
    EthFrame f;
    f.bytes = bytes;
    f.start = sc_time_stamp();
    f.serialization = ethernet::serialization(bytes.size(), 100);
    port.send(f);
  }
};

// tshark's field output for a file (one line per frame), or a failure.
std::string tshark_fields(const std::string& file, const std::string& fields) {
  if (kTshark.empty() || kTshark.find("NOTFOUND") != std::string::npos ||
      access(kTshark.c_str(), X_OK) != 0) {
    ADD_FAILURE() << "tshark is needed to check the capture files (found at configure time: '"
                  << kTshark << "'); install the Debian package tshark (tools/bootstrap does)";
    return "";
  }
  const std::string err = file + ".tshark-stderr";
  const std::string cmd = kTshark + " -r '" + file + "' -T fields " + fields + " 2>'" + err + "'";
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    ADD_FAILURE() << "cannot run " << cmd;
    return "";
  }
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  std::ifstream e(err);
  std::stringstream es;
  es << e.rdbuf();
  std::remove(err.c_str());
  EXPECT_EQ(status, 0) << cmd << "\n" << es.str();
  return out;
}

const char* kFields =
    "-e frame.len -e frame.time_epoch -e frame.interface_name -e frame.packet_flags_direction "
    "-e frame.packet_flags_crc_error";

struct Bench : sc_module {
  SC_HAS_PROCESS(Bench);
  Host a0{"a0"}, b0{"b0"}, a1{"a1"}, b1{"b1"}, a2{"a2"}, b2{"b2"};
  EthernetLink l0, l1, l2;
  PcapngWriter pcap;
  std::string mid_run;
  bool finished = false;

  Bench(sc_module_name n, const std::string& file)
      : sc_module(n),
        l0("l0", a0.port, b0.port),
        l1((PropertyStore::global().set("bench.l1.drop_probability", "1"),
            PropertyStore::global().set("bench.l1.rate", "10"), "l1"),
           a1.port, b1.port),
        l2((PropertyStore::global().set("bench.l2.corrupt_probability", "1"), "l2"), a2.port,
           b2.port),
        pcap(file) {
    // Attached in another order than their names: the file orders by time,
    // then link name.
    pcap.attach(l2);
    pcap.attach(l0);
    pcap.attach(l1);
    SC_THREAD(run);
  }

  void run() {
    wait(1, SC_US);
    a0.send(wire_frame(64, 1));  // last bit at b0: 1 us + 10 ns + 72 * 80 ns
    a1.send(wire_frame(64, 2));  // dropped
    wait(1, SC_US);
    a2.send(wire_frame(64, 3));  // corrupted, captured
    wait(3, SC_US);
    b0.send(wire_frame(100, 4, true));  // 5 us + 10 ns + 108 * 80 ns
    wait(5, SC_US);
    a0.send(wire_frame(1518, 5));  // 10 us + 10 ns + 1526 * 80 ns
    b1.send(wire_frame(1518, 6));  // dropped
    wait(40, SC_US);
    pcap.flush(sc_time_stamp());
    mid_run = tshark_fields(pcap.path(), kFields);
    wait(50, SC_US);
    b0.send(wire_frame(64, 7));  // 100 us + 5770 ns
    wait(100, SC_US);
    finished = true;
  }
};

TEST(Pcapng, ReadByTshark) {
  const std::string file =
      testing::TempDir() + "orgsim_test_pcapng_" + std::to_string(getpid()) + ".pcapng";
  Bench bench("bench", file);
  sc_start(2, SC_MS);  // l1's 1518-byte frame at 10 Mbit/s ends at 1.23 ms
  ASSERT_TRUE(bench.finished);
  EXPECT_EQ(bench.mid_run,
            "64\t0.000006770\tbench.l0\t0x00000002\t0\n"
            "64\t0.000007770\tbench.l2\t0x00000002\t1\n"
            "100\t0.000013650\tbench.l0\t0x00000001\t0\n")
      << "frames before the flush time, in time order; a->b outbound (2), b->a inbound (1), "
         "the CRC-error flag on l2's corrupted frame";
  EXPECT_EQ(bench.pcap.frames_buffered(), 2u) << "the frames after the flush in the middle";
  bench.pcap.flush();
  EXPECT_EQ(bench.pcap.frames_written(), 5u);
  EXPECT_EQ(bench.pcap.frames_not_captured(), 2u) << "the two frames l1 dropped";
  EXPECT_EQ(tshark_fields(file, "-e frame.len -e frame.time_epoch -e frame.interface_name"),
            "64\t0.000006770\tbench.l0\n"
            "64\t0.000007770\tbench.l2\n"
            "100\t0.000013650\tbench.l0\n"
            "64\t0.000105770\tbench.l0\n"
            "1518\t0.000132090\tbench.l0\n");
  // The FCS is in the frame (if_fcslen 4): tshark checks it when asked.
  EXPECT_EQ(tshark_fields(file, "-o eth.check_fcs:TRUE -e eth.fcs.status"), "1\n0\n1\n1\n1\n")
      << "good, bad (corrupted on l2), good, good, good";
  std::remove(file.c_str());
}

TEST(Pcapng, UnwritablePathIsAClearError) {
  try {
    PcapngWriter w("/nonexistent-directory/x.pcapng");
    ADD_FAILURE() << "opened";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot create the capture file /nonexistent-directory/x.pcapng: No such file or "
              "directory");
  }
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
