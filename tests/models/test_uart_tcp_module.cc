// UART0's tcp backend on a whole Bf537Module, as the SRV-1's WiFi bridge
// presents UART0: a TCP client on 127.0.0.1 talks to polling Blackfin code
// that echoes every character with its case swapped and ends the run on 'q'.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <systemc>

#include "orgsim/bf537.h"
#include "orgsim/models/module/bf537_module.h"

using namespace sc_core;
namespace m = orgsim::models;

namespace {

// bfin-elf-as of (at 0xFFA00000):
//   P0 = 0xFFC00400 (UART0); LCR = 0x83; DLL = 54; DLH = 0; LCR = 0x03;
//   GCTL = UCEN
//   wait_dr: R2 = W[P0 + 0x14] (Z); CC = BITTST(R2, 0); IF !CC JUMP wait_dr;
//   R1 = W[P0] (Z); R3 = 0x20 (Z); R1 = R1 ^ R3;
//   wait_thre: R2 = W[P0 + 0x14] (Z); CC = BITTST(R2, 5); IF !CC JUMP wait_thre;
//   W[P0] = R1; R3 = 0x51 (Z); CC = R1 == R3; IF !CC JUMP wait_dr;
//   done: R2 = W[P0 + 0x14] (Z); CC = BITTST(R2, 6); IF !CC JUMP done;
//   [0xFFC07F08] = 0 (ORGSIM_CTL_EXIT); forever: JUMP forever;
const uint8_t kEcho[] = {
    0x08, 0xe1, 0x00, 0x04, 0x48, 0xe1, 0xc0, 0xff, 0x80, 0xe1, 0x83, 0x00, 0x80, 0xb5, 0x80, 0xe1,
    0x36, 0x00, 0x00, 0xb4, 0x80, 0xe1, 0x00, 0x00, 0x80, 0xb4, 0x80, 0xe1, 0x03, 0x00, 0x80, 0xb5,
    0x80, 0xe1, 0x01, 0x00, 0x40, 0xe6, 0x12, 0x00, 0x82, 0xa6, 0x02, 0x49, 0xfe, 0x13, 0x01, 0xa4,
    0x83, 0xe1, 0x20, 0x00, 0x59, 0x58, 0x82, 0xa6, 0x2a, 0x49, 0xfe, 0x13, 0x01, 0xb4, 0x83, 0xe1,
    0x51, 0x00, 0x19, 0x08, 0xf2, 0x13, 0x82, 0xa6, 0x32, 0x49, 0xfe, 0x13, 0x0a, 0xe1, 0x08, 0x7f,
    0x4a, 0xe1, 0xc0, 0xff, 0x80, 0xe1, 0x00, 0x00, 0x10, 0x93, 0x00, 0x20};

TEST(UartTcpModule, ClientTalksToTheFirmware) {
  const unsigned port = 20000 + unsigned((getpid() + 7919) % 20000);
  m::PropertyStore::global().set("module.uart0.backend", "tcp:" + std::to_string(port));
  m::Bf537Module module("module");
  module.pll.preset(20 << 9, 0x0005);  // CCLK 500 MHz, SCLK 100 MHz
  ASSERT_TRUE(module.debug_write(BF537_L1_CODE, kEcho, sizeof kEcho));
  module.core.cpu().reset(BF537_L1_CODE);

  const int client = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(uint16_t(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(client, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string sent = "Hello Blackfin q";
  ASSERT_EQ(send(client, sent.data(), sent.size(), 0), ssize_t(sent.size()));

  // The bytes enter at the UART's poll instants (every 1 ms of simulated
  // time) and come back at the line rate.
  std::string echoed;
  while (!module.core.finished() && sc_time_stamp() < sc_time(100, SC_MS)) {
    sc_start(sc_time(1, SC_MS));
    char buf[64];
    ssize_t n;
    while ((n = recv(client, buf, sizeof buf, MSG_DONTWAIT)) > 0) echoed.append(buf, size_t(n));
  }
  char buf[64];
  ssize_t n;
  while ((n = recv(client, buf, sizeof buf, MSG_DONTWAIT)) > 0) echoed.append(buf, size_t(n));
  close(client);
  ASSERT_TRUE(module.core.finished());
  EXPECT_EQ(module.core.exit_code(), 0);
  std::string expect;
  for (char c : sent) expect += char(c ^ 0x20);
  EXPECT_EQ(echoed, expect);
  EXPECT_EQ(module.uart0.transmitted(), expect);
}

}  // namespace

int sc_main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
